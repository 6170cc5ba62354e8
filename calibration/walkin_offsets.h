#pragma once
// Step 4 of the paper (§3.4): the fitted avatar stands in a T-pose at the walk-in spot, the
// user walks into it and presses the trigger; each tracker's offset to its joint (root tracker
// to hips, foot trackers to ankles) is taken then, position and rotation.
#include <array>
#include <string>
#include <vector>

#include "profile.h"
#include "skeleton_fit.h"

namespace fa {

enum class WalkinMode {
    // The paper's way: the offsets from where the avatar stood. A user standing a centimetre
    // or two off inside the avatar carries that error into every frame after.
    Paper,
    // Ours: the user's joints measured in step 2 (shoulders, hips, neck), carried in the
    // frames of the trackers that moved with them, say where the user's body really is at
    // the press. The avatar is placed on those joints, its feet turned out as far as the
    // user's (toeOutAtWalkin), its legs out to the user's stance and its torso leaned as
    // theirs, and the offsets are taken from there.
    Measured,
};
const char* walkinModeName(WalkinMode mode);  // "paper", "measured"

// The user's joint centres at the walk-in press, carried from step 1's T-pose: hips and
// shoulders in the root tracker's frame (the pelvis and the torso above it hold their shape
// between two T-poses), the neck in the HMD's (it is the head's own centre of rotation).
struct JointsAtWalkin {
    Vec3 leftShoulder{0.0}, rightShoulder{0.0}, neck{0.0};
    std::optional<Vec3> leftHip, rightHip;
};
// Needs profile.tpose and profile.walkin.
JointsAtWalkin jointsAtWalkin(const Profile& profile);

// The avatar's model-to-stage placement: at the spot (x, z, yaw) as recording-v1.md defines it.
Pose placementAtSpot(const WalkinSpot& spot);

struct WalkinResult {
    TrackerOffsets offsets;
    Pose placement;          // where the avatar's model space was taken to be in the stage
    // The avatar's joints as the offsets were taken from them (model space, as
    // modelTransforms): the rest pose, with Measured its torso leaned and its legs turned out
    // as the user stood.
    std::vector<glm::dmat4> model;
    double torsoLean = 0;  // radians the upper body was leaned as the user's, positive forward (Measured)
    std::array<double, 2> stanceTurn{};  // radians each leg was turned out, positive out (left, right; Measured)
    double standingOff = 0;  // metres: mean distance from the user's joints to the avatar's at the spot
    double toeOut = 0;       // radians: how far each avatar foot was turned out (Measured only)
};

// Each foot's toe-out at the walk-in press (radians, 0 up to kMaxToeOut), from the turn between
// the two foot trackers: both strapped the same way, they differ by the turn between the feet.
// A turn in, or out past kMaxToeOut, reads as straps put on differently, and gives 0 (the avatar's
// feet as it stands). 0 without a walk-in.
constexpr double kMaxToeOut = 0.45;  // about 26 degrees a foot
double toeOutAtWalkin(const Profile& profile);

// How far a leg may be turned to the stance, radians: feet further out or in than this (about
// 14 cm for a 0.8 m leg), or in past the body's middle, are a tracker strapped off the instep
// rather than a stance, and that leg stays as the avatar stands.
constexpr double kMaxStanceTurn = 0.18;

// How far the avatar's upper body may be turned to lean as the user's, radians (about 14
// degrees): a torso leaning further at the press is a joint measured wrong, not a stance, and
// the lean stops there.
constexpr double kMaxTorsoLean = 0.25;

// Throws InputError when the profile has no walk-in (or, for Measured, no T-pose record).
WalkinResult computeWalkinOffsets(const Profile& profile, const FittedSkeleton& avatar, const std::string& avatarName,
                                  ScalingMethod method, WalkinMode mode);

}  // namespace fa
