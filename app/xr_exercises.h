#pragma once
// The embodiment exercises in the headset (§4.2.2), after `session --xr`'s calibration or in
// each of `study --xr`'s conditions: free movement in front of the mirror, the touch prompts,
// the basketball game, with the times, seed and room of headset_exercises.h, judged by the
// exercises' core (exercise_run.h) on OpenXR input, with its dropout pause. Each prompt is
// printed as a line and shown in the scene as a sphere on the avatar's joint to touch, in the
// colour of the hand to touch it with (left red, right blue, as the game's balls); the
// questionnaire panel in the scene is not here (it follows the exercises, xr_questionnaire.h).
#include <memory>
#include <string>
#include <vector>

#include "exercise_run.h"
#include "headset_exercises.h"

namespace fa {

// Where the exercises begin (headset_exercises.h): the clock's zero and the room's place.
struct ExerciseStart {
    double time = 0;  // seconds, Frame::time's clock
    Pose root, hmd;   // stage space: the room stands under the root, facing where the HMD faces
};
// Calibrated in this session: the walk-in press (profile.walkin), which the simulator's user knows too.
ExerciseStart exerciseStartAtWalkin(const Profile& profile);

// The exercises' core (exercise_run.h) as both headset verbs run it, fed by OpenXR input
// (xr_live_devices.h): the headset's plan and seed (FITTED_AVATARS_EXERCISE_SEED), the room
// where they begin, their recording in `file` (session --xr's DIR/exercises.csv, study --xr's
// one a condition). `profile`: the session's, calibrated; `devices`: the session's, in UserPath
// order; `method`: how the avatar is fitted (the study's uniform conditions); `followWhenDone`:
// the VMC stream's pose through the questionnaire. Throws InputError where the profile names a
// device the session lacks, or for a bad FITTED_AVATARS_EXERCISE_SEED, before the file is made.
std::unique_ptr<ExerciseRun> headsetExercises(const ExerciseRunOptions::File& file, const Profile& profile,
                                              const Skeleton& skeleton, const std::string& avatarName,
                                              const Vec3& wristOffset, const std::vector<RecordedDevice>& devices,
                                              const ExerciseStart& start, CalibrationLog print,
                                              ScalingMethod method = ScalingMethod::Fitted, bool followWhenDone = false);

// The headset's plan (headset_exercises.h's times), no questionnaire, the avatar fitted by `method`.
ExercisePlan headsetExercisePlan(ScalingMethod method = ScalingMethod::Fitted);

}  // namespace fa
