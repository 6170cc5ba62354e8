#pragma once
// Hair for the spring-bone tests and benchmark: strands of joints hung from an avatar's head,
// each strand a chain of spring joints, and sphere colliders on the head, neck and chest. No
// VRM file with spring bones is at hand, so the tests make their own (spring_bones_gltf_test
// writes these into VRM 0.x and 1.0 files).
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "avatar.h"

namespace fa::testing_support {

struct HairOptions {
    int strands = 4;
    int jointsPerStrand = 3;
    int colliders = 1;           // spheres, spread over the head, neck and chest
    double segment = 0.04;       // metres between joints along a strand
    float stiffness = 1.0f, gravityPower = 0.5f, dragForce = 0.4f, hitRadius = 0.01f;
    bool drawn = false;          // a small card skinned to each hair joint, so pictures show the hair
};

// Appends the strands to `avatar`'s skeleton (parents before children still: they come last),
// with their inverse bind matrices, and sets avatar.springBones. Each strand starts 8 cm from
// the head joint around it and hangs out and down; every strand joint is a spring joint, its
// tail the next joint, the last one's 4 cm on.
inline void addHair(Avatar& avatar, const HairOptions& o = {}) {
    Skeleton& s = avatar.skeleton;
    const int head = s.bone[index(HumanBone::Head)];
    std::vector<glm::dmat4> model = modelTransforms(s);
    SpringBones springs;
    const std::vector<int> colliderJoints = {head, s.bone[index(HumanBone::Neck)], s.bone[index(HumanBone::Chest)]};
    for (int c = 0; c < o.colliders; ++c) {
        SpringCollider collider;
        collider.joint = colliderJoints[c % colliderJoints.size()];
        collider.offset = glm::vec3(0.0f, 0.02f * float(c / 3), 0.0f);
        collider.radius = 0.06f;
        springs.colliders.push_back(collider);
        springs.jointColliders.push_back(c);
    }
    AvatarPrimitive cards;
    for (int k = 0; k < o.strands; ++k) {
        const double a = 2 * 3.14159265358979 * (k + 0.5) / o.strands;
        const Vec3 out(std::cos(a), 0, std::sin(a));
        Vec3 at = Vec3(model[head][3]) + 0.08 * out + Vec3(0, 0.05, 0);
        int parent = head;
        for (int j = 0; j < o.jointsPerStrand; ++j) {
            SkeletonJoint joint;
            joint.name = "hair_" + std::to_string(k) + "_" + std::to_string(j);
            joint.parent = parent;
            joint.translation = Vec3(glm::inverse(model[parent]) * glm::dvec4(at, 1.0));
            joint.rotation = glm::conjugate(glm::quat_cast(glm::dmat3(model[parent])));
            s.joints.push_back(joint);
            const glm::dmat4 m = glm::translate(glm::dmat4(1.0), at);
            model.push_back(m);
            avatar.inverseBind.push_back(glm::inverse(m));
            SpringJoint spring;
            spring.joint = static_cast<int>(s.joints.size()) - 1;
            spring.tail = glm::vec3(o.segment * glm::normalize(0.5 * out + Vec3(0, -1, 0)));
            spring.stiffness = o.stiffness;
            spring.gravityPower = o.gravityPower;
            spring.dragForce = o.dragForce;
            spring.hitRadius = o.hitRadius;
            spring.firstCollider = 0;
            spring.colliderCount = o.colliders;
            springs.joints.push_back(spring);
            parent = spring.joint;
            // A 3 cm card about the joint, both windings, wholly the joint's.
            const glm::vec3 p(at), side(glm::cross(glm::vec3(out), glm::vec3(0, 1, 0)));
            for (const glm::vec3& v : {p - 0.015f * side, p + 0.015f * side, p + glm::vec3(0, -0.03f, 0)}) {
                AvatarVertex vertex;
                vertex.position = v;
                vertex.normal = glm::vec3(out);
                vertex.joints = glm::u16vec4(static_cast<std::uint16_t>(spring.joint), 0, 0, 0);
                cards.vertices.push_back(vertex);
            }
            const auto first = static_cast<std::uint32_t>(cards.vertices.size() - 3);
            for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 1u}) cards.indices.push_back(first + i);
            at += Vec3(spring.tail);
        }
    }
    avatar.springBones = std::move(springs);
    if (o.drawn) avatar.primitives.push_back(std::move(cards));
}

}  // namespace fa::testing_support
