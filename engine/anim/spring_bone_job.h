#pragma once
// One step of an avatar's spring bones (spring_bones.h), as the VRM specification writes it
// (VRMC_springBone-1.0, "Update"; VRM 0.x's secondaryAnimation is the same step). For each
// spring joint, parents first, its tail moves as
//
//   next = current + (current - previous) * (1 - dragForce)          inertia, less drag
//        + deltaTime * stiffness * (parent rotation * rest local rotation * bone axis)
//        + deltaTime * gravityPower * gravityDir
//
// then is put back at the bone's length from the joint, pushed out of every collider to
// collider radius + hitRadius (a sphere's centre, a capsule's nearest point on its axis) and
// put back at the length again; the joint turns by the shortest arc from its rest direction to
// the tail. Tails live in the spring's centre frame (stage space where it has none), so a
// centre that moves carries them along.
//
// ozz's job shape: the rig is prepared once per fitted skeleton; the state belongs to the
// caller; Run() allocates nothing. Stepping at a fixed rate from a frame clock is
// spring_bone_animator.h's.
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "cpu_dispatch.h"
#include "skeleton_fit.h"
#include "spring_bones.h"

namespace fa {

// What the step needs of a skeleton's spring bones, prepared once (the per-joint rest frames,
// the bones' axes and lengths, the joints below them that follow).
class SpringBoneRig {
public:
    SpringBoneRig() = default;
    // `springs`: the avatar's (model space, the unfitted skeleton). `fitted`: the skeleton the
    // pose solver poses; tails, collider offsets and radii scale with its uniform scale.
    // Throws std::invalid_argument for springs that name joints the skeleton does not have.
    SpringBoneRig(const SpringBones& springs, const FittedSkeleton& fitted);

    bool empty() const { return bones_.empty(); }
    size_t boneCount() const { return bones_.size(); }
    size_t colliderCount() const { return colliders_.size(); }
    size_t jointCount() const { return jointCount_; }
    // Every joint a step may rewrite (the spring joints and the joints below them), ascending.
    const std::vector<int>& movedJoints() const { return moved_; }

private:
    friend struct SpringBoneJob;
    struct Bone {
        int joint, parent;              // skeleton indices; parent >= 0 always
        glm::mat3 restLocalRotation;    // relative to the parent's frame
        bool restTurned;                // restLocalRotation is not the identity
        glm::vec3 restLocalTranslation; // metres, in the parent's frame
        glm::vec3 axis;                 // unit: the tail's direction in the joint's rest frame
        float length;                   // metres: joint to tail
        float stiffness, gravityPower, dragForce, hitRadius;  // as SpringJoint's (hitRadius scaled)
        glm::vec3 gravityDir;
        int center;                     // skeleton index, -1: stage space
        int firstCollider, colliderCount;
    };
    // A joint below a spring joint that is not one itself: rigid to its parent.
    struct Follower {
        int joint, parent;
        glm::mat4 local;  // rest transform in the parent's frame
    };
    // Spring joints and followers, in skeleton order (parents first): bone >= 0 indexes bones_,
    // else follower indexes followers_.
    struct Item {
        int bone, follower;
    };
    std::vector<Bone> bones_;
    std::vector<Follower> followers_;
    std::vector<Item> order_;
    std::vector<SpringCollider> colliders_;  // scaled
    std::vector<int> jointColliders_;
    std::vector<int> moved_;
    size_t jointCount_ = 0;
};

// The tails, which a caller keeps from step to step (one per rig and avatar on the stage).
struct SpringBoneState {
    std::vector<glm::vec3> currentTail, previousTail;  // per rig bone, in its centre's frame (metres)
    std::vector<glm::vec3> colliderHead, colliderTail;  // per collider, stage space: scratch for Run
    bool started = false;                                // false: the next Run puts the tails at rest

    // Sized for `rig`; the next Run starts at rest.
    void reset(const SpringBoneRig& rig);
};

struct SpringBoneJob {
    const SpringBoneRig* rig = nullptr;
    // Seconds of this step (1/90 from the animator); 0 integrates nothing and only turns the
    // joints toward the tails they have, on the pose given.
    float deltaTime = 0.0f;
    // In: every joint's transform as the pose solver left it (stage space, rigid). Out: the
    // spring joints turned toward their tails, the joints below them following; every other
    // joint untouched. Spring joints' own input values are not read.
    std::span<glm::mat4> model;
    SpringBoneState* state = nullptr;

    // The rig set, the spans and state sized for it, deltaTime finite and >= 0.
    bool Validate() const;
    // False (and nothing changed) where Validate() is.
    bool Run() const;

private:
    void step() const;  // the body, inlined into each copy below
    void runPortable() const;
#if FA_HAS_X86_64_V3
    FA_TARGET_X86_64_V3 void runX86_64_v3() const;
#endif
};

}  // namespace fa
