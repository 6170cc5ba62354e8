#include "xr_study.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

#include "controller_models.h"
#include "error.h"
#include "panel_layout.h"
#include "panel_ui.h"
#include "recording_io.h"
#include "session_with_profile.h"
#include "study_run.h"
#include "text.h"
#include "xr_exercises.h"
#include "xr_failure.h"
#include "xr_headset.h"
#include "xr_live_devices.h"
#include "xr_profile_start.h"
#include "xr_questionnaire.h"
#include "xr_session_scene.h"

namespace fa {
namespace {

void print(const std::string& line) { sayLine(line); }
int fail(const std::string& line) { return failLine("study", line); }

// What the study left, read once the headset is gone: how far it came.
int studyStatus(const StudyRun& study, const std::filesystem::path& csv) {
    if (study.current() < 0)
        return fail("the OpenXR session ended before every device the profile names was tracked, so the exercises "
                    "never began");
    if (!study.complete())
        return fail(formatText("the OpenXR session ended during condition %d of %d (%s): %d questionnaires saved to %s",
                               study.placeInOrder(), study.conditions(), study.condition().name().c_str(),
                               study.saved(), csv.c_str()));
    // Every condition ran, but a row that could not be written is a lost answer: not a study.
    if (study.saved() < study.answered())
        return fail(formatText("%d of %d questionnaires could not be saved to %s (said above); the %d saved are there",
                               study.answered() - study.saved(), study.conditions(), csv.c_str(), study.saved()));
    return 0;
}

// The live study over the study's core (study_run.h, which outlives it with the avatars): the
// runtime, the eyes' views and what the frame loop keeps, one named step per method. The
// plugin is declared before the program, so that it outlives the session; no avatar yet: each
// condition hands it its own.
class XrStudyRun : public XrLive {
public:
    XrStudyRun(const StudyParticipant& who, const std::string& profilePath, const std::filesystem::path& csv,
               const std::filesystem::path& dir, bool rendered, bool springBones, StudyRun& study);
    XrHeadset& headset() override { return headset_; }
    // The profile's devices found, the avatars made, the order said.
    void prepare() override;
    void frame(const XrFrameState& frame) override;
    std::string finish() override;

private:
    void begin(const ExerciseStart& start);
    ExerciseStart startHere() const;
    void readDevices(const XrFrameState& frame);
    void panelFrame(const Pose& mirrorFacing, render::RenderScene& scene, double dt);

    const StudyParticipant& who_;
    const std::string& profilePath_;
    const std::filesystem::path &csv_, &dir_;
    const bool rendered_, springBones_;
    StudyRun& study_;  // its avatars made once the runtime is there
    render::XrVulkanPlugin plugin_;
    XrHeadset headset_;
    std::optional<XrLiveDevices> devices_;  // the input as the exercises' device source
    Vec3 wristOffset_{0.0};
    PerBodyPart<int> profileDevice_{};
    std::unique_ptr<PanelUi> panelUi_;
    std::optional<LiveStage> stage_;  // rendered: the condition's avatar on the user, in the mirror
    // Each condition's, recorded as session --xr's exercises.csv are:
    // DIR/<id>_<order>_<condition>_exercises.csv, for `animate` with the condition's avatar.
    std::unique_ptr<ExerciseRun> exercises_;  // the exercises' core (xr_exercises.h)
    std::vector<std::filesystem::path> recorded_;
    std::optional<HeadsetPanel> panel_;
    Pose facing_;  // the HMD where the condition began: the mirror, and the panel beside it, stand before it
    std::vector<std::optional<Pose>> latest_;
    double lastFrameTime_ = 0;
    PanelClock panelClock_;
    bool exitAsked_ = false;
};

XrStudyRun::XrStudyRun(const StudyParticipant& who, const std::string& profilePath, const std::filesystem::path& csv,
                       const std::filesystem::path& dir, bool rendered, bool springBones, StudyRun& study)
    : who_(who), profilePath_(profilePath), csv_(csv), dir_(dir), rendered_(rendered), springBones_(springBones),
      study_(study), plugin_({.avatar = nullptr, .validation = vulkanValidationRequested()}), headset_(plugin_, rendered) {
    if (rendered) print("no spectator window in the study: each eye only");
}

void XrStudyRun::prepare() {
    xr::DeviceSource& source = headset_.source();
    devices_.emplace(source);
    wristOffset_ = xr::wristOffsetOf(headset_.input().handProfile());
    profileDevice_ = profileDevicesIn(who_.profile, source.devices(), profilePath_);
    print("fitted-avatars: loaded " + profilePath_ + ", skipping calibration");
    for (const std::string& line : describeProfile(who_.profile)) print(line);
    // Only once a runtime is there and the profile fits it: without one, nothing is left behind.
    const StudyAvatars& avatars = study_.makeAvatars();
    print("DA for " + who_.id + ": " + avatars.daName + ", written to " +
          (dir_ / (who_.id + "_" + avatars.daName + ".glb")).string());
    std::string orderLine;
    for (const StudyCondition& c : study_.order()) orderLine += (orderLine.empty() ? "" : ", ") + c.name();
    print(formatText("the conditions in row %d of the Latin square: %s", who_.index % 4, orderLine.c_str()));
    print("the first condition's exercises begin once every device of the profile is tracked");
    if (rendered_) panelUi_ = std::make_unique<DrawnPanelUi>(*plugin_.panel());
    else panelUi_ = std::make_unique<HeadlessPanelUi>(kPanelPixelsWide, kPanelPixelsHigh);
    latest_.resize(source.devices().size());
}

// The condition just begun in the core: its avatar, fitted as it says, in the exercises; its panel.
void XrStudyRun::begin(const ExerciseStart& start) {
    const StudyCondition& c = study_.condition();
    const int k = study_.current();
    const Avatar& avatar = study_.avatar();
    const std::string& name = study_.avatarName();
    print(formatText("condition %d of %d: %s, the avatar %s %s; the exercises begin", k + 1, study_.conditions(),
                     c.name().c_str(), name.c_str(), c.method == ScalingMethod::Uniform ? "scaled uniformly" : "fitted"));
    if (exercises_) exercises_->close();
    exercises_.reset();
    const ExerciseRunOptions::File file{
        dir_ / formatText("%s_%d_%s_exercises.csv", who_.id.c_str(), k + 1, c.name().c_str()),
        "fitted-avatars study --xr, participant " + who_.id + ", condition " + c.name() +
            ", the embodiment exercises (" + headset_.program().runtimeName() + ")"};
    exercises_ = headsetExercises(file, who_.profile, avatar.skeleton, name, wristOffset_, headset_.source().devices(),
                                  start, print, c.method);
    recorded_.push_back(file.path);
    if (rendered_) {
        // The eyes draw this condition's avatar from now on; nothing of the last one's palette
        // is left in the scene.
        plugin_.setScene({});
        plugin_.setAvatar(avatar);
        stage_.reset();
        stage_.emplace(avatar, name, headset_.source().devices(), springBones_);
        stage_->calibrated(who_.profile, wristOffset_, start.hmd, c.method);
    }
    panel_.reset();
    panel_.emplace(*panelUi_, csv_, study_.row(), print);  // the panel writes the core's row
    facing_ = start.hmd;
}

ExerciseStart XrStudyRun::startHere() const {
    return {lastFrameTime_, *latest_[profileDevice_[index(BodyPart::Root)]], *latest_[profileDevice_[index(BodyPart::Head)]]};
}

void XrStudyRun::readDevices(const XrFrameState& frame) {
    devices_->showing(frame.predictedDisplayTime);
    devices_->nextMoment();
    const std::optional<Frame>& f = devices_->frame();
    if (!f) return;
    for (const DeviceSample& s : f->samples) latest_[s.device] = s.pose;
    lastFrameTime_ = f->time;
    if (study_.current() < 0)
        if (const std::optional<ExerciseStart> start = exerciseStartFromProfile(profileDevice_, latest_, f->time)) {
            for (const std::string& w : roleWarnings(profileDevice_, latest_)) print(w);
            study_.beginNext();
            begin(*start);
        }
    if (exercises_) exercises_->step(*devices_);
    if (stage_) stage_->addFrame(*f);
}

// The questionnaire's turn comes when the condition's exercises are over; its "done" ends the
// condition, and the next begins at that frame.
void XrStudyRun::panelFrame(const Pose& mirrorFacing, render::RenderScene& scene, double dt) {
    const bool before = panel_->submitted();
    if (exercises_->questionnaireTurn()) study_.exercisesOver();
    panel_->frame(nullptr, exercises_->paused() ? exercises_->pausedFor() : "", mirrorFacing,
                  headset_.source().lastRead(), exercises_->done(), std::clamp(dt, 0.0, 0.1), scene);
    if (!panel_->submitted() || before) return;
    study_.submitted(panel_->saved());
    print(formatText("condition %d of %d (%s) over: %s", study_.placeInOrder(), study_.conditions(),
                     study_.condition().name().c_str(), exercises_->summary().c_str()));
    // The next condition counts from this click, as the runtime's user does.
    if (study_.beginNext()) begin(startHere());
}

void XrStudyRun::frame(const XrFrameState& frame) {
    if (headset_.program().focused()) readDevices(frame);
    const double dt = panelClock_.secondsAt(frame);
    std::optional<LiveStage::Moment> moment;
    if (stage_ && frame.shouldRender) moment = stage_->moment(nullptr);
    if (moment) {
        // The camera is each eye's (the plugin's), not the shot's.
        render::RenderScene scene = LiveStage::shotOf(*moment, render::View::FirstPerson, 1.0).scene;
        exercises_->addProps(scene, true);
        const int shown = study_.current();
        panelFrame(moment->facing, scene, dt);
        // A "done" that began the next condition: its avatar is drawn from its own first moment on.
        if (study_.current() == shown) plugin_.setScene(std::move(scene));
    } else if (panel_ && !rendered_ && headset_.program().focused()) {
        render::RenderScene undrawn;  // the panel's quad and rays, which nothing draws
        panelFrame(facing_, undrawn, dt);
    }
    panelClock_.frameEnded(frame, rendered_, headset_.program().focused());
    headset_.program().endFrame(frame);
    // The last questionnaire answered and its scores shown, the session ends (the runtime may
    // end it first).
    if (study_.complete() && panel_->finished() && !exitAsked_) {
        headset_.program().requestExit();
        exitAsked_ = true;
    }
}

std::string XrStudyRun::finish() {
    if (exercises_) exercises_->close();
    for (const std::filesystem::path& file : recorded_) print("the exercises' devices recorded to " + file.string());
    return rendered_ ? finishDrawnSession(plugin_, true) : std::string();
}

}  // namespace

int runXrStudy(const StudyParticipant& who, const std::string& profilePath, const std::filesystem::path& csv,
               const std::filesystem::path& dir, bool headless, bool springBones) {
    requireWalkin(who.profile);
    StudyRun study(who, csv, dir);
    const auto make = [&] { return std::make_unique<XrStudyRun>(who, profilePath, csv, dir, !headless, springBones, study); };
    if (const int failed = runXrLive("study", "the study's exercises need", make)) return failed;
    return studyStatus(study, csv);
}

}  // namespace fa
