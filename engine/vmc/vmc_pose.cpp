#include "vmc_pose.h"

#include <array>
#include <cmath>
#include <string>

#include <glm/gtc/constants.hpp>

#include "error.h"

namespace fa {
namespace {

// HumanBone's order (calibration/humanoid.h).
constexpr std::array<const char*, kHumanBoneCount> kUnityNames = {
    "Hips", "Spine", "Chest", "UpperChest", "Neck", "Head", "LeftEye", "RightEye",
    "LeftShoulder", "LeftUpperArm", "LeftLowerArm", "LeftHand",
    "RightShoulder", "RightUpperArm", "RightLowerArm", "RightHand",
    "LeftUpperLeg", "LeftLowerLeg", "LeftFoot", "LeftToes",
    "RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToes",
};

Quat rotationOf(const glm::dmat4& m) { return glm::normalize(glm::quat_cast(glm::dmat3(m))); }

}  // namespace

const char* unityBoneName(HumanBone bone) { return kUnityNames[index(bone)]; }

Vec3 toUnityFrame(const Vec3& p) { return {p.x, p.y, -p.z}; }

// The mirror M = diag(1, 1, -1) turns R into M R M: the rotation about M's image of the axis,
// negated because M reverses handedness, by the same angle.
Quat toUnityFrame(const Quat& q) { return Quat(q.w, -q.x, -q.y, q.z); }

// The loader's turn less its nearest half turn: what a VRM importer, which turns a file only by
// half turns to face +Z, does not do.
Quat receiverTurn(double facingTurn) {
    const double pi = glm::pi<double>();
    return glm::angleAxis(facingTurn - pi * std::round(facingTurn / pi), Vec3(0, 1, 0));
}

VmcPoseJob::VmcPoseJob(const Skeleton& fitted) : joints_(fitted.joints.size()), receiverTurn_(receiverTurn(fitted.facingTurn)) {
    const std::vector<glm::dmat4> rest = modelTransforms(fitted);
    std::vector<int> restIndexOfJoint(fitted.joints.size(), -1);
    // Joints come parents first, so a bone's humanoid parent has its entry before it.
    for (size_t j = 0; j < fitted.joints.size(); ++j) {
        for (int b = 0; b < kHumanBoneCount; ++b) {
            if (fitted.bone[b] != static_cast<int>(j)) continue;
            int parent = -1;
            for (int a = fitted.joints[j].parent; a >= 0 && parent < 0; a = fitted.joints[a].parent)
                parent = restIndexOfJoint[a];
            const Vec3 at(rest[j][3]);
            const Vec3 offset = glm::conjugate(receiverTurn_) * (parent < 0 ? at : at - Vec3(rest[rest_[parent].joint][3]));
            restIndexOfJoint[j] = static_cast<int>(rest_.size());
            rest_.push_back({static_cast<HumanBone>(b), static_cast<int>(j), parent, rotationOf(rest[j]), offset});
        }
    }
    if (rest_.empty() || rest_.front().bone != HumanBone::Hips)
        throw InputError("VMC: the avatar's skeleton has no hips above its other humanoid bones");
    normalised_.resize(rest_.size());
}

void VmcPoseJob::convert(const std::vector<glm::dmat4>& world, VmcPose& out) {
    if (world.size() != joints_)
        throw InputError("VMC: a pose of " + std::to_string(world.size()) + " joints for a skeleton of " +
                         std::to_string(joints_));
    out.rootPosition = glm::vec3(0.0f);
    out.rootRotation = glm::quat(1, 0, 0, 0);
    out.bones.resize(rest_.size());
    for (size_t i = 0; i < rest_.size(); ++i) {
        const Rest& r = rest_[i];
        const Quat n = glm::normalize(rotationOf(world[r.joint]) * glm::conjugate(r.rotation));
        normalised_[i] = n;
        const Quat local = r.parent < 0 ? glm::normalize(n * receiverTurn_)
                                        : glm::normalize(glm::conjugate(receiverTurn_) * glm::conjugate(normalised_[r.parent]) * n * receiverTurn_);
        const Vec3 position = r.parent < 0 ? Vec3(world[r.joint][3]) : r.offset;
        out.bones[i] = {r.bone, glm::vec3(toUnityFrame(position)), glm::quat(toUnityFrame(local))};
    }
}

}  // namespace fa
