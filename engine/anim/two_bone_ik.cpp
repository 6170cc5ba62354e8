// Analytic two-bone IK. The solve works on positions first (where the middle and end must go)
// and only then turns those into two shortest-arc rotations, so that every degenerate case is
// decided once, on vectors, and the rotations never carry twist the positions did not ask for.
#include "two_bone_ik.h"

#include "two_bone_ik_solve.h"

namespace fa {
namespace ik_detail {

// The smallest rotation taking direction `from` to direction `to` (both unit). For nearly
// opposite vectors the cross product is too short to give a trustworthy axis, so the turn is
// split: half a turn about `preferredAxis` (made perpendicular to `from`; the bend-plane normal,
// so the half turn stays in the bend plane), then the now short, well-conditioned arc from
// -from to to.
Quat shortestArc(const Vec3& from, const Vec3& to, const Vec3& preferredAxis) {
    const Vec3 half = from + to;
    if (glm::dot(half, half) > 1e-6) {
        // Half-vector form: q = (from . h, from x h) with h the unit bisector. Exact for any
        // angle away from pi and needs no trigonometry.
        const Vec3 h = glm::normalize(half);
        const Vec3 axis = glm::cross(from, h);
        return glm::normalize(Quat(glm::dot(from, h), axis.x, axis.y, axis.z));
    }
    Vec3 axis = perpendicularPart(preferredAxis, from, 1e-6);
    if (axis == Vec3(0.0)) axis = anyPerpendicular(from);
    const Quat flip = glm::angleAxis(kPi, axis);
    return glm::normalize(shortestArc(-from, to, axis) * flip);
}

}  // namespace ik_detail

namespace {

FA_KERNEL bool runPortable(TwoBoneIkJob& job) { return ik_detail::runTwoBoneIk(job); }
#if FA_HAS_X86_64_V3
FA_KERNEL FA_TARGET_X86_64_V3 bool runX86_64_v3(TwoBoneIkJob& job) { return ik_detail::runTwoBoneIk(job); }
#endif

}  // namespace

bool TwoBoneIkJob::Validate() const { return ik_detail::validTwoBoneIk(*this); }

bool TwoBoneIkJob::Run() {
#if FA_HAS_X86_64_V3
    if (cpu::current() != cpu::Path::Portable) return runX86_64_v3(*this);
#endif
    return runPortable(*this);
}

TwoBoneIkPositions applyTwoBoneIk(const TwoBoneIkJob& job) {
    TwoBoneIkPositions out;
    out.middle = job.root + job.rootRotation * (job.middle - job.root);
    out.end = out.middle + job.middleRotation * (job.rootRotation * (job.end - job.middle));
    return out;
}

}  // namespace fa
