#include "spring_bone_job.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

namespace fa {
namespace {

// Below this a vector has no direction to speak of (a micrometre of bone, of push).
constexpr float kNoLength = 1e-6f;

// The shortest-arc turn from unit a to unit b; about any axis across a when they are opposite.
glm::quat fromTo(const glm::vec3& a, const glm::vec3& b) {
    const float d = glm::dot(a, b);
    if (d < -0.999999f) {
        const glm::vec3 other = std::abs(a.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        return glm::angleAxis(3.14159265f, glm::normalize(glm::cross(a, other)));
    }
    const glm::vec3 c = glm::cross(a, b);
    return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

// `tail` put back at `length` from the joint at p, along `fallback` where it sits on p.
glm::vec3 atLength(const glm::vec3& p, const glm::vec3& tail, float length, const glm::vec3& fallback) {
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
        b.restLocalRotation = glm::quat(j.rotation);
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

bool SpringBoneJob::Run() const {
    if (!Validate()) return false;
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
        const glm::mat3 rest = glm::mat3(parent) * glm::mat3_cast(b.restLocalRotation);
        const glm::vec3 restDir = rest * b.axis;
        glm::mat3 centre(1.0f);
        glm::vec3 centreAt(0.0f);
        if (b.center >= 0) {
            centre = glm::mat3(model[b.center]);
            centreAt = glm::vec3(model[b.center][3]);
        }
        const glm::mat3 fromCentre = glm::transpose(centre);  // rigid: the inverse turn
        glm::vec3& current = s.currentTail[item.bone];
        glm::vec3& previous = s.previousTail[item.bone];
        glm::vec3 next;
        if (start) {
            next = p + restDir * b.length;
            current = previous = fromCentre * (next - centreAt);
        } else if (deltaTime > 0.0f) {
            const glm::vec3 now = centre * current + centreAt;
            const glm::vec3 before = centre * previous + centreAt;
            next = now + (now - before) * (1.0f - b.dragForce) + (deltaTime * b.stiffness) * restDir +
                   (deltaTime * b.gravityPower) * b.gravityDir;
            next = atLength(p, next, b.length, restDir);
            for (int k = 0; k < b.colliderCount; ++k) {
                const int c = r.jointColliders_[b.firstCollider + k];
                const glm::vec3 head = s.colliderHead[c];
                const glm::vec3 axis = s.colliderTail[c] - head;
                const float axis2 = glm::dot(axis, axis);
                const float t = axis2 > 0.0f ? glm::clamp(glm::dot(next - head, axis) / axis2, 0.0f, 1.0f) : 0.0f;
                const glm::vec3 nearest = head + axis * t;
                const float reach = r.colliders_[c].radius + b.hitRadius;
                const glm::vec3 out = next - nearest;
                const float d = glm::length(out);
                if (d >= reach) continue;
                // A tail exactly on the axis has no way out of its own: it leaves along the rest direction.
                next = nearest + (d > kNoLength ? out / d : restDir) * reach;
                next = atLength(p, next, b.length, restDir);
            }
            previous = fromCentre * (now - centreAt);
            current = fromCentre * (next - centreAt);
        } else {
            next = centre * current + centreAt;
        }
        const glm::vec3 toward = next - p;
        const float l = glm::length(toward);
        const glm::mat3 turned = l > kNoLength ? glm::mat3_cast(fromTo(restDir, toward / l)) * rest : rest;
        glm::mat4& out = model[b.joint];
        out = glm::mat4(turned);
        out[3] = glm::vec4(p, 1.0f);
    }
    s.started = true;
    return true;
}

}  // namespace fa
