#include "humanoid.h"

#include <stdexcept>

namespace fa {
namespace {

constexpr const char* kNames[kHumanBoneCount] = {
    "hips", "spine", "chest", "upperChest", "neck", "head", "leftEye", "rightEye",
    "leftShoulder", "leftUpperArm", "leftLowerArm", "leftHand",
    "rightShoulder", "rightUpperArm", "rightLowerArm", "rightHand",
    "leftUpperLeg", "leftLowerLeg", "leftFoot", "leftToes",
    "rightUpperLeg", "rightLowerLeg", "rightFoot", "rightToes",
};

}  // namespace

const char* humanBoneName(HumanBone bone) { return kNames[index(bone)]; }

std::optional<HumanBone> humanBoneFromName(std::string_view name) {
    for (int i = 0; i < kHumanBoneCount; ++i)
        if (name == kNames[i]) return static_cast<HumanBone>(i);
    return std::nullopt;
}

bool isRequiredBone(HumanBone bone) {
    switch (bone) {
        case HumanBone::UpperChest:
        case HumanBone::LeftEye:
        case HumanBone::RightEye:
        case HumanBone::LeftShoulder:
        case HumanBone::RightShoulder:
        case HumanBone::LeftToes:
        case HumanBone::RightToes: return false;
        default: return true;
    }
}

std::vector<glm::dmat4> modelTransforms(const Skeleton& s) {
    std::vector<glm::dmat4> out(s.joints.size());
    for (size_t i = 0; i < s.joints.size(); ++i) {
        const SkeletonJoint& j = s.joints[i];
        const glm::dmat4 local = glm::translate(glm::dmat4(1.0), j.translation) * glm::mat4_cast(j.rotation) *
                                 glm::scale(glm::dmat4(1.0), j.scale);
        if (j.parent >= static_cast<int>(i)) throw std::logic_error("Skeleton: a parent after its child");
        out[i] = j.parent < 0 ? local : out[j.parent] * local;
    }
    return out;
}

Vec3 restPosition(const Skeleton& s, HumanBone bone) {
    const int j = s.bone[index(bone)];
    if (j < 0) throw std::logic_error(std::string("Skeleton: no ") + humanBoneName(bone));
    return Vec3(modelTransforms(s)[j][3]);
}

}  // namespace fa
