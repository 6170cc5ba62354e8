#pragma once
// The desktop window's side of the guided session (desktop_session.h): the session with the
// simulated user, what the window has seen of each device, the avatar it shows, after the
// walk-in the embodiment exercises, and what the guide panel and the questionnaire show. The
// window loop draws what this holds; this draws only the questionnaire, which it answers.
// From a saved profile (`session --profile FILE` in the window) there is no calibration: the
// profile stands for its result, and the exercises begin as soon as the window starts them.
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "avatar.h"
#include "desktop_panel.h"
#include "embodiment_exercises.h"
#include "exercising_user_devices.h"
#include "guided_session.h"
#include "scene.h"
#include "vmc_session_stream.h"

namespace fa {

// FITTED_AVATARS_DESKTOP_ADJUST=KEY=METRES[,KEY=METRES...] (keys: arm_length_left,
// arm_length_right, leg_length, torso_length, shoulder_width, head_center_x, _y, _z): the fine
// adjustment a scripted run makes once calibrated, as if those sliders were moved and Save
// pressed: `from` (the sliders as they stand) with the named ones set. None when unset;
// InputError naming the variable for a bad one.
std::optional<AdjustmentChange> scriptedAdjustment(const AdjustmentChange& from = {});

class DesktopSessionState {
public:
    DesktopSessionState(const GuidedSessionOptions& o, const Avatar& avatar, const std::string& avatarName,
                        const CalibrationLog& print)
        : o_(o), avatar_(&avatar), avatarName_(avatarName),
          print_(print), session_(std::in_place, o, [this](const std::string& line) { note(line); }) {}
    // From `profile`, saved by an earlier calibration (its walk-in gives the offsets): the
    // simulated user of `o` wears its devices, as the study's user does (EmbodimentExercises).
    DesktopSessionState(const GuidedSessionOptions& o, const Profile& profile, const Avatar& avatar,
                        const std::string& avatarName, const CalibrationLog& print);

    // Plays the simulated user up to `time` (seconds). Returns false once the calibration has
    // ended (the session then has its result); from a profile, at once.
    bool advanceTo(double time);
    // The calibration's result; from a profile, the profile with the simulated user's wrists.
    GuidedSessionResult finish();
    bool fromProfile() const { return !session_; }
    // After save(): the exercises (free movement, the touch prompts, the basketball game), the
    // fitted avatar driven by the simulated user doing them.
    void startExercises(const GuidedSessionResult& r);
    // The exercises are over (the user then stands in front of the mirror).
    bool exercisesDone() const { return exercises_ && exercises_->phase() == ExercisePhase::Done; }

    // This frame for the VMC stream (vmc_session_stream.h), at `clock` seconds: the avatar's
    // pose once the exercises pose it, else the calibration's state (from a profile, calibrated
    // with no pose until every device is seen).
    void streamTo(VmcSessionStream& vmc, double clock) const;
    // The devices by role and the avatar's palette now; false before the roles are known.
    bool poseNow(PerBodyPart<Pose>& out_devices, std::vector<glm::mat4>& out_palette);
    const Pose& facing() const { return facing_; }
    GuideState guide() const;
    // Before step 1 (the chooser): the avatar the session fits and shows.
    void setAvatar(const Avatar& avatar, const std::string& name) {
        avatar_ = &avatar;
        avatarName_ = name;
    }
    bool calibrated() const { return exercises_ != nullptr; }
    // The fine adjustment's sliders now (a loaded profile's own change to begin with).
    const AdjustmentChange& adjustment() const { return adjustment_; }
    // Once calibrated: the fine adjustment's change (profile_adjustment.h), the avatar in the
    // mirror refitted with it at once; a change refused is said in the panel, the fit kept.
    void adjust(const AdjustmentChange& change);
    // The change made to the profile saved at `file` (the calibration's), written atomically,
    // said in the panel and on stdout with the plausibility warnings. False when refused.
    bool saveAdjustment(const std::filesystem::path& file);
    // The basketball game's ball and basket, once it has begun (seen in the mirror and the top view).
    void addProps(render::RenderScene& scene) const;
    // The questionnaire over the mirror in its phase and after (its scores): the mouse's
    // answers go to the exercises, and the response, once given, is saved to `csv`.
    void questionnaire(float x, float y, float width, float height, const std::filesystem::path& csv);
    bool questionnaireShown() const {
        return exercises_ && (exercises_->phase() == ExercisePhase::Questionnaire || exercises_->response());
    }
    // Step 2 as Fig. 5 shows it: the points captured so far and the sphere fitted through them,
    // growing as they arrive (the hips' captures are in the root tracker's frame: not drawn).
    void addCaptures(render::RenderScene& scene) const;

private:
    void note(const std::string& line) {
        if (print_) print_(line);
        std::fflush(stdout);  // a window is watched live: each step's line as it passes
        log_.push_back(line);
        if (log_.size() > 5) log_.pop_front();
    }

    GuidedSessionOptions o_;  // first: session_ is made from it
    const Avatar* avatar_;    // outlives the session
    std::string avatarName_;
    CalibrationLog print_;
    std::deque<std::string> log_;
    std::optional<GuidedSession> session_;  // none from a profile
    std::optional<Profile> saved_;          // the profile, when the session started from one
    bool running_ = true;
    size_t framesSeen_ = 0;
    std::vector<std::optional<Pose>> latest_;  // by recording device: its last pose
    Pose facing_{};
    bool haveFacing_ = false, tposeFacing_ = false;
    double time_ = 0, calibratedAt_ = 0;
    std::optional<std::vector<glm::mat4>> waiting_;  // step 3's avatar, before the walk-in
    std::unique_ptr<WindowExercises> run_;          // after the walk-in: the exercises' core
    EmbodimentExercises* exercises_ = nullptr;         // run_'s rules
    bool exerciseFacing_ = false;
    std::string savedTo_;  // the questionnaire's CSV, once written
    AdjustmentChange adjustment_;  // the fine adjustment's sliders
    std::string adjustmentNote_;   // what the last save or refusal said
};

}  // namespace fa
