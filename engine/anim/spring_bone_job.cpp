#include "spring_bone_job.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

namespace fa {
namespace {

// The helpers are inlined into each compiled copy of the step (FA_INLINE, FA_KERNEL).
// Below this a vector has no direction to speak of (a micrometre of bone, of push).
constexpr float kNoLength = 1e-6f;

// The shortest-arc turn from unit a to unit b as a matrix (Rodrigues' formula with the axis
// a x b unnormalised: I + [v]x + [v]x^2 / (1 + a.b), no square root); about an axis across a
// when they are opposite.
FA_INLINE glm::mat3 fromTo(const glm::vec3& a, const glm::vec3& b) {
    const float d = glm::dot(a, b);
    if (d < -0.999999f) {
        const glm::vec3 other = std::abs(a.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        return glm::mat3_cast(glm::angleAxis(3.14159265f, glm::normalize(glm::cross(a, other))));
    }
    const glm::vec3 v = glm::cross(a, b);
    const float k = 1.0f / (1.0f + d);
    // Column-major: m[column][row].
    return glm::mat3(v.x * v.x * k + d, v.x * v.y * k + v.z, v.x * v.z * k - v.y,
                     v.y * v.x * k - v.z, v.y * v.y * k + d, v.y * v.z * k + v.x,
                     v.z * v.x * k + v.y, v.z * v.y * k - v.x, v.z * v.z * k + d);
}

// `tail` put back at `length` from the joint at p, along `fallback` where it sits on p.
FA_INLINE glm::vec3 atLength(const glm::vec3& p, const glm::vec3& tail, float length, const glm::vec3& fallback) {
    const glm::vec3 v = tail - p;
    const float l = glm::length(v);
    return p + (l > kNoLength ? v / l : fallback) * length;
}

}  // namespace

SpringBoneRig::SpringBoneRig(const SpringBones& springs, const FittedSkeleton& fitted)
    : jointCount_(fitted.skeleton.joints.size()) {
    const std::vector<SkeletonJoint>& joints = fitted.skeleton.joints;
    const int count = static_cast<int>(joints.size());
    const float scale = static_cast<float>(fitted.uniformScale);
    auto check = [&](int j, const char* what) {
        if (j < 0 || j >= count) throw std::invalid_argument(std::string("SpringBoneRig: ") + what + " " +
                                                             std::to_string(j) + " is not a joint of the skeleton");
    };
    std::vector<int> boneOf(count, -1);
    for (const SpringJoint& s : springs.joints) {
        check(s.joint, "spring joint");
        if (s.center != -1) check(s.center, "centre");
        const SkeletonJoint& j = joints[s.joint];
        if (j.parent < 0 || boneOf[s.joint] >= 0 || s.firstCollider < 0 || s.colliderCount < 0 ||
            s.firstCollider + s.colliderCount > static_cast<int>(springs.jointColliders.size()))
            throw std::invalid_argument("SpringBoneRig: spring joint " + std::to_string(s.joint) +
                                        " is a root, given twice, or has colliders out of range");
        Bone b;
        b.joint = s.joint;
        b.parent = j.parent;
        b.restLocalRotation = glm::mat3_cast(glm::quat(j.rotation));
        b.restTurned = b.restLocalRotation != glm::mat3(1.0f);
        b.restLocalTranslation = glm::vec3(j.translation);
        b.length = glm::length(s.tail) * scale;
        b.axis = glm::length(s.tail) > 0 ? glm::normalize(s.tail) : glm::vec3(0, 1, 0);
        b.stiffness = s.stiffness;
        b.gravityPower = s.gravityPower;
        b.dragForce = s.dragForce;
        b.hitRadius = s.hitRadius * scale;
        b.gravityDir = s.gravityDir;
        b.center = s.center;
        b.firstCollider = s.firstCollider;
        b.colliderCount = s.colliderCount;
        boneOf[s.joint] = static_cast<int>(bones_.size());
        bones_.push_back(b);
    }
    for (SpringCollider c : springs.colliders) {
        check(c.joint, "collider joint");
        c.offset *= scale;
        c.tail *= scale;
        c.radius *= scale;
        colliders_.push_back(c);
    }
    for (int c : springs.jointColliders) {
        if (c < 0 || c >= static_cast<int>(colliders_.size()))
            throw std::invalid_argument("SpringBoneRig: collider " + std::to_string(c) + " does not exist");
        jointColliders_.push_back(c);
    }
    // Parents come first, so one pass finds every joint below a spring joint.
    std::vector<bool> moved(count, false);
    for (int j = 0; j < count; ++j) {
        const int parent = joints[j].parent;
        if (boneOf[j] >= 0) {
            order_.push_back({boneOf[j], -1});
        } else if (parent >= 0 && moved[parent]) {
            const glm::mat4 local = glm::translate(glm::mat4(1.0f), glm::vec3(joints[j].translation)) *
                                    glm::mat4_cast(glm::quat(joints[j].rotation));
            order_.push_back({-1, static_cast<int>(followers_.size())});
            followers_.push_back({j, parent, local});
        } else {
            continue;
        }
        moved[j] = true;
        moved_.push_back(j);
    }
}

void SpringBoneState::reset(const SpringBoneRig& rig) {
    currentTail.assign(rig.boneCount(), glm::vec3(0.0f));
    previousTail.assign(rig.boneCount(), glm::vec3(0.0f));
    colliderHead.assign(rig.colliderCount(), glm::vec3(0.0f));
    colliderTail.assign(rig.colliderCount(), glm::vec3(0.0f));
    started = false;
}

bool SpringBoneJob::Validate() const {
    return rig != nullptr && state != nullptr && model.size() == rig->jointCount_ &&
           state->currentTail.size() == rig->bones_.size() && state->previousTail.size() == rig->bones_.size() &&
           state->colliderHead.size() == rig->colliders_.size() && state->colliderTail.size() == rig->colliders_.size() &&
           std::isfinite(deltaTime) && deltaTime >= 0.0f;
}

FA_INLINE void SpringBoneJob::step() const {
    const SpringBoneRig& r = *rig;
    SpringBoneState& s = *state;
    // The colliders where the pose puts them at the start of the step.
    for (size_t c = 0; c < r.colliders_.size(); ++c) {
        const SpringCollider& collider = r.colliders_[c];
        const glm::mat4& m = model[collider.joint];
        s.colliderHead[c] = glm::vec3(m * glm::vec4(collider.offset, 1.0f));
        s.colliderTail[c] = collider.capsule ? glm::vec3(m * glm::vec4(collider.tail, 1.0f)) : s.colliderHead[c];
    }
    const bool start = !s.started;
    for (const SpringBoneRig::Item& item : r.order_) {
        if (item.bone < 0) {
            const SpringBoneRig::Follower& f = r.followers_[item.follower];
            model[f.joint] = model[f.parent] * f.local;
            continue;
        }
        const SpringBoneRig::Bone& b = r.bones_[item.bone];
        const glm::mat4& parent = model[b.parent];
        const glm::vec3 p(parent * glm::vec4(b.restLocalTranslation, 1.0f));
        // VRM 1.0's normalised models rest with every node unturned: no product for those.
        const glm::mat3 rest = b.restTurned ? glm::mat3(parent) * b.restLocalRotation : glm::mat3(parent);
        const glm::vec3 restDir = rest * b.axis;
        // The tails in the centre's frame (rigid, so its inverse is the transposed turn); with
        // no centre, in stage space as they are.
        const bool centred = b.center >= 0;
        const glm::mat3 centre = centred ? glm::mat3(model[b.center]) : glm::mat3(1.0f);
        const glm::vec3 centreAt = centred ? glm::vec3(model[b.center][3]) : glm::vec3(0.0f);
        auto toStage = [&](const glm::vec3& v) { return centred ? centre * v + centreAt : v; };
        auto toCentre = [&](const glm::vec3& v) { return centred ? glm::transpose(centre) * (v - centreAt) : v; };
        glm::vec3& current = s.currentTail[item.bone];
        glm::vec3& previous = s.previousTail[item.bone];
        glm::vec3 next;
        float toTail = 0.0f;  // |next - p| where known, else 0
        if (start) {
            next = p + restDir * b.length;
            current = previous = toCentre(next);
        } else if (deltaTime > 0.0f) {
            const glm::vec3 now = toStage(current);
            const glm::vec3 before = toStage(previous);
            next = now + (now - before) * (1.0f - b.dragForce) + (deltaTime * b.stiffness) * restDir +
                   (deltaTime * b.gravityPower) * b.gravityDir;
            next = atLength(p, next, b.length, restDir);
            for (int k = 0; k < b.colliderCount; ++k) {
                const int c = r.jointColliders_[b.firstCollider + k];
                const SpringCollider& collider = r.colliders_[c];
                const glm::vec3 head = s.colliderHead[c];
                glm::vec3 nearest = head;
                if (collider.capsule) {
                    const glm::vec3 axis = s.colliderTail[c] - head;
                    const float axis2 = glm::dot(axis, axis);
                    if (axis2 > 0.0f) nearest += axis * glm::clamp(glm::dot(next - head, axis) / axis2, 0.0f, 1.0f);
                }
                const float reach = collider.radius + b.hitRadius;
                const glm::vec3 out = next - nearest;
                const float d2 = glm::dot(out, out);
                // Most tails are clear of most colliders: no square root for those.
                if (d2 >= reach * reach) continue;
                const float d = std::sqrt(d2);
                // A tail exactly on the axis has no way out of its own: it leaves along the rest direction.
                next = nearest + (d > kNoLength ? out / d : restDir) * reach;
                next = atLength(p, next, b.length, restDir);
            }
            previous = toCentre(now);
            current = toCentre(next);
            toTail = b.length;
        } else {
            next = toStage(current);
        }
        const glm::vec3 toward = next - p;
        const float l = toTail > 0.0f ? toTail : glm::length(toward);
        const glm::mat3 turned = l > kNoLength ? fromTo(restDir, toward / l) * rest : rest;
        glm::mat4& out = model[b.joint];
        out = glm::mat4(turned);
        out[3] = glm::vec4(p, 1.0f);
    }
    s.started = true;
}

// The step compiled twice from one source (engine/anim/cpu_dispatch.h), as the pose solver is: the
// x86-64-v3 copy fuses its many multiply-adds.
FA_KERNEL void SpringBoneJob::runPortable() const { step(); }
#if FA_HAS_X86_64_V3
FA_KERNEL void SpringBoneJob::runX86_64_v3() const { step(); }
#endif

bool SpringBoneJob::Run() const {
    if (!Validate()) return false;
#if FA_HAS_X86_64_V3
    if (cpu::current() != cpu::Path::Portable) {
        runX86_64_v3();
        return true;
    }
#endif
    runPortable();
    return true;
}

}  // namespace fa
