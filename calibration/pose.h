#pragma once
// Rigid poses in OpenXR stage space: right-handed, +Y up, metres. Calibration works in double
// precision: the fits difference positions a few millimetres apart.
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace fa {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;  // careful: glm's constructor takes (w, x, y, z)

struct Pose {
    Vec3 position{0.0};          // metres, stage space
    Quat rotation{1, 0, 0, 0};   // local to stage
};

inline Vec3 transformPoint(const Pose& pose, const Vec3& local) {
    return pose.position + pose.rotation * local;
}

inline Vec3 inverseTransformPoint(const Pose& pose, const Vec3& world) {
    return glm::conjugate(pose.rotation) * (world - pose.position);
}

// OpenXR's VIEW space: -Z is where the user looks, +X is the user's right, +Y up.
inline Vec3 forwardOf(const Pose& pose) { return pose.rotation * Vec3(0, 0, -1); }
inline Vec3 rightOf(const Pose& pose) { return pose.rotation * Vec3(1, 0, 0); }
inline Vec3 upOf(const Pose& pose) { return pose.rotation * Vec3(0, 1, 0); }

// a * b: first b, then a (b's pose expressed in a's frame, taken to a's parent).
inline Pose compose(const Pose& a, const Pose& b) {
    return {a.position + a.rotation * b.position, glm::normalize(a.rotation * b.rotation)};
}

inline Pose inverse(const Pose& p) {
    const Quat r = glm::conjugate(p.rotation);
    return {-(r * p.position), r};
}

// The rotation taking direction a onto direction b by the shortest arc (any axis for a half
// turn). Neither needs to be unit; neither may be zero.
inline Quat shortestArc(const Vec3& a, const Vec3& b) {
    const Vec3 u = glm::normalize(a), v = glm::normalize(b);
    const double c = glm::dot(u, v);
    if (c < -1.0 + 1e-12) {
        Vec3 axis = glm::cross(u, Vec3(1, 0, 0));
        if (glm::length(axis) < 1e-6) axis = glm::cross(u, Vec3(0, 1, 0));
        return glm::angleAxis(3.14159265358979323846, glm::normalize(axis));
    }
    const Vec3 axis = glm::cross(u, v);
    return glm::normalize(Quat(1.0 + c, axis.x, axis.y, axis.z));
}

inline bool isFinite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace fa
