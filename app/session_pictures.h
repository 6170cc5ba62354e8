#pragma once
// The headless session's picture of each step (issue 7, "without a display"): what the user
// would have seen in front of the mirror at that moment, drawn by the renderer on whatever
// Vulkan device there is (lavapipe without a GPU).
//   step1_tpose.png             mirror view at the T-pose press: the devices, coloured by role
//   step2a_arm_circles.png      mirror view when the shoulders converged: both controllers'
//                               captured points and the spheres fitted to them (Fig. 5)
//   step2b_head_rotations.png   mirror view when the neck converged (or 2b was skipped): the
//                               HMD's captured points and the neck's sphere
//   step2c_leg_swings.png       mirror view when the hips converged (or 2c ended)
//   step3_fitted_avatar.png     mirror view: the fitted avatar waiting at the walk-in spot
//   step4_walkin_mirror.png     mirror view at the walk-in press: the avatar on the user
//   step4_walkin_top.png        the top view then: avatar and trackers from above (Fig. 9)
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "avatar.h"
#include "calibration_flow.h"
#include "profile.h"
#include "recording.h"
#include "scene.h"
#include "skeleton_fit.h"
#include "sphere_fit.h"

namespace fa {

// One sphere of step 2 as it stood when its step ended: the limb end's captured points (stage
// space, the body's sway taken out, as calibration fitted them) and the fit, if it converged.
struct CapturedSphere {
    std::vector<Vec3> points;
    std::optional<SphereFit> fit;
};

// When each step ended (calibrateRecording's StepEndLog): the moments the pictures show; and,
// noted with the flow (its StepEndView), what step 2 had captured by then.
struct StepTimes {
    double tpose = 0, armCircles = 0, headRotations = 0, legSwings = 0, walkin = 0;
    CapturedSphere leftShoulder, rightShoulder;  // at the end of 2a
    CapturedSphere neck;                         // at the end of 2b (no points when it was skipped)
    void note(CalibrationStep ended, double time);  // a StepEndLog
    void note(CalibrationStep ended, double time, const CalibrationFlow& flow);  // a StepEndView
};

// What the picture of a step draws of step 2's captures (scene.h): the shoulders' after 2a,
// the neck's after 2b, each in the colour of the device that made it (left controller red,
// right green, HMD yellow); nothing for the other steps.
struct Step2Drawing {
    std::vector<render::CapturedPoints> points;
    std::vector<render::FittedSphere> spheres;
};
Step2Drawing step2Drawing(const StepTimes& times, CalibrationStep step);

struct StepPicture {
    std::string file;     // "step1_tpose.png"
    std::string caption;  // what it shows, printed by the session
    double time = 0;      // seconds into the recording
};

// Renders and writes every picture into `dir` (each file atomically). `avatar` must be the
// avatar the profile's offsets name. `times` noted with the flow gives steps 2a and 2b their
// point clouds and spheres; noted without, those pictures show none. Returns what was written; throws render::GpuError (a
// std::runtime_error) when there is no Vulkan device, or when FA_VULKAN_VALIDATION is set and
// the validation layer reported a warning or an error.
// `only`, when not empty: the files to write, the others left out (a redone step's session).
// springBones: the avatar's spring bones swing in the posed pictures (recordedMoment).
std::vector<StepPicture> writeStepPictures(const Recording& recording, const Profile& profile, const Avatar& avatar,
                                           const std::string& avatarName, const StepTimes& times,
                                           const std::filesystem::path& dir, const std::set<std::string>& only,
                                           bool springBones);

// The skinning palette of the avatar fitted to `profile` standing in its T-pose at `spot`,
// waiting for the user to walk in (§3.4), in stage space: step 3's picture, the window's and
// the headset's.
std::vector<glm::mat4> waitingAtSpot(const Avatar& avatar, const Profile& profile, const WalkinSpot& spot);
// The same avatar's joints in stage space (each joint's transform, the fitted skeleton's order)
// and that skeleton: where its body parts are, for the walk-in's top view.
struct WaitingJoints {
    FittedSkeleton fitted;
    std::vector<glm::dmat4> world;
};
WaitingJoints waitingJointsAtSpot(const Avatar& avatar, const Profile& profile, const WalkinSpot& spot);
// waitingAtSpot's palette from joints waitingJointsAtSpot made.
std::vector<glm::mat4> waitingPalette(const WaitingJoints& joints, const Avatar& avatar);

// `session --profile` (no calibration): the pictures a loaded profile allows.
//   step3_fitted_avatar.png     the fitted avatar waiting at `spot`, the user at `exercise`'s start
//   exercise_arms.png           only when the profile has a walk-in (so offsets): the avatar on
//   exercise_legs.png           the user in the middle of each exercise, driven by the profile
// Each exercise recording's devices must carry the profile's role ids. Throws as writeStepPictures.
struct ExerciseRecording {
    const Recording* recording = nullptr;
    std::string file;     // "exercise_arms.png"
    std::string caption;
    double time = 0;      // the moment drawn, seconds into that recording
};
std::vector<StepPicture> writeProfilePictures(const Profile& profile, const Avatar& avatar, const std::string& avatarName,
                                              const WalkinSpot& spot, const std::vector<ExerciseRecording>& exercises,
                                              const std::filesystem::path& dir, bool springBones);

}  // namespace fa
