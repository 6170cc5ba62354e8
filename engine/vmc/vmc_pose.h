#pragma once
// The solved pose as the VMC protocol carries it (app/README.md, "`--vmc`"): each humanoid bone
// the avatar has, by Unity's HumanBodyBones name, with its rotation local to its humanoid parent
// as a normalised humanoid sees it (identity for every bone at the rest pose), in Unity's
// left-handed frame.
//
// For bone b with nearest humanoid ancestor p (the root for the hips):
//   N(b)     = poseWorld(b) * restWorld(b)^-1      the bone's turn away from its rest, stage space
//   local(b) = N(p)^-1 * N(b)
//   position = restWorld(b).position - restWorld(p).position   (the fitted rest, model axes:
//              the normalised frame's offset), the hips' its stage position (the root is the
//              stage origin, unturned)
// The receiver's avatar is the exported file (`export`) as a VRM importer stands it: facing
// Unity's +Z, but not turned by the few degrees by which this project's loader squares an
// avatar whose shoulders are not level with X (Skeleton::facingTurn less its nearest half
// turn, R). Rotations and offsets are taken into that frame: local' = R^-1 local R, the hips'
// N(hips) R, offsets R^-1 offset.
// Unity's frame from this project's (OpenXR: +X right, +Y up, -Z forward, right-handed) is the
// mirror in Z: a position (x, y, -z), a rotation quaternion (-x, -y, z, w).
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "humanoid.h"

namespace fa {

// Unity's HumanBodyBones name ("Hips", "LeftUpperArm", "UpperChest", ...).
const char* unityBoneName(HumanBone bone);

// The mirror in Z between this project's right-handed frame and Unity's left-handed one (it is
// its own inverse).
Vec3 toUnityFrame(const Vec3& position);
Quat toUnityFrame(const Quat& rotation);

struct VmcBone {
    HumanBone bone = HumanBone::Hips;
    glm::vec3 position{0.0f};          // Unity frame, metres: local to the parent (hips: to the root)
    glm::quat rotation{1, 0, 0, 0};    // Unity frame: local to the parent, identity at rest
};

struct VmcPose {
    glm::vec3 rootPosition{0.0f};      // Unity frame, metres: the stage origin
    glm::quat rootRotation{1, 0, 0, 0};
    std::vector<VmcBone> bones;        // the avatar's humanoid bones, parents first
};

// Made once for the fitted skeleton (its rest pose); then one convert() a frame.
class VmcPoseJob {
public:
    explicit VmcPoseJob(const Skeleton& fitted);
    // world: every skeleton joint's stage-space transform, rigid, as PoseSolver::solve gives
    // them. out_pose.bones is resized once and reused. Throws InputError for the wrong count.
    void convert(const std::vector<glm::dmat4>& world, VmcPose& out_pose);

    struct Rest {
        HumanBone bone;
        int joint;        // skeleton index
        int parent;       // index into rests() of the humanoid parent, -1 for the root
        Quat rotation;    // restWorld(b)'s rotation, model space
        Vec3 offset;      // from the parent's joint in the rest pose, the receiver's axes (hips: its rest position)
    };
    const std::vector<Rest>& rests() const { return rest_; }

private:
    size_t joints_ = 0;
    std::vector<Rest> rest_;
    Quat receiverTurn_{1, 0, 0, 0};  // R: the receiver's frame into model space
    std::vector<Quat> normalised_;  // N(b) of the frame being converted, by rests() index (scratch)
};

}  // namespace fa
