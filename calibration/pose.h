#pragma once
// Rigid poses in OpenXR stage space: right-handed, +Y up, metres. Calibration works in double
// precision: the fits difference positions a few millimetres apart.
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

inline bool isFinite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace fa
