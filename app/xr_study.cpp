#include "xr_study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <thread>

#include "controller_models.h"
#include "error.h"
#include "panel_layout.h"
#include "panel_ui.h"
#include "recording_io.h"
#include "session_with_profile.h"
#include "text.h"
#include "xr_device_source.h"
#include "xr_exercises.h"
#include "xr_failure.h"
#include "xr_input.h"
#include "xr_profile_start.h"
#include "xr_program.h"
#include "xr_questionnaire.h"
#include "xr_session_scene.h"
#include "xr_vulkan_plugin.h"

namespace fa {
namespace {

void print(const std::string& line) { sayLine(line); }
int fail(const std::string& line) { return failLine("study", line); }

}  // namespace

int runXrStudy(const StudyParticipant& who, const std::string& profilePath, const std::filesystem::path& csv,
               const std::filesystem::path& dir, bool headless, bool springBones) {
    requireWalkin(who.profile);
    const bool rendered = !headless;
    const std::vector<StudyCondition> order = conditionOrder(who.index);
    int answered = 0;  // questionnaires submitted ("done" clicked)
    int saved = 0;     // of them, written to the CSV
    int current = -1;  // the condition running, an index into `order`
    // Made once the runtime is there (below), and declared before the plugin, which they outlive.
    std::optional<StudyAvatars> made;
    try {
        // Declared before the program, so that it outlives the session. No avatar yet: each
        // condition hands it its own.
        render::XrVulkanPlugin plugin({.avatar = nullptr, .validation = vulkanValidationRequested()});
        xr::Program program({.applicationName = "fitted-avatars", .graphics = rendered ? &plugin : nullptr,
                             .debugMessenger = true,
                             .log = print,
                             .debugLog = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }});
        program.createSession();
        if (rendered) {
            const render::GpuContext& gpu = *plugin.context();
            print("Vulkan device (the runtime's choice): " + gpu.deviceName() +
                  (gpu.validationEnabled() ? ", with VK_LAYER_KHRONOS_validation" : ""));
            print("no spectator window in the study: each eye only");
        }
        xr::Input input(program, print);
        if (!input.hasTrackers())
            return fail("the OpenXR runtime '" + program.runtimeName() +
                        "' offers no XR_HTCX_vive_tracker_interaction, and the study's exercises need the three body "
                        "trackers (engine/xr/README.md, \"Real runtimes\")");
        program.onEvent = [&input](const XrEventDataBuffer& event) { input.onEvent(event); };
        xr::DeviceSource source(input, print);
        const Vec3 wristOffset = xr::wristOffsetOf(input.handProfile());
        const PerBodyPart<int> profileDevice = profileDevicesIn(who.profile, source.devices(), profilePath);
        print("fitted-avatars: loaded " + profilePath + ", skipping calibration");
        for (const std::string& line : describeProfile(who.profile)) print(line);
        // Only once a runtime is there and the profile fits it: without one, nothing is left behind.
        const StudyAvatars& avatars = made.emplace(makeStudyAvatars(who, dir));
        print("DA for " + who.id + ": " + avatars.daName + ", written to " +
              (dir / (who.id + "_" + avatars.daName + ".glb")).string());
        std::string orderLine;
        for (const StudyCondition& c : order) orderLine += (orderLine.empty() ? "" : ", ") + c.name();
        print(formatText("the conditions in row %d of the Latin square: %s", who.index % 4, orderLine.c_str()));
        print("the first condition's exercises begin once every device of the profile is tracked");

        std::unique_ptr<PanelUi> panelUi;
        if (rendered) panelUi = std::make_unique<DrawnPanelUi>(*plugin.panel());
        else panelUi = std::make_unique<HeadlessPanelUi>(kPanelPixelsWide, kPanelPixelsHigh);
        std::optional<LiveStage> stage;  // rendered: the condition's avatar on the user, in the mirror
        std::optional<XrExercises> exercises;
        // Each condition's devices through its exercises, as session --xr's exercises.csv:
        // DIR/<id>_<order>_<condition>_exercises.csv, for `animate` with the condition's avatar.
        std::optional<RecordingWriter> exerciseWriter;
        std::vector<std::filesystem::path> recorded;
        const std::string offset = formatText("%.17g,%.17g,%.17g", wristOffset.x, wristOffset.y, wristOffset.z);
        auto closeRecording = [&] {
            if (!exerciseWriter) return;
            exerciseWriter->close();
            exerciseWriter.reset();
        };
        std::optional<HeadsetPanel> panel;
        Pose facing;  // the HMD where the condition began: the mirror, and the panel beside it, stand before it
        std::vector<std::optional<Pose>> latest(source.devices().size());
        double lastFrameTime = 0;
        std::optional<XrTime> lastDisplayTime;
        bool exitAsked = false;
        // Condition k begins: its avatar, fitted as it says, in the exercises; its panel.
        auto begin = [&](int k, const ExerciseStart& start) {
            const StudyCondition& c = order[k];
            const std::string& name = avatars.nameOf(c.avatar);
            print(formatText("condition %d of %zu: %s, the avatar %s %s; the exercises begin", k + 1, order.size(),
                             c.name().c_str(), name.c_str(),
                             c.method == ScalingMethod::Uniform ? "scaled uniformly" : "fitted"));
            exercises.reset();
            exercises.emplace(who.profile, avatars.of(c.avatar).skeleton, name, wristOffset, source.devices(), start,
                              print, c.method);
            closeRecording();
            recorded.push_back(dir / formatText("%s_%d_%s_exercises.csv", who.id.c_str(), k + 1, c.name().c_str()));
            exerciseWriter.emplace(recorded.back(),
                                   std::vector<std::pair<std::string, std::string>>{
                                       {"source", "fitted-avatars study --xr, participant " + who.id + ", condition " +
                                                      c.name() + ", the embodiment exercises (" +
                                                      program.runtimeName() + ")"},
                                       {"wrist_offset", offset}},
                                   wristOffset);
            if (rendered) {
                // The eyes draw this condition's avatar from now on; nothing of the last one's
                // palette is left in the scene.
                plugin.setScene({});
                plugin.setAvatar(avatars.of(c.avatar));
                stage.reset();
                stage.emplace(avatars.of(c.avatar), name, source.devices(), springBones);
                stage->calibrated(who.profile, wristOffset, start.hmd, c.method);
            }
            panel.reset();
            panel.emplace(*panelUi, csv, QuestionnaireResponse{who.id, k + 1, c.name(), name, {}}, print);
            facing = start.hmd;
            current = k;
        };
        auto startHere = [&]() -> ExerciseStart {
            return {lastFrameTime, *latest[profileDevice[index(BodyPart::Root)]],
                    *latest[profileDevice[index(BodyPart::Head)]]};
        };
        while (program.pollEvents()) {
            if (!program.sessionRunning()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(5));  // nothing to show: do not spin
                continue;
            }
            const XrFrameState frame = program.beginFrame();
            if (program.focused()) {
                if (std::optional<Frame> f = source.frameAt(frame.predictedDisplayTime)) {
                    for (const DeviceSample& s : f->samples) latest[s.device] = s.pose;
                    lastFrameTime = f->time;
                    if (current < 0)
                        if (const std::optional<ExerciseStart> start =
                                exerciseStartFromProfile(profileDevice, latest, f->time)) {
                            for (const std::string& w : roleWarnings(profileDevice, latest)) print(w);
                            begin(0, *start);
                        }
                    if (exercises && !exercises->done()) {
                        exerciseWriter->writeFrame(*f, source.devices());
                        if (const std::optional<RecordingEvent> e = exercises->addFrame(*f)) exerciseWriter->writeEvent(*e);
                    }
                    if (stage) stage->addFrame(*f);
                }
            }
            const double dt = lastDisplayTime ? (frame.predictedDisplayTime - *lastDisplayTime) * 1e-9 : 0.0;
            // The questionnaire's turn comes when the condition's exercises are over; its "done"
            // ends the condition, and the next begins at that frame.
            auto panelFrame = [&](const Pose& mirrorFacing, render::RenderScene& scene) {
                const bool before = panel->submitted();
                panel->frame(nullptr, exercises->paused() ? exercises->pausedFor() : "", mirrorFacing, source.lastRead(),
                             exercises->done(), std::clamp(dt, 0.0, 0.1), scene);
                if (!panel->submitted() || before) return;
                ++answered;
                if (panel->saved()) ++saved;
                print(formatText("condition %d of %zu (%s) over: %s", current + 1, order.size(),
                                 order[current].name().c_str(), exercises->summary().c_str()));
                // The next condition counts from this click, as the runtime's user does.
                if (current + 1 < static_cast<int>(order.size())) begin(current + 1, startHere());
            };
            std::optional<LiveStage::Moment> moment;
            if (stage && frame.shouldRender) moment = stage->moment(nullptr);
            if (moment) {
                // The camera is each eye's (the plugin's), not the shot's.
                render::RenderScene scene = LiveStage::shotOf(*moment, render::View::FirstPerson, 1.0).scene;
                exercises->addProps(scene);
                const int shown = current;
                panelFrame(moment->facing, scene);
                // A "done" that began the next condition: its avatar is drawn from its own first moment on.
                if (current == shown) plugin.setScene(std::move(scene));
            } else if (panel && !rendered && program.focused()) {
                render::RenderScene undrawn;  // the panel's quad and rays, which nothing draws
                panelFrame(facing, undrawn);
            }
            lastDisplayTime = frame.predictedDisplayTime;
            program.endFrame(frame);
            // The last questionnaire answered and its scores shown, the session ends (the
            // runtime may end it first).
            if (answered == static_cast<int>(order.size()) && panel->finished() && !exitAsked) {
                program.requestExit();
                exitAsked = true;
            }
        }
        closeRecording();
        for (const std::filesystem::path& file : recorded) print("the exercises' devices recorded to " + file.string());
        if (rendered)
            if (const std::string failed = finishDrawnSession(plugin, true); !failed.empty()) return fail(failed);
    } catch (const xr::XrFailure& e) {
        return fail(xrFailureLine(e));
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        return fail(e.what());
    }
    if (current < 0)
        return fail("the OpenXR session ended before every device the profile names was tracked, so the exercises "
                    "never began");
    if (answered < static_cast<int>(order.size()))
        return fail(formatText("the OpenXR session ended during condition %d of %zu (%s): %d questionnaires saved to %s",
                               current + 1, order.size(), order[current].name().c_str(), saved, csv.c_str()));
    // Every condition ran, but a row that could not be written is a lost answer: not a study.
    if (saved < answered)
        return fail(formatText("%d of %zu questionnaires could not be saved to %s (said above); the %d saved are there",
                               answered - saved, order.size(), csv.c_str(), saved));
    return 0;
}

}  // namespace fa
