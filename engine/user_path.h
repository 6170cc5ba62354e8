#pragma once
// Header only: the app's OpenXR input (fa_xr) and the simulator runtime both use it, and
// neither links the other (target fa_user_path, engine/CMakeLists.txt).
// The six places a tracked device has in OpenXR's path tree, as a runtime reports them: the
// app's input (engine/xr/xr_input.h) and the simulator runtime (engine/xr_simulator/) speak
// this one vocabulary. A user path is the runtime's claim, not the body part step 1 identifies
// from geometry (BodyPart, calibration/profile.h): a runtime may hand a role to the wrong
// device, and that is tested. The two meet only through the explicit conversions below.
#include "profile.h"

namespace fa {

enum class UserPath { Head, LeftHand, RightHand, Waist, LeftFoot, RightFoot };
constexpr int kUserPathCount = 6;

// "/user/head", "/user/hand/left", ..., "/user/vive_tracker_htcx/role/waist", ...
constexpr const char* userPathText(UserPath path) {
    switch (path) {
        case UserPath::Head: return "/user/head";
        case UserPath::LeftHand: return "/user/hand/left";
        case UserPath::RightHand: return "/user/hand/right";
        case UserPath::Waist: return "/user/vive_tracker_htcx/role/waist";
        case UserPath::LeftFoot: return "/user/vive_tracker_htcx/role/left_foot";
        case UserPath::RightFoot: return "/user/vive_tracker_htcx/role/right_foot";
    }
    return "";
}

constexpr bool isHand(UserPath p) { return p == UserPath::LeftHand || p == UserPath::RightHand; }
constexpr bool isTracker(UserPath p) { return p >= UserPath::Waist; }

// The body part a device at that path is on where the runtime's roles are right, and back.
constexpr BodyPart expectedBodyPart(UserPath p) {
    switch (p) {
        case UserPath::Head: return BodyPart::Head;
        case UserPath::LeftHand: return BodyPart::LeftHand;
        case UserPath::RightHand: return BodyPart::RightHand;
        case UserPath::Waist: return BodyPart::Root;
        case UserPath::LeftFoot: return BodyPart::LeftFoot;
        case UserPath::RightFoot: return BodyPart::RightFoot;
    }
    return BodyPart::Head;
}
constexpr UserPath userPathOf(BodyPart part) {
    switch (part) {
        case BodyPart::Head: return UserPath::Head;
        case BodyPart::LeftHand: return UserPath::LeftHand;
        case BodyPart::RightHand: return UserPath::RightHand;
        case BodyPart::Root: return UserPath::Waist;
        case BodyPart::LeftFoot: return UserPath::LeftFoot;
        case BodyPart::RightFoot: return UserPath::RightFoot;
    }
    return UserPath::Head;
}

// Where the runtime's roles are taken as a first guess (the devices drawn in their roles'
// colours before step 1, a saved profile's devices), an array by UserPath is read by BodyPart:
// the two enumerations list the six places in the same order, checked here, not kept by hand.
constexpr bool sameOrder() {
    for (int i = 0; i < kUserPathCount; ++i)
        if (static_cast<int>(expectedBodyPart(static_cast<UserPath>(i))) != i) return false;
    return kUserPathCount == kBodyPartCount;
}
static_assert(sameOrder(), "UserPath and BodyPart must list the six places in the same order");

}  // namespace fa
