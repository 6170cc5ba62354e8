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
// turn). Neither needs to be unit; neither may be zero. With unit u, v it is (1 + u . v, u x v)
// normalised; scaled by |a||b| that is (|a||b| + a . b, a x b), which needs one square root
// for the lengths instead of one per vector (the pose solver meets it nine times a frame).
inline Quat shortestArc(const Vec3& a, const Vec3& b) {
    const double lengths = std::sqrt(glm::dot(a, a) * glm::dot(b, b));
    const double d = glm::dot(a, b);
    if (d < (-1.0 + 1e-12) * lengths) {
        const Vec3 u = glm::normalize(a);
        Vec3 axis = glm::cross(u, Vec3(1, 0, 0));
        if (glm::length(axis) < 1e-6) axis = glm::cross(u, Vec3(0, 1, 0));
        return glm::angleAxis(3.14159265358979323846, glm::normalize(axis));
    }
    const Vec3 axis = glm::cross(a, b);
    const Quat q(lengths + d, axis.x, axis.y, axis.z);
    return q * (1.0 / std::sqrt(glm::dot(q, q)));
}

inline bool isFinite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace fa
