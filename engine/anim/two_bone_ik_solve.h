#pragma once
// The two-bone IK's solve (two_bone_ik.h), in a header so that every caller compiled for a
// wider instruction set (engine/anim/cpu_dispatch.h: TwoBoneIkJob::Run's own copies, the pose
// solver's) gets it inlined with that instruction set. Callers use TwoBoneIkJob::Run().
#include <algorithm>
#include <cmath>

#include "cpu_dispatch.h"
#include "two_bone_ik.h"

namespace fa::ik_detail {

inline constexpr double kReachTolerance = 1e-4;  // metres: "reached" means within 0.1 mm
inline constexpr double kPi = 3.14159265358979323846;

inline bool finite(double v) { return std::isfinite(v); }

// Any unit vector perpendicular to unit `v`: cross with the world axis least aligned with it,
// so the cross product is never short.
inline Vec3 anyPerpendicular(const Vec3& v) {
    const Vec3 a = std::abs(v.x) <= std::abs(v.y) && std::abs(v.x) <= std::abs(v.z) ? Vec3(1, 0, 0)
                   : std::abs(v.y) <= std::abs(v.z)                                  ? Vec3(0, 1, 0)
                                                                                     : Vec3(0, 0, 1);
    return glm::normalize(glm::cross(v, a));
}

// The component of `v` perpendicular to unit `axis`, normalised, or zero when that component is
// shorter than `minLength` (v is then, for our purposes, parallel to the axis).
inline Vec3 perpendicularPart(const Vec3& v, const Vec3& axis, double minLength) {
    const Vec3 p = v - glm::dot(v, axis) * axis;
    const double length = glm::length(p);
    return length > minLength ? p / length : Vec3(0.0);
}

// The smallest rotation taking direction `from` to direction `to` (both unit), any angle
// (two_bone_ik.cpp; out of line: only the near-half-turn case reaches it).
Quat shortestArc(const Vec3& from, const Vec3& to, const Vec3& preferredAxis);

// A rotation as an unnormalised quaternion q and 1 / |q|^2: what the solve needs of its turns
// on the way to the end joint, where normalising each would put a square root in that chain.
struct Arc {
    Quat q;
    double inverseNorm2;
    // v + (2 / |q|^2) (w (u x v) + u x (u x v)), u the vector part: q v q* / |q|^2.
    Vec3 apply(const Vec3& v) const {
        const Vec3 u(q.x, q.y, q.z);
        const Vec3 uv = glm::cross(u, v);
        return v + (2.0 * inverseNorm2) * (q.w * uv + glm::cross(u, uv));
    }
    Quat unit() const { return q * std::sqrt(inverseNorm2); }
};

// The same for `from` and `to` of lengths `fromLength` and `toLength` (not zero), the case every
// frame meets: with unit f and t the bisector form above is proportional to (1 + f . t, f x t),
// so (|from||to| + from . to, from x to) is the same rotation, unnormalised, with no unit vectors
// to make first. Near a half turn the cancellation in the first term costs accuracy, so the
// split above takes over there, at the same threshold.
inline Arc arcBetween(const Vec3& from, double fromLength, const Vec3& to, double toLength, const Vec3& preferredAxis) {
    const double lengths = fromLength * toLength;
    const Vec3 half = from * toLength + to * fromLength;  // lengths * (f + t)
    if (glm::dot(half, half) > 1e-6 * lengths * lengths) {
        const Vec3 axis = glm::cross(from, to);
        const Quat q(lengths + glm::dot(from, to), axis.x, axis.y, axis.z);
        return {q, 1.0 / glm::dot(q, q)};
    }
    return {shortestArc(from / fromLength, to / toLength, preferredAxis), 1.0};
}

inline bool validTwoBoneIk(const TwoBoneIkJob& job) {
    if (!isFinite(job.root) || !isFinite(job.middle) || !isFinite(job.end) || !isFinite(job.target) || !isFinite(job.pole))
        return false;
    if (!finite(job.soften) || !(job.soften > 0.0) || job.soften > 1.0) return false;
    // A bone of zero length has no direction to rotate; a zero pole has no side to bend to.
    // (Squared lengths: |v| > 0 exactly when v . v > 0, and no square root is taken.)
    const Vec3 upper = job.middle - job.root, lower = job.end - job.middle;
    return glm::dot(upper, upper) > 0.0 && glm::dot(lower, lower) > 0.0 && glm::dot(job.pole, job.pole) > 0.0;
}

FA_INLINE bool runTwoBoneIk(TwoBoneIkJob& job) {
    job.rootRotation = Quat(1, 0, 0, 0);
    job.middleRotation = Quat(1, 0, 0, 0);
    job.reached = false;
    job.solvedMiddle = job.middle;
    job.solvedEnd = job.end;
    if (!validTwoBoneIk(job)) return false;

    // The solve runs every frame for four limbs: squared lengths and reciprocals where they give
    // the same numbers as lengths and divisions would, to rounding.
    const Vec3 upper = job.middle - job.root;  // root -> middle, the first bone
    const Vec3 lower = job.end - job.middle;   // middle -> end, the second bone
    const double a = std::sqrt(glm::dot(upper, upper));
    const double b = std::sqrt(glm::dot(lower, lower));
    const double reach = a + b;
    // Lengths below this are "zero" for direction purposes; relative to the chain so the solve
    // behaves the same on a finger and on a leg, and under any uniform scale.
    const double tiny = 1e-12 * reach;

    // 1. The direction the end must lie in from the root. Normally toward the target; with the
    // target at the root there is none, so keep the chain's current end direction (the chain
    // turns as little as possible), or the first bone's when the end itself sits on the root.
    const Vec3 toTarget = job.target - job.root;
    const double targetDistance2 = glm::dot(toTarget, toTarget);
    const double targetDistance = std::sqrt(targetDistance2);
    Vec3 u;
    if (targetDistance > tiny) u = toTarget * (1.0 / targetDistance);
    else if (glm::length(job.end - job.root) > tiny) u = glm::normalize(job.end - job.root);
    else u = upper * (1.0 / a);

    // 2. How far from the root the end will be. Triangle inequality: no closer than |a - b|
    // (fully folded) and no farther than a + b (straight); bones never stretch. Softening eases
    // the last (1 - soften) of the reach exponentially, so the knee does not snap straight as
    // the target crosses full reach; it then never quite reaches full extension.
    double c = targetDistance;
    const double softStart = job.soften * reach;
    if (job.soften < 1.0 && c > softStart) {
        const double band = reach - softStart;
        c = softStart + band * (1.0 - std::exp(-(c - softStart) / band));
    }
    c = std::clamp(c, std::abs(a - b), reach);

    // 3. The bend direction w: unit, perpendicular to u, on the pole's side. Only the pole's
    // component perpendicular to u says which way to bend. A pole along u says nothing, so fall
    // back to the plane the chain bends in now (the current middle joint's side), and if the
    // chain is straight along u too, to any perpendicular: a bend, not a NaN.
    // (In the usual case u = toTarget / |toTarget|, so the projection is taken with toTarget
    // and its squared length: one division instead of waiting for u's square root.)
    const Vec3 polePart = targetDistance > tiny ? job.pole - (glm::dot(job.pole, toTarget) / targetDistance2) * toTarget
                                                : job.pole - glm::dot(job.pole, u) * u;
    const double polePart2 = glm::dot(polePart, polePart);
    Vec3 w;
    if (polePart2 > 1e-18 * glm::dot(job.pole, job.pole)) w = polePart * (1.0 / std::sqrt(polePart2));
    else w = perpendicularPart(upper, u, 1e-9 * a);
    if (w == Vec3(0.0)) w = anyPerpendicular(u);

    // 4. Law of cosines in the bend plane: with the end at distance c along u, the middle joint
    // is at x along u and h along w, where a^2 = x^2 + h^2 and b^2 = (c - x)^2 + h^2, giving
    // x = (a^2 - b^2 + c^2) / 2c. h >= 0 puts the middle on the pole side.
    // At the limits the triangle is flat and the formula's rounding would leave h at
    // sqrt(machine epsilon) * a (nanometres, in a direction that depends on the frame), so the
    // flat answers are written exactly. Order matters: c = 0 happens only for equal bones (to
    // rounding) folded onto the root, where the formula's limit is x = 0, h = a: the middle
    // stands straight out toward the pole. Otherwise straight (x = a) or folded (x = a when the
    // upper bone is the longer, -a when the lower is: the middle then sits behind the root).
    double x = 0.0;
    double h = 0.0;
    if (c <= tiny) h = a;
    else if (c >= reach) x = a;
    else if (c <= std::abs(a - b)) x = a >= b ? a : -a;
    else {
        x = ((a - b) * (a + b) + c * c) / (2.0 * c);
        h = std::sqrt(std::max(0.0, (a - x) * (a + x)));
    }
    const Vec3 newUpper = x * u + h * w;  // root -> new middle, length a
    const Vec3 newLower = c * u - newUpper;  // new middle -> new end, length b

    // 5. Rotations, each the shortest arc so no twist is added about the bones. The root turns
    // the first bone onto its new direction (carrying the whole chain); the middle then turns the
    // carried second bone onto the direction from the new middle to the new end. The bend-plane
    // normal is the axis for half turns, keeping them in the plane the chain bends in.
    const Vec3 bendNormal = glm::cross(u, w);
    // The second bone's wanted direction is the plan's (newLower, length b by construction),
    // not the new end less the rotated middle, which equals it to rounding but would wait for
    // the root's turn to be applied and then for a square root of its own.
    const Arc rootArc = arcBetween(upper, a, newUpper, a, bendNormal);
    const Vec3 newMiddle = job.root + rootArc.apply(upper);
    const Vec3 carriedLower = rootArc.apply(lower);
    const Arc middleArc = arcBetween(carriedLower, b, newLower, b, bendNormal);
    job.rootRotation = rootArc.unit();
    job.middleRotation = middleArc.unit();

    // 6. Reached is judged on what the rotations actually do, not on the plan.
    job.solvedMiddle = newMiddle;
    job.solvedEnd = newMiddle + middleArc.apply(carriedLower);
    const Vec3 miss = job.solvedEnd - job.target;
    job.reached = glm::dot(miss, miss) <= kReachTolerance * kReachTolerance;
    return true;
}

}  // namespace fa::ik_detail
