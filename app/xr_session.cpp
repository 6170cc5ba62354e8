// The guided calibration, live: the OpenXR program's frame loop feeds the devices at each
// predicted display time to the recording and to the calibration flow until the flow is done
// (with --profile there is no calibration: xr_profile_start.h), then to the embodiment
// exercises (xr_exercises.h), then the questionnaire on the headset panel; then the session
// asks the runtime to end (the runtime may end it first). Rendered, the graphics plugin draws
// the live stage (xr_session_scene.h) for each eye every frame, with the headset panel
// (xr_questionnaire.h): the guide while calibrating. Headless the panel runs the same, undrawn
// (panel_ui.h).
#include "xr_session.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "app_environment.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "controller_models.h"
#include "dropout_watch.h"
#include "error.h"
#include "panel_layout.h"
#include "panel_ui.h"
#include "profile_io.h"
#include "recording_io.h"
#include "session_with_profile.h"
#include "text.h"
#include "xr_check.h"
#include "xr_chooser.h"
#include "xr_device_source.h"
#include "xr_exercises.h"
#include "xr_failure.h"
#include "xr_input.h"
#include "xr_profile_start.h"
#include "xr_program.h"
#include "xr_questionnaire.h"
#include "xr_session_scene.h"
#include "xr_spectator.h"
#include "vmc_session_stream.h"
#include "xr_vulkan_plugin.h"

namespace fa {
namespace {

void print(const std::string& line) { sayLine(line); }
int fail(const std::string& line) { return failLine("session", line); }

// How long the calibrated avatar is shown on the user before the session ends (or, rendered,
// before the questionnaire's turn on the headset panel).
constexpr XrTime kShowCalibratedNs = 1'000'000'000;

// FITTED_AVATARS_XR_PANEL=off: no panel in the headset (the tests' picture without it); the
// session then ends once the exercises are over.
bool panelWanted() {
    return appHook(AppHook::XrPanel) != "off";
}

}  // namespace

int runXrSession(const XrSessionOptions& options) {
    const bool rendered = !options.headless;
    // --profile: read before any runtime is asked for anything, so a bad file fails at once.
    std::optional<Profile> loaded;
    if (options.profile) loaded = readHeadsetProfile(options.profile->string());
    // Headless no avatar waits at a walk-in spot: no distance from one is said (avatar_coupling.h).
    const WalkinSpotShown spotShown = rendered ? WalkinSpotShown::Yes : WalkinSpotShown::No;
    // Rendering needs the avatar's mesh; headless only its skeleton (step 3).
    std::optional<Avatar> avatar;
    if (rendered) avatar = resolveAvatar(options.avatarName);
    Skeleton skeleton = rendered ? avatar->skeleton : resolveAvatarSkeleton(options.avatarName);
    // The headset's chooser may change both, and the name, before step 1's press (xr_chooser.h).
    std::string avatarName = options.avatarName;
    const std::filesystem::path recordingPath = options.out / "recording.csv";
    std::optional<CalibrationFlow> flow;
    std::optional<Profile> profile;
    try {
        // The spectator window's system first: the runtime makes the Vulkan instance and device
        // with the window's extensions, so they must be known before the session.
        SpectatorWindowSystem windows(rendered && options.spectator);
        // Declared before the program, so that it outlives the session (its swapchains are the
        // session's, its Vulkan device is under them).
        render::XrVulkanPlugin plugin(
            {.avatar = avatar ? &*avatar : nullptr,
             .validation = vulkanValidationRequested(),
             .windowExtensions = windows.available() ? windows.instanceExtensions() : std::vector<std::string>{},
             .presentSupport = windows.available() ? windows.presentSupport() : render::GpuContextBuilder::PresentSupport{}});
        // What the runtime or an API layer complains of goes to stderr as it comes.
        xr::Program program({.applicationName = "fitted-avatars", .graphics = rendered ? &plugin : nullptr,
                             .debugMessenger = true, .log = print,
                             .debugLog = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }});
        program.createSession();
        if (rendered) {
            const render::GpuContext& gpu = *plugin.context();
            print("Vulkan device (the runtime's choice): " + gpu.deviceName() +
                  (gpu.validationEnabled() ? ", with VK_LAYER_KHRONOS_validation" : ""));
            print(plugin.submitsDepth() ? "each eye's depth goes to the runtime with its image (XR_KHR_composition_layer_depth)"
                                        : "the runtime offers no XR_KHR_composition_layer_depth: the eyes' images go without depth");
        }
        std::unique_ptr<XrSpectator> spectator;
        if (rendered) {
            if (!plugin.windowRefusal().empty()) {
                print("no spectator window: the runtime's Vulkan device cannot draw for it (" + plugin.windowRefusal() +
                      ")");
            } else if (windows.available()) {
                auto opened = XrSpectator::open(*plugin.context(), *avatar, plugin.panel());
                if (opened) {
                    spectator = std::move(opened.value());
                    print("spectator window: the mirror and the top view beside the headset (--no-spectator turns it off)");
                } else {
                    print("no spectator window: " + opened.error());
                }
            } else {
                print("no spectator window: " + windows.reason());
            }
        }
        xr::Input input(program, print);
        if (!input.hasTrackers())
            return fail("the OpenXR runtime '" + program.runtimeName() +
                        "' offers no XR_HTCX_vive_tracker_interaction, and calibration needs the three body "
                        "trackers (engine/xr/README.md, \"Real runtimes\")");
        program.onEvent = [&input](const XrEventDataBuffer& event) { input.onEvent(event); };
        xr::DeviceSource source(input, print);
        // Only once a runtime is there: without one, nothing is left behind.
        std::error_code ec;
        std::filesystem::create_directories(options.out, ec);
        if (ec) throw InputError("cannot create '" + options.out.string() + "': " + ec.message());

        const Vec3 wristOffset = xr::wristOffsetOf(input.handProfile());
        // With --profile: the devices it names, checked against the runtime's (xr_profile_start.h).
        PerBodyPart<int> profileDevice{};
        if (loaded) {
            profileDevice = profileDevicesIn(*loaded, source.devices(), options.profile->string());
            print("fitted-avatars: loaded " + options.profile->string() + ", skipping calibration");
            for (const std::string& line : describeProfile(*loaded)) print(line);
            print("the profile's roles are the runtime's devices (OpenXR gives the roles; step 1 found them so "
                  "last time): worn as then, its tracker offsets hold");
        }
        char offset[96];
        std::snprintf(offset, sizeof offset, "%.17g,%.17g,%.17g", wristOffset.x, wristOffset.y, wristOffset.z);
        // The metadata's walk-in spot is the format's default, the stage origin facing -Z: headless
        // there is no avatar to walk into; rendered, the session places the avatar when step 4
        // begins and records a `walkin_spot` event then (below).
        // The recording is the calibration's (recording-v1.md); with --profile there is none.
        std::optional<RecordingWriter> writer;
        if (!loaded) {
            writer.emplace(recordingPath,
                           std::vector<std::pair<std::string, std::string>>{
                               {"source", std::string("fitted-avatars session --xr") + (rendered ? "" : " --headless") +
                                              " (" + program.runtimeName() + ")"},
                               {"wrist_offset", offset}},
                           wristOffset);
            flow.emplace(source.devices(), wristOffset, CalibrationOptions{.spotShown = spotShown}, print);
        }
        std::optional<LiveStage> stage;
        if (rendered) stage.emplace(*avatar, avatarName, source.devices(), options.springBones);
        // The panel beside the mirror: the guide while calibrating, then the questionnaire;
        // drawn into the plugin's panel, or headless laid out and clicked all the same.
        std::unique_ptr<PanelUi> panelUi;
        std::optional<HeadsetPanel> panel;
        if (panelWanted()) {
            if (rendered) panelUi = std::make_unique<DrawnPanelUi>(*plugin.panel());
            else panelUi = std::make_unique<HeadlessPanelUi>(kPanelPixelsWide, kPanelPixelsHigh);
            panel.emplace(*panelUi, options.out / "questionnaire.csv",
                          QuestionnaireResponse{options.participant, 1, fittedConditionOf(avatarName), avatarName, {}},
                          print);
        }
        // Without --avatar the panel offers the presets while step 1 waits for its press.
        std::optional<HeadsetAvatarChooser> chooser;
        if (options.chooseAvatar && !loaded && panel) {
            chooser.emplace(avatarName, rendered);
            panel->setChooser(&*chooser);
            if (stage) stage->setPreview(true);
            print("avatar chooser: " + avatarName + " for now; point a controller at another on the panel for a "
                  "second to choose it (the trigger starts step 1)");
        }
        std::string buildingSaid;  // the build last said, so each is said once
        // A chosen avatar built: it replaces the one in use everywhere, before this frame is drawn.
        auto adoptChosen = [&] {
            Avatar chosen = chooser->takeAvatar();
            if (rendered) {
                // Into the object the stage and the renderers were given; one a renderer refuses
                // (its checks: joints, textures) is undone, and the avatar before stays.
                Avatar previous = std::move(*avatar);
                *avatar = std::move(chosen);
                try {
                    plugin.setAvatar(*avatar);
                    if (spectator) spectator->setAvatar(*avatar);
                } catch (const std::invalid_argument& e) {
                    *avatar = std::move(previous);
                    plugin.setAvatar(*avatar);
                    if (spectator) spectator->setAvatar(*avatar);
                    const std::string why = chooser->name() + " cannot be drawn (" + e.what() + ")";
                    chooser->refused(avatarName, why);
                    print("avatar chooser: " + why + "; " + avatarName + " stays");
                    return;
                }
                skeleton = avatar->skeleton;
            } else {
                skeleton = std::move(chosen.skeleton);
            }
            avatarName = chooser->name();
            if (stage) stage->avatarChanged(avatarName);
            if (panel)
                panel->refile(QuestionnaireResponse{options.participant, 1, fittedConditionOf(avatarName), avatarName, {}});
            print("avatar chooser: " + avatarName + " chosen");
        };
        std::optional<XrTime> lastDisplayTime;
        // A device lost for longer than a moment pauses the calibration until it is back
        // (the guided session's rule, dropout_watch.h); the pause is in the recording.
        DropoutWatch dropouts(source.devices().size(), kDropoutSeconds);
        std::vector<std::optional<Pose>> latest(source.devices().size());  // each device's last pose
        bool spotChosen = false;
        print(loaded ? "the exercises begin once every device of the profile is tracked"
                     : "stand in a T-pose and press a trigger");
        bool exitAsked = false;
        std::optional<XrTime> calibratedAt;
        std::optional<XrExercises> exercises;  // once calibrated (xr_exercises.h)
        // DIR/exercises.csv: the devices while the exercises run, with their pauses, for
        // `animate` with the profile (the avatar's joints through the exercises).
        std::optional<RecordingWriter> exerciseWriter;
        // The mirror, and the panel beside it, stand before the HMD's first pose, then before
        // the HMD where the exercises begin (LiveStage's rule, kept here for the headless panel).
        std::optional<Pose> mirrorFacing;
        const CalibrationFlow* calibration = flow ? &*flow : nullptr;
        auto calibrating = [&] { return flow && !flow->done(); };
        // Calibrated (the profile saved or loaded): the avatar on the user, and the exercises.
        auto beginExercises = [&](const ExerciseStart& start, XrTime at) {
            if (stage) stage->calibrated(*profile, wristOffset, start.hmd);
            mirrorFacing = start.hmd;
            calibratedAt = at;
            exercises.emplace(*profile, skeleton, avatarName, wristOffset, source.devices(), start, print);
            exerciseWriter.emplace(options.out / "exercises.csv",
                                   std::vector<std::pair<std::string, std::string>>{
                                       {"source", "fitted-avatars session --xr, the embodiment exercises (" +
                                                      program.runtimeName() + ")"},
                                       {"wrist_offset", offset}},
                                   wristOffset);
        };
        while (program.pollEvents()) {
            if (!program.sessionRunning()) {
                // IDLE or waiting for READY: nothing to show, so do not spin.
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
                continue;
            }
            const XrFrameState frame = program.beginFrame();
            if (program.focused()) {
                if (std::optional<Frame> f = source.frameAt(frame.predictedDisplayTime)) {
                    if (calibrating()) {
                        writer->writeFrame(*f, source.devices());
                        flow->addFrame(*f);  // while paused the flow passes it over
                    }
                    for (const DeviceSample& s : f->samples) {
                        dropouts.seen(s.device, f->time);
                        latest[s.device] = s.pose;
                    }
                    if (!mirrorFacing) mirrorFacing = latest[index(BodyPart::Head)];
                    if (stage) stage->addFrame(*f);
                    // --profile: the exercises begin where every device it names is first seen.
                    if (loaded && !profile)
                        if (const std::optional<ExerciseStart> start =
                                exerciseStartFromProfile(profileDevice, latest, f->time)) {
                            for (const std::string& w : roleWarnings(profileDevice, latest)) print(w);
                            profile = *loaded;
                            coupleAvatar(*profile, skeleton, avatarName, ScalingMethod::Fitted,
                                         WalkinMode::Measured, print, spotShown);
                            beginExercises(*start, frame.predictedDisplayTime);
                        }
                    if (exercises && !exercises->done()) {
                        exerciseWriter->writeFrame(*f, source.devices());
                        if (const std::optional<RecordingEvent> e = exercises->addFrame(*f)) exerciseWriter->writeEvent(*e);
                    } else if (exercises && options.vmc && *options.vmc) {
                        exercises->follow(*f);  // the stream's pose through the questionnaire
                    }
                }
                // After the frame, as the recording's order has it (recording_playback.h).
                if (const std::optional<double> now = source.secondsAt(frame.predictedDisplayTime); now && calibrating())
                    if (std::optional<RecordingEvent> e = dropouts.check(*now, source.devices(), flow->identification(), print)) {
                        writer->writeEvent(*e);
                        flow->addEvent(*e);
                    }
                // Step 4 begins: the avatar waits beside the user (rendered; headless there is
                // nothing to walk into). The spot goes into the recording as a `walkin_spot`
                // event, so that `calibrate` on it takes the walk-in where the session did.
                const std::optional<double> now = source.secondsAt(frame.predictedDisplayTime);
                if (stage && !spotChosen && now && calibrating() && flow->step() == CalibrationStep::WalkIn) {
                    const TrackerIdentification& id = *flow->identification();
                    const std::optional<Pose>& root = latest[id.device[index(BodyPart::Root)]];
                    const std::optional<Pose>& hmd = latest[id.device[index(BodyPart::Head)]];
                    if (root && hmd) {
                        const WalkinSpot spot = walkinSpotBeside(*root, *hmd);
                        const RecordingEvent e{*now, "walkin_spot",
                                               formatText("%.17g,%.17g,%.17g", spot.x, spot.z, spot.yawDeg)};
                        writer->writeEvent(e);
                        flow->addEvent(e);
                        stage->setWalkinSpot(spot);
                        spotChosen = true;
                        print(formatText("step 4, walk-in: your avatar waits %.1f m to your right, at x %.2f m, z %.2f m "
                                         "facing %.0f degrees; step into it, stand in a T-pose and press a trigger",
                                         kWalkinBesideMetres, spot.x, spot.z, spot.yawDeg));
                    }
                }
            }
            if (chooser) {
                if (chooser->open() && flow->step() != CalibrationStep::TPose) {
                    chooser->close();
                    if (stage) stage->setPreview(false);
                    print("avatar chooser closed: step 1 began with " +
                          (chooser->building().empty() ? avatarName : chooser->building() + " (still being built)"));
                }
                if (!chooser->building().empty() && chooser->building() != buildingSaid) {
                    buildingSaid = chooser->building();
                    print("avatar chooser: building " + buildingSaid + "...");
                }
                // Step 4 shows the avatar and the calibration's end fits it: it must be there by then.
                if (!chooser->open() && !chooser->building().empty() && flow->step() >= CalibrationStep::WalkIn)
                    chooser->waitForBuild();
                if (chooser->finishBuild()) adoptChosen();
                else if (!chooser->error().empty() && chooser->error() != buildingSaid) {
                    buildingSaid = chooser->error();
                    print("avatar chooser: " + chooser->error() + "; " + avatarName + " stays");
                }
            }
            if (flow && flow->done() && !profile) {
                // Calibrated: the profile is saved at once, whatever happens to the session next.
                profile = flow->profile();
                coupleAvatar(*profile, skeleton, avatarName, ScalingMethod::Fitted, WalkinMode::Measured,
                             print, spotShown);
                writeProfile(options.out / "profile.json", *profile);
                std::printf("profile written to %s\n", (options.out / "profile.json").c_str());
                beginExercises(exerciseStartAtWalkin(*profile), frame.predictedDisplayTime);
            }
            // The VMC stream: the exercises' pose once they have one, else the calibration's state.
            if (const std::optional<double> now = source.secondsAt(frame.predictedDisplayTime);
                options.vmc && now && program.focused()) {
                if (exercises && exercises->posed())
                    options.vmc->posed(*now, exercises->fittedSkeleton(), exercises->joints(), !exercises->paused());
                else if (calibrating()) options.vmc->calibrating(*now, flow->step(), !dropouts.paused());
                else options.vmc->status(*now, VmcCalibrationState::Calibrated, false);
            }
            // One moment for the eyes and the window: the pose solver runs once a frame.
            std::optional<LiveStage::Moment> moment;
            if (stage && (frame.shouldRender || spectator)) moment = stage->moment(calibration);
            const double dt = lastDisplayTime ? (frame.predictedDisplayTime - *lastDisplayTime) * 1e-9 : 0.0;
            // The questionnaire's turn comes when the exercises are over (they begin at
            // calibration, with the calibrated avatar in the mirror).
            const bool questionnaireTurn = calibratedAt &&
                                           frame.predictedDisplayTime - *calibratedAt >= kShowCalibratedNs &&
                                           exercises && exercises->done();
            auto panelFrame = [&](const Pose& facing, render::RenderScene& scene) {
                if (stage) panel->setWalkinTopView(stage->walkinTopView(calibration));
                const std::string paused = dropouts.paused()                  ? dropouts.pausedFor()
                                           : exercises && exercises->paused() ? exercises->pausedFor()
                                                                              : std::string();
                panel->frame(calibration, paused, facing, source.lastRead(),
                             questionnaireTurn, std::clamp(dt, 0.0, 0.1), scene);
            };
            // The camera is each eye's (the plugin's), not the shot's.
            if (moment && frame.shouldRender) {
                render::RenderScene scene = LiveStage::shotOf(*moment, render::View::FirstPerson, 1.0).scene;
                if (exercises) exercises->addProps(scene);
                if (panel) panelFrame(moment->facing, scene);
                plugin.setScene(std::move(scene));
            } else if (panel && !rendered && mirrorFacing && program.focused()) {
                render::RenderScene undrawn;  // the panel's quad and rays, which nothing draws
                panelFrame(*mirrorFacing, undrawn);
            }
            lastDisplayTime = frame.predictedDisplayTime;
            program.endFrame(frame);
            if (spectator && moment && !spectator->draw(*moment, plugin.scene())) {
                print(formatText("the spectator window was closed after %d frames; the headset session goes on",
                                 spectator->framesDrawn()));
                spectator.reset();
            }
            // The exercises over and, with the panel, the questionnaire answered, the session ends
            // (the runtime may end it first).
            if (exercises && exercises->done() && (!panel || panel->finished()) && !exitAsked) {
                program.requestExit();
                exitAsked = true;
            }
        }
        if (writer) writer->close();
        if (exerciseWriter) {
            exerciseWriter->close();
            print("the exercises' devices recorded to " + (options.out / "exercises.csv").string());
        }
        if (exercises) print(exercises->summary());
        if (options.vmc) options.vmc->summary();
        if (panel && profile && !panel->finished())
            print("the session ended before the questionnaire was answered: nothing written to " +
                  (options.out / "questionnaire.csv").string());
        if (spectator) {
            std::printf("spectator: %d frames drawn in the window\n", spectator->framesDrawn());
            spectator.reset();  // before the validation layer's count is read
        }
        if (rendered)
            if (const std::string failed = finishDrawnSession(plugin, panel.has_value()); !failed.empty())
                return fail(failed);
    } catch (const xr::XrFailure& e) {
        return fail(xrFailureLine(e));
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        return fail(e.what());
    }
    if (!loaded) std::printf("recording written to %s\n", recordingPath.c_str());
    if (!profile && loaded)
        return fail("the OpenXR session ended before every device the profile names was tracked, so the exercises "
                    "never began");
    if (!profile)
        return fail("the OpenXR session ended before calibration did, during " +
                    (flow ? flow->status() : std::string("the start")));
    return 0;
}

}  // namespace fa
