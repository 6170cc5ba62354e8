#pragma once
// A small T-pose humanoid built in code, for tests of step 3 and 4 that need a skeleton but
// not a mesh.
#include "humanoid.h"

namespace fa {

// A T-pose humanoid in model space (faces -Z, right toward +X, floor at 0). With
// `rotatedFrames`, every joint's local frame is turned (as Mixamo's bone frames are) while the
// joints stay where they are: results in model space must not change.
inline Skeleton testHumanoid(bool rotatedFrames) {
    struct Spec { HumanBone bone; HumanBone parent; Vec3 at; };
    const Spec specs[] = {
        {HumanBone::Hips, HumanBone::Hips, {0, 0.95, 0}},
        {HumanBone::Spine, HumanBone::Hips, {0, 1.05, 0}},
        {HumanBone::Chest, HumanBone::Spine, {0, 1.20, 0}},
        {HumanBone::UpperChest, HumanBone::Chest, {0, 1.33, 0}},
        {HumanBone::Neck, HumanBone::UpperChest, {0, 1.50, 0}},
        {HumanBone::Head, HumanBone::Neck, {0, 1.58, 0}},
        {HumanBone::LeftEye, HumanBone::Head, {-0.03, 1.66, -0.08}},
        {HumanBone::RightEye, HumanBone::Head, {0.03, 1.66, -0.08}},
        {HumanBone::LeftShoulder, HumanBone::UpperChest, {-0.04, 1.43, 0}},
        {HumanBone::LeftUpperArm, HumanBone::LeftShoulder, {-0.19, 1.43, 0}},
        {HumanBone::LeftLowerArm, HumanBone::LeftUpperArm, {-0.47, 1.43, 0}},
        {HumanBone::LeftHand, HumanBone::LeftLowerArm, {-0.72, 1.43, 0}},
        {HumanBone::RightShoulder, HumanBone::UpperChest, {0.04, 1.43, 0}},
        {HumanBone::RightUpperArm, HumanBone::RightShoulder, {0.19, 1.43, 0}},
        {HumanBone::RightLowerArm, HumanBone::RightUpperArm, {0.47, 1.43, 0}},
        {HumanBone::RightHand, HumanBone::RightLowerArm, {0.72, 1.43, 0}},
        {HumanBone::LeftUpperLeg, HumanBone::Hips, {-0.09, 0.90, 0}},
        {HumanBone::LeftLowerLeg, HumanBone::LeftUpperLeg, {-0.09, 0.48, 0}},
        {HumanBone::LeftFoot, HumanBone::LeftLowerLeg, {-0.09, 0.08, 0}},
        {HumanBone::LeftToes, HumanBone::LeftFoot, {-0.09, 0.02, -0.13}},
        {HumanBone::RightUpperLeg, HumanBone::Hips, {0.09, 0.90, 0}},
        {HumanBone::RightLowerLeg, HumanBone::RightUpperLeg, {0.09, 0.48, 0}},
        {HumanBone::RightFoot, HumanBone::RightLowerLeg, {0.09, 0.08, 0}},
        {HumanBone::RightToes, HumanBone::RightFoot, {0.09, 0.02, -0.13}},
    };
    Skeleton s;
    std::vector<glm::dmat4> model;
    int k = 0;
    for (const Spec& spec : specs) {
        SkeletonJoint j;
        j.name = humanBoneName(spec.bone);
        const Quat frame = rotatedFrames ? glm::normalize(Quat(1.0, 0.3 * k, -0.2, 0.1 * (k % 3))) : Quat(1, 0, 0, 0);
        glm::dmat4 world = glm::translate(glm::dmat4(1.0), spec.at) * glm::mat4_cast(frame);
        if (spec.bone != HumanBone::Hips) {
            j.parent = s.bone[index(spec.parent)];
            const glm::dmat4 local = glm::inverse(model[j.parent]) * world;
            j.translation = Vec3(local[3]);
            j.rotation = glm::normalize(glm::quat_cast(glm::dmat3(local)));
        } else {
            j.translation = spec.at;
            j.rotation = frame;
        }
        s.bone[index(spec.bone)] = static_cast<int>(s.joints.size());
        s.joints.push_back(j);
        model.push_back(world);
        ++k;
    }
    s.eyeHeight = 1.66;
    s.eyeHeightSource = "eye bones";
    return s;
}

}  // namespace fa
