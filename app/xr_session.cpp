// The guided calibration, live: the OpenXR program's frame loop feeds the devices at each
// predicted display time to the live calibration (live_calibration.h: the recording, the flow,
// the dropout pause, the walk-in spot) until the flow is done
// (with --profile there is no calibration: xr_profile_start.h), then to the embodiment
// exercises (xr_exercises.h), then the questionnaire on the headset panel; then the session
// asks the runtime to end (the runtime may end it first). Rendered, the graphics plugin draws
// the live stage (xr_session_scene.h) for each eye every frame, with the headset panel
// (xr_questionnaire.h): the guide while calibrating. Headless the panel runs the same, undrawn
// (panel_ui.h).
//
// Two parts: XrSessionOutcome is what the session leaves (the calibration and the profile, read
// after the headset is gone); XrSessionRun is the live part, the runtime, the views and what the
// frame loop keeps, one named step per method.
#include "xr_session.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "app_environment.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "controller_models.h"
#include "error.h"
#include "live_calibration.h"
#include "panel_layout.h"
#include "panel_ui.h"
#include "profile_io.h"
#include "recording_io.h"
#include "session_with_profile.h"
#include "text.h"
#include "vmc_session_stream.h"
#include "xr_chooser.h"
#include "xr_exercises.h"
#include "xr_failure.h"
#include "xr_headset.h"
#include "xr_live_devices.h"
#include "xr_profile_start.h"
#include "xr_questionnaire.h"
#include "xr_session_scene.h"
#include "xr_spectator.h"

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

// What the session leaves, read once the headset is gone: the avatar it fits, the calibration
// and the profile (calibrated, or loaded with --profile).
struct XrSessionOutcome {
    explicit XrSessionOutcome(const XrSessionOptions& o);

    const XrSessionOptions& options;
    bool rendered;
    std::optional<Profile> loaded;   // --profile: read before any runtime is asked for anything
    // Headless no avatar waits at a walk-in spot: no distance from one is said (avatar_coupling.h).
    WalkinSpotShown spotShown;
    // Rendering needs the avatar's mesh; headless only its skeleton (step 3). The headset's
    // chooser may change both, and the name, before step 1's press (xr_chooser.h).
    std::optional<Avatar> avatar;
    Skeleton skeleton;
    std::string avatarName;
    // The calibration, its recording written as it goes; none with --profile.
    std::optional<LiveCalibration> calibration;
    std::optional<Profile> profile;

    std::filesystem::path recordingPath() const { return options.out / "recording.csv"; }
    int status() const;  // once the session is over
};

XrSessionOutcome::XrSessionOutcome(const XrSessionOptions& o)
    : options(o), rendered(!o.headless), spotShown(rendered ? WalkinSpotShown::Yes : WalkinSpotShown::No),
      avatarName(o.avatarName) {
    if (o.profile) loaded = readHeadsetProfile(o.profile->string());
    if (rendered) avatar = resolveAvatar(o.avatarName);
    skeleton = rendered ? avatar->skeleton : resolveAvatarSkeleton(o.avatarName);
}

int XrSessionOutcome::status() const {
    if (!loaded) std::printf("recording written to %s\n", recordingPath().c_str());
    if (!profile && loaded)
        return fail("the OpenXR session ended before every device the profile names was tracked, so the exercises "
                    "never began");
    if (!profile)
        return fail("the OpenXR session ended before calibration did, during " +
                    (calibration ? calibration->flow().status() : std::string("the start")));
    return 0;
}

// The live session: declared in the order they must outlive each other (the spectator
// window's system first, then the plugin, whose Vulkan device is under the program's
// swapchains, then the program).
class XrSessionRun : public XrLive {
public:
    explicit XrSessionRun(XrSessionOutcome& s);
    XrHeadset& headset() override { return headset_; }
    // DIR, the recording, the flow, the stage, the panel, the chooser.
    void prepare() override;
    void frame(const XrFrameState& frame) override;
    // Also says how the exercises and the stream went.
    std::string finish() override;

private:
    void openSpectator();
    void openPanel();
    void readDevices(const XrFrameState& frame);
    void followDevices(const Frame& f, XrTime displayTime);
    void tendChooser();
    void adoptChosen();
    void saveWhenCalibrated(const XrFrameState& frame);
    void beginExercises(const ExerciseStart& start, XrTime at);
    void streamVmc(const XrFrameState& frame);
    void showFrame(const XrFrameState& frame);
    void panelFrame(const Pose& facing, render::RenderScene& scene, bool questionnaireTurn, double dt);
    bool calibrating() const { return s_.calibration && !s_.calibration->done(); }
    const CalibrationFlow* calibration() const { return s_.calibration ? &s_.calibration->flow() : nullptr; }
    bool calibrationPaused() const { return s_.calibration && s_.calibration->paused(); }

    XrSessionOutcome& s_;
    const XrSessionOptions& o_;
    const bool rendered_;
    SpectatorWindowSystem windows_;
    render::XrVulkanPlugin plugin_;
    XrHeadset headset_;
    std::unique_ptr<XrSpectator> spectator_;
    std::optional<XrLiveDevices> devices_;  // the input as the calibration's device source
    Vec3 wristOffset_{0.0};
    PerBodyPart<int> profileDevice_{};  // --profile: the devices it names (xr_profile_start.h)
    std::optional<LiveStage> stage_;         // rendered
    // The panel beside the mirror: the guide while calibrating, then the questionnaire; drawn
    // into the plugin's panel, or headless laid out and clicked all the same.
    std::unique_ptr<PanelUi> panelUi_;
    std::optional<HeadsetPanel> panel_;
    std::optional<HeadsetAvatarChooser> chooser_;  // without --avatar, while step 1 waits
    std::string buildingSaid_;  // the build last said, so each is said once
    PanelClock panelClock_;
    std::vector<std::optional<Pose>> latest_;  // each device's last pose
    bool spotOnStage_ = false, exitAsked_ = false;
    std::optional<XrTime> calibratedAt_;
    // Once calibrated: the exercises' core (xr_exercises.h), recorded to DIR/exercises.csv.
    std::unique_ptr<ExerciseRun> exercises_;
    // The mirror, and the panel beside it, stand before the HMD's first pose, then before the
    // HMD where the exercises begin (LiveStage's rule, kept here for the headless panel).
    std::optional<Pose> mirrorFacing_;
};

XrSessionRun::XrSessionRun(XrSessionOutcome& s)
    : s_(s), o_(s.options), rendered_(s.rendered),
      // The spectator window's system first: the runtime makes the Vulkan instance and device
      // with the window's extensions, so they must be known before the session.
      windows_(rendered_ && o_.spectator),
      plugin_({.avatar = s.avatar ? &*s.avatar : nullptr,
               .validation = vulkanValidationRequested(),
               .windowExtensions = windows_.available() ? windows_.instanceExtensions() : std::vector<std::string>{},
               .presentSupport = windows_.available() ? windows_.presentSupport()
                                                      : render::GpuContextBuilder::PresentSupport{}}),
      headset_(plugin_, rendered_) {
    if (rendered_) {
        print(plugin_.submitsDepth() ? "each eye's depth goes to the runtime with its image (XR_KHR_composition_layer_depth)"
                                     : "the runtime offers no XR_KHR_composition_layer_depth: the eyes' images go without depth");
        openSpectator();
    }
}

void XrSessionRun::openSpectator() {
    if (!plugin_.windowRefusal().empty()) {
        print("no spectator window: the runtime's Vulkan device cannot draw for it (" + plugin_.windowRefusal() + ")");
    } else if (windows_.available()) {
        auto opened = XrSpectator::open(*plugin_.context(), *s_.avatar, plugin_.panel());
        if (opened) {
            spectator_ = std::move(opened.value());
            print("spectator window: the mirror and the top view beside the headset (--no-spectator turns it off)");
        } else {
            print("no spectator window: " + opened.error());
        }
    } else {
        print("no spectator window: " + windows_.reason());
    }
}

void XrSessionRun::prepare() {
    xr::DeviceSource& source = headset_.source();
    // Only once a runtime is there: without one, nothing is left behind.
    std::error_code ec;
    std::filesystem::create_directories(o_.out, ec);
    if (ec) throw InputError("cannot create '" + o_.out.string() + "': " + ec.message());
    wristOffset_ = xr::wristOffsetOf(headset_.input().handProfile());
    if (s_.loaded) {
        profileDevice_ = profileDevicesIn(*s_.loaded, source.devices(), o_.profile->string());
        print("fitted-avatars: loaded " + o_.profile->string() + ", skipping calibration");
        for (const std::string& line : describeProfile(*s_.loaded)) print(line);
        print("the profile's roles are the runtime's devices (OpenXR gives the roles; step 1 found them so "
              "last time): worn as then, its tracker offsets hold");
    }
    devices_.emplace(source);
    // The metadata's walk-in spot is the format's default, the stage origin facing -Z: headless
    // there is no avatar to walk into; rendered, the calibration places the avatar when step 4
    // begins and records a `walkin_spot` event then.
    if (!s_.loaded) {
        Recording header;
        header.metadata = {{"source", std::string("fitted-avatars session --xr") + (rendered_ ? "" : " --headless") +
                                          " (" + headset_.program().runtimeName() + ")"},
                           {"wrist_offset", formatText("%.17g,%.17g,%.17g", wristOffset_.x, wristOffset_.y, wristOffset_.z)}};
        header.wristOffset = wristOffset_;
        header.devices = source.devices();
        LiveCalibrationOptions live;
        live.calibration.spotShown = s_.spotShown;
        live.placeWalkinSpot = rendered_;  // the avatar waits beside the user, to walk into
        live.writeTo = s_.recordingPath();
        s_.calibration.emplace(std::move(header), live, print);
    }
    if (rendered_) stage_.emplace(*s_.avatar, s_.avatarName, source.devices(), o_.springBones);
    openPanel();
    latest_.resize(source.devices().size());
    print(s_.loaded ? "the exercises begin once every device of the profile is tracked"
                    : "stand in a T-pose and press a trigger");
}

void XrSessionRun::openPanel() {
    if (panelWanted()) {
        if (rendered_) panelUi_ = std::make_unique<DrawnPanelUi>(*plugin_.panel());
        else panelUi_ = std::make_unique<HeadlessPanelUi>(kPanelPixelsWide, kPanelPixelsHigh);
        panel_.emplace(*panelUi_, o_.out / "questionnaire.csv",
                       QuestionnaireResponse{o_.participant, 1, fittedConditionOf(s_.avatarName), s_.avatarName, {}},
                       print);
    }
    // Without --avatar the panel offers the presets while step 1 waits for its press.
    if (o_.chooseAvatar && !s_.loaded && panel_) {
        chooser_.emplace(s_.avatarName, rendered_);
        panel_->setChooser(&*chooser_);
        if (stage_) stage_->setPreview(true);
        print("avatar chooser: " + s_.avatarName + " for now; point a controller at another on the panel for a "
              "second to choose it (the trigger starts step 1)");
    }
}

// A chosen avatar built: it replaces the one in use everywhere, before this frame is drawn.
void XrSessionRun::adoptChosen() {
    Avatar chosen = chooser_->takeAvatar();
    if (rendered_) {
        // Into the object the stage and the renderers were given; one a renderer refuses (its
        // checks: joints, textures) is undone, and the avatar before stays.
        Avatar previous = std::move(*s_.avatar);
        *s_.avatar = std::move(chosen);
        try {
            plugin_.setAvatar(*s_.avatar);
            if (spectator_) spectator_->setAvatar(*s_.avatar);
        } catch (const std::invalid_argument& e) {
            *s_.avatar = std::move(previous);
            plugin_.setAvatar(*s_.avatar);
            if (spectator_) spectator_->setAvatar(*s_.avatar);
            const std::string why = chooser_->name() + " cannot be drawn (" + e.what() + ")";
            chooser_->refused(s_.avatarName, why);
            print("avatar chooser: " + why + "; " + s_.avatarName + " stays");
            return;
        }
        s_.skeleton = s_.avatar->skeleton;
    } else {
        s_.skeleton = std::move(chosen.skeleton);
    }
    s_.avatarName = chooser_->name();
    if (stage_) stage_->avatarChanged(s_.avatarName);
    if (panel_) panel_->refile(QuestionnaireResponse{o_.participant, 1, fittedConditionOf(s_.avatarName), s_.avatarName, {}});
    print("avatar chooser: " + s_.avatarName + " chosen");
}

// Calibrated (the profile saved or loaded): the avatar on the user, and the exercises.
void XrSessionRun::beginExercises(const ExerciseStart& start, XrTime at) {
    if (stage_) stage_->calibrated(*s_.profile, wristOffset_, start.hmd);
    mirrorFacing_ = start.hmd;
    calibratedAt_ = at;
    const ExerciseRunOptions::File file{
        o_.out / "exercises.csv",
        "fitted-avatars session --xr, the embodiment exercises (" + headset_.program().runtimeName() + ")"};
    exercises_ = headsetExercises(file, *s_.profile, s_.skeleton, s_.avatarName, wristOffset_,
                                  headset_.source().devices(), start, print, ScalingMethod::Fitted,
                                  o_.vmc && *o_.vmc);  // the stream's pose through the questionnaire
}

// The frame's devices: to the live calibration while it runs (the recording, the flow, the
// dropout rule, the walk-in spot); then the stage (and, --profile, the exercises' start where
// every device it names is first seen); then the exercises' core, on the same moment.
void XrSessionRun::readDevices(const XrFrameState& frame) {
    devices_->showing(frame.predictedDisplayTime);
    if (s_.calibration && !s_.calibration->ended()) s_.calibration->step(*devices_);
    else devices_->nextMoment();
    if (const std::optional<Frame>& f = devices_->frame()) followDevices(*f, frame.predictedDisplayTime);
    if (stage_ && !spotOnStage_ && s_.calibration && s_.calibration->placedSpot()) {
        stage_->setWalkinSpot(*s_.calibration->placedSpot());
        spotOnStage_ = true;
    }
    if (exercises_) exercises_->step(*devices_);
}

void XrSessionRun::followDevices(const Frame& f, XrTime displayTime) {
    for (const DeviceSample& d : f.samples) latest_[d.device] = d.pose;
    if (!mirrorFacing_) mirrorFacing_ = latest_[index(BodyPart::Head)];
    if (stage_) stage_->addFrame(f);
    if (s_.loaded && !s_.profile)
        if (const std::optional<ExerciseStart> start = exerciseStartFromProfile(profileDevice_, latest_, f.time)) {
            for (const std::string& w : roleWarnings(profileDevice_, latest_)) print(w);
            s_.profile = *s_.loaded;
            coupleAvatar(*s_.profile, s_.skeleton, s_.avatarName, ScalingMethod::Fitted, WalkinMode::Measured, print,
                         s_.spotShown);
            beginExercises(*start, displayTime);
        }
}

void XrSessionRun::tendChooser() {
    if (!chooser_) return;
    const CalibrationFlow& flow = s_.calibration->flow();
    if (chooser_->open() && flow.step() != CalibrationStep::TPose) {
        chooser_->close();
        if (stage_) stage_->setPreview(false);
        print("avatar chooser closed: step 1 began with " +
              (chooser_->building().empty() ? s_.avatarName : chooser_->building() + " (still being built)"));
    }
    if (!chooser_->building().empty() && chooser_->building() != buildingSaid_) {
        buildingSaid_ = chooser_->building();
        print("avatar chooser: building " + buildingSaid_ + "...");
    }
    // Step 4 shows the avatar and the calibration's end fits it: it must be there by then.
    if (!chooser_->open() && !chooser_->building().empty() && flow.step() >= CalibrationStep::WalkIn)
        chooser_->waitForBuild();
    if (chooser_->finishBuild()) {
        adoptChosen();
    } else if (!chooser_->error().empty() && chooser_->error() != buildingSaid_) {
        buildingSaid_ = chooser_->error();
        print("avatar chooser: " + chooser_->error() + "; " + s_.avatarName + " stays");
    }
}

// Calibrated: the profile is saved at once, whatever happens to the session next.
void XrSessionRun::saveWhenCalibrated(const XrFrameState& frame) {
    if (!s_.calibration || !s_.calibration->done() || s_.profile) return;
    s_.profile = s_.calibration->flow().profile();
    coupleAvatar(*s_.profile, s_.skeleton, s_.avatarName, ScalingMethod::Fitted, WalkinMode::Measured, print,
                 s_.spotShown);
    writeProfile(o_.out / "profile.json", *s_.profile);
    std::printf("profile written to %s\n", (o_.out / "profile.json").c_str());
    beginExercises(exerciseStartAtWalkin(*s_.profile), frame.predictedDisplayTime);
}

// The VMC stream: the exercises' pose once they have one, else the calibration's state.
void XrSessionRun::streamVmc(const XrFrameState& frame) {
    const std::optional<double> now = headset_.source().secondsAt(frame.predictedDisplayTime);
    if (!o_.vmc || !now || !headset_.program().focused()) return;
    if (exercises_ && exercises_->posed())
        o_.vmc->posed(*now, exercises_->fittedSkeleton(), exercises_->joints(), !exercises_->paused());
    else if (calibrating())
        o_.vmc->calibrating(*now, s_.calibration->flow().step(), !calibrationPaused());
    else
        o_.vmc->status(*now, VmcCalibrationState::Calibrated, false);
}

void XrSessionRun::panelFrame(const Pose& facing, render::RenderScene& scene, bool questionnaireTurn, double dt) {
    if (stage_) panel_->setWalkinTopView(stage_->walkinTopView(calibration()));
    const std::string paused = calibrationPaused()                   ? s_.calibration->pausedFor()
                               : exercises_ && exercises_->paused() ? exercises_->pausedFor()
                                                                    : std::string();
    panel_->frame(calibration(), paused, facing, headset_.source().lastRead(), questionnaireTurn,
                  std::clamp(dt, 0.0, 0.1), scene);
}

// One moment for the eyes and the window (the pose solver runs once a frame), the panel, the
// frame ended; then the spectator window, and the session's end asked for once it is over.
void XrSessionRun::showFrame(const XrFrameState& frame) {
    std::optional<LiveStage::Moment> moment;
    if (stage_ && (frame.shouldRender || spectator_)) moment = stage_->moment(calibration());
    const double dt = panelClock_.secondsAt(frame);
    // The questionnaire's turn comes when the exercises are over (they begin at calibration,
    // with the calibrated avatar in the mirror).
    const bool questionnaireTurn = calibratedAt_ && frame.predictedDisplayTime - *calibratedAt_ >= kShowCalibratedNs &&
                                   exercises_ && exercises_->done();
    // The camera is each eye's (the plugin's), not the shot's.
    if (moment && frame.shouldRender) {
        render::RenderScene scene = LiveStage::shotOf(*moment, render::View::FirstPerson, 1.0).scene;
        if (exercises_) exercises_->addProps(scene, true);
        if (panel_) panelFrame(moment->facing, scene, questionnaireTurn, dt);
        plugin_.setScene(std::move(scene));
    } else if (panel_ && !rendered_ && mirrorFacing_ && headset_.program().focused()) {
        render::RenderScene undrawn;  // the panel's quad and rays, which nothing draws
        panelFrame(*mirrorFacing_, undrawn, questionnaireTurn, dt);
    }
    panelClock_.frameEnded(frame, rendered_, headset_.program().focused());
    headset_.program().endFrame(frame);
    if (spectator_ && moment && !spectator_->draw(*moment, plugin_.scene())) {
        print(formatText("the spectator window was closed after %d frames; the headset session goes on",
                         spectator_->framesDrawn()));
        spectator_.reset();
    }
    // The exercises over and, with the panel, the questionnaire answered, the session ends (the
    // runtime may end it first).
    if (exercises_ && exercises_->done() && (!panel_ || panel_->finished()) && !exitAsked_) {
        headset_.program().requestExit();
        exitAsked_ = true;
    }
}

void XrSessionRun::frame(const XrFrameState& frame) {
    if (headset_.program().focused()) readDevices(frame);
    tendChooser();
    saveWhenCalibrated(frame);
    streamVmc(frame);
    showFrame(frame);
}

std::string XrSessionRun::finish() {
    if (s_.calibration) s_.calibration->close();
    if (exercises_) {
        exercises_->close();
        print("the exercises' devices recorded to " + exercises_->file().string());
    }
    if (exercises_) print(exercises_->summary());
    if (o_.vmc) o_.vmc->summary();
    if (panel_ && s_.profile && !panel_->finished())
        print("the session ended before the questionnaire was answered: nothing written to " +
              (o_.out / "questionnaire.csv").string());
    if (spectator_) {
        std::printf("spectator: %d frames drawn in the window\n", spectator_->framesDrawn());
        spectator_.reset();  // before the validation layer's count is read
    }
    return rendered_ ? finishDrawnSession(plugin_, panel_.has_value()) : std::string();
}

}  // namespace

int runXrSession(const XrSessionOptions& options) {
    XrSessionOutcome outcome(options);
    if (const int failed = runXrLive("session", "calibration needs", [&] { return std::make_unique<XrSessionRun>(outcome); })) return failed;
    return outcome.status();
}

}  // namespace fa
