#pragma once
// An avatar's spring bones (VRM's secondary animation: hair, skirts, ribbons), as the engine
// holds them whichever VRM version they came from: VRM 0.x extensions.VRM.secondaryAnimation
// or VRM 1.0 extensions.VRMC_springBone, read by avatar_gltf (spring_bones_gltf.cpp) into the
// avatar's model space (humanoid.h's convention). How they move: spring_bone_job.h.
#include <vector>

#include <glm/glm.hpp>

namespace fa {

// A sphere, or a capsule from `offset` to `tail`, that spring joints are kept out of.
struct SpringCollider {
    int joint = -1;                // index into Skeleton::joints; the collider moves with it
    glm::vec3 offset{0.0f};        // the centre (a capsule's first end), in that joint's rest frame, metres
    glm::vec3 tail{0.0f};          // a capsule's second end, the same frame; unused for a sphere
    float radius = 0.0f;           // metres, >= 0
    bool capsule = false;
};

// One simulated bone: a skeleton joint turned each step so that its bone points at its tail.
struct SpringJoint {
    int joint = -1;                // index into Skeleton::joints whose rotation the spring sets
    // Where the bone's tail rests, in the joint's rest frame (metres): the next joint of the
    // chain, or for a VRM 0.x end joint 7 cm on along the bone from its parent (UniVRM's rule).
    glm::vec3 tail{0.0f, 0.1f, 0.0f};
    float stiffness = 1.0f;        // metres per second of tail travel back along the rest direction
    float gravityPower = 0.0f;     // metres per second of tail travel along gravityDir
    glm::vec3 gravityDir{0.0f, -1.0f, 0.0f};  // model space, unit (zero where the file gives none)
    float dragForce = 0.5f;        // 0 to 1: the share of last step's motion lost each step
    float hitRadius = 0.0f;        // metres, >= 0: the tail's sphere against the colliders
    int center = -1;               // index into Skeleton::joints whose frame the tails move in;
                                   // -1: stage space
    int firstCollider = 0;         // its colliders: SpringBones::jointColliders[first, first + count)
    int colliderCount = 0;
};

struct SpringBones {
    // Sorted by joint, so parents come before children (Skeleton::joints' order); each skeleton
    // joint at most once.
    std::vector<SpringJoint> joints;
    std::vector<SpringCollider> colliders;
    std::vector<int> jointColliders;  // indices into colliders, in ranges per SpringJoint

    bool empty() const { return joints.empty(); }
};

}  // namespace fa
