#pragma once
// The simulated user doing the embodiment exercises, as the window's device source for the
// exercises' core (exercise_run.h): the body that was calibrated (ExercisingSimUser), wearing
// the same devices, which report as in the session (SimulatedDeviceStream: noise, dropouts,
// uneven sample times), standing where the walk-in left it. What it reaches for the rules say
// (EmbodimentExercises::steer), as the session's prompts drive the PromptedSimUser.
// WindowExercises is the window's whole exercises: this source feeding the core.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "avatar.h"
#include "exercise_run.h"
#include "guided_session.h"
#include "simulation.h"
#include "simulation_prompted_exercises.h"

namespace fa {

class ExercisingUserDevices final : public LiveDeviceSource {
public:
    // The user of `options` (its body, seed and noise; the calibration's outages are at its own
    // times, so none here), at home where the walk-in left it. It wears the devices the way
    // `profile` names them: the same ids where the profile was calibrated with this user, else
    // (a profile of another calibration, the study's) each device in the role the profile gives
    // its part, as session_with_profile's exercises wear them.
    ExercisingUserDevices(const GuidedSessionOptions& options, const Profile& profile);

    const std::vector<RecordedDevice>& devices() const override { return devices_; }
    // The next sample time, up to playTo's (seconds from the exercises' start); nothing past it.
    std::optional<double> nextMoment() override;
    std::optional<Frame> devicesAt(SessionPrompt prompt) override;
    void playTo(double seconds) { until_ = seconds; }

    // Where the game puts its balls and baskets: around home, facing the mirror.
    BasketballRoom room() const;
    ExercisingSimUser& user() { return user_; }
    const SimJoints& joints() const { return joints_; }  // the body at the latest moment

private:
    SimulatedDeviceStream stream_;
    ExercisingSimUser user_;
    std::vector<RecordedDevice> devices_;  // the stream's, ids as worn
    SimJoints joints_{};
    std::optional<double> pending_;  // the stream's next sample time, not yet played
    double until_ = 0, time_ = 0;
};

// The window's exercises (the desktop session's and the desktop study's): the simulated user
// above feeding the core, the avatar's spring bones swung where options.springBones says.
class WindowExercises {
public:
    // `result`: the guided session that just calibrated (or, from a profile, the profile with
    // the user's wrists). Throws InputError as coupleAvatar does.
    WindowExercises(const GuidedSessionOptions& options, const GuidedSessionResult& result, const Avatar& avatar,
                       const std::string& avatarName, const ExercisePlan& plan = {}, CalibrationLog print = {});
    // Plays up to `seconds` of exercise time (from 0, non-decreasing).
    void advanceTo(double seconds);

    ExerciseRun& run() { return *run_; }
    const ExerciseRun& run() const { return *run_; }
    EmbodimentExercises& exercises() { return run_->exercises(); }
    const EmbodimentExercises& exercises() const { return run_->exercises(); }

private:
    ExercisingUserDevices devices_;  // first: the run's rules steer its user
    std::unique_ptr<ExerciseRun> run_;
};

}  // namespace fa
