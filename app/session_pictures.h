#pragma once
// The headless session's picture of each step (issue 7, "without a display"): what the user
// would have seen in front of the mirror at that moment, drawn by the renderer on whatever
// Vulkan device there is (lavapipe without a GPU).
//   step1_tpose.png             mirror view at the T-pose press: the devices, coloured by role
//   step2a_arm_circles.png      mirror view when the shoulders converged
//   step2b_head_rotations.png   mirror view when the neck converged (or 2b was skipped)
//   step2c_leg_swings.png       mirror view when the hips converged (or 2c ended)
//   step3_fitted_avatar.png     mirror view: the fitted avatar waiting at the walk-in spot
//   step4_walkin_mirror.png     mirror view at the walk-in press: the avatar on the user
//   step4_walkin_top.png        the top view then: avatar and trackers from above (Fig. 9)
#include <filesystem>
#include <string>
#include <vector>

#include "avatar.h"
#include "calibration_flow.h"
#include "profile.h"
#include "recording.h"

namespace fa {

// When each step ended (calibrateRecording's StepEndLog): the moments the pictures show.
struct StepTimes {
    double tpose = 0, armCircles = 0, headRotations = 0, legSwings = 0, walkin = 0;
    void note(CalibrationStep ended, double time);  // a StepEndLog
};

struct StepPicture {
    std::string file;     // "step1_tpose.png"
    std::string caption;  // what it shows, printed by the session
    double time = 0;      // seconds into the recording
};

// The fitted avatar standing in its T-pose at the walk-in spot, waiting for the user (§3.4):
// its skinning palette in stage space. Also what the live session shows in step 4.
std::vector<glm::mat4> waitingAvatarPalette(const Avatar& avatar, const Profile& profile, const WalkinSpot& spot);

// Renders and writes every picture into `dir` (each file atomically). `avatar` must be the
// avatar the profile's offsets name. Returns what was written; throws render::GpuError (a
// std::runtime_error) when there is no Vulkan device, or when FA_VULKAN_VALIDATION is set and
// the validation layer reported a warning or an error.
std::vector<StepPicture> writeStepPictures(const Recording& recording, const Profile& profile, const Avatar& avatar,
                                           const std::string& avatarName, const StepTimes& times,
                                           const std::filesystem::path& dir);

}  // namespace fa
