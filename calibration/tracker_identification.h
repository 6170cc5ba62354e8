#pragma once
// Step 1, Algorithm 1: which device is where on the body, from one T-pose.
#include <span>
#include <string>

#include "plane_fit.h"
#include "profile.h"
#include "recording.h"

namespace fa {

struct DeviceInTPose {
    int device = 0;  // index into Recording::devices
    DeviceKind kind = DeviceKind::Tracker;
    Pose pose;
};

// The user's own frame at the T-pose: origin at the HMD, forward where the body plane's
// normal points (oriented by the HMD's forward), right and up.
struct UserFrame {
    Vec3 origin{0.0};
    Vec3 forward{0, 0, -1};
    Vec3 right{1, 0, 0};
    Vec3 up{0, 1, 0};
};

struct TrackerIdentification {
    PerBodyPart<int> device{};  // device index by body part
    UserFrame frame;
    Plane plane;
};

// Algorithm 1, made right for OpenXR's right-handed stage and for any body:
//  - the plane by eigen decomposition, oriented so its normal agrees with the HMD's forward;
//  - right = forward x up (the paper's u = v x n is the user's right only in Unity's
//    left-handed space; here it is the left);
//  - left and right decided by comparing the pair with each other, not by the sign relative
//    to the HMD, so a head held off-centre cannot put both hands on one side;
//  - the root is the highest tracker and the feet the two lowest: true for any standing
//    human, where the paper's fixed 0.8 m fails for children and tall adults.
// Throws InputError naming what is wrong with the pose (not one HMD, two controllers and three
// trackers; the HMD not facing the body plane; hands not spread; trackers not stacked).
TrackerIdentification identifyTrackers(std::span<const DeviceInTPose> devices);

}  // namespace fa
