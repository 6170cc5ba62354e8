#pragma once
// A humanoid skeleton in its rest pose, as the paper's steps 3 and 4 need it: joints with
// their local rest transforms, and which joint is which humanoid bone (VRM's names). Avatars
// from any format (engine/avatar_gltf) and the procedural ones (make-avatar) arrive in this
// form; calibration resizes it (skeleton_fit.h).
//
// Model space, for every avatar whatever its format: metres, +Y up, the avatar FACING -Z with
// its right hand toward +X (OpenXR's view convention, so an avatar at yaw 0 faces the way a
// user at yaw 0 looks), the floor under its soles at y = 0, the hips joint at x = z = 0. The
// rest pose is a T-pose (VRM requires one; Mixamo rigs and make-avatar have one).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "pose.h"

namespace fa {

enum class HumanBone : int {
    Hips, Spine, Chest, UpperChest, Neck, Head, LeftEye, RightEye,
    LeftShoulder, LeftUpperArm, LeftLowerArm, LeftHand,
    RightShoulder, RightUpperArm, RightLowerArm, RightHand,
    LeftUpperLeg, LeftLowerLeg, LeftFoot, LeftToes,
    RightUpperLeg, RightLowerLeg, RightFoot, RightToes,
};
constexpr int kHumanBoneCount = 24;

const char* humanBoneName(HumanBone bone);  // VRM's: "hips", "leftUpperArm", ...
std::optional<HumanBone> humanBoneFromName(std::string_view vrmName);
// The paper needs three joints per limb, two in the spine and one neck (§3.2): hips, spine,
// chest, neck, head and each limb's three. The rest (upperChest, shoulders, toes, eyes) are
// optional.
bool isRequiredBone(HumanBone bone);
inline int index(HumanBone bone) { return static_cast<int>(bone); }

struct SkeletonJoint {
    std::string name;            // the node's name in the file
    int parent = -1;             // index into Skeleton::joints; parents come first
    Vec3 translation{0.0};       // rest pose, local to the parent (metres)
    Quat rotation{1, 0, 0, 0};   // rest pose, local to the parent
    Vec3 scale{1.0};             // rest pose, local to the parent
};

struct Skeleton {
    std::vector<SkeletonJoint> joints;  // parents before children
    std::array<int, kHumanBoneCount> bone;  // joint index of each humanoid bone, -1 if absent
    double eyeHeight = 0;               // h(J_eye): eyes above the floor in the rest pose
    std::string eyeHeightSource;        // "eye bones", "VRM first-person offset" or "head estimate"
    // Radians about +Y by which the loader turned the file's avatar to face -Z (model space); 0
    // for the presets. Receivers of the file see it unturned (the VMC stream's frame).
    double facingTurn = 0;

    Skeleton() { bone.fill(-1); }
    bool has(HumanBone b) const { return bone[index(b)] >= 0; }
};

// Rest-pose model-space transform of every joint (parents first, so one pass).
std::vector<glm::dmat4> modelTransforms(const Skeleton& skeleton);
// Rest-pose model-space position of a humanoid bone's joint (where the bone begins).
Vec3 restPosition(const Skeleton& skeleton, HumanBone bone);

}  // namespace fa
