// Four two-bone IK jobs side by side (two_bone_ik.h, runTwoBoneIkJobs): the pose solver's two
// arms and two legs each frame. On x86-64-v3 each double of the solve becomes a 4-lane AVX2
// register, one lane a limb (structure of arrays), so the four limbs cost about one: the same
// steps as ik_detail::runTwoBoneIk in the same order, for the case every frame meets. A lane
// that needs one of the scalar solve's special cases (a refused job, softening, a target at
// the root, a pole along the target direction, a bone turned by nearly half a turn) is solved
// again by the scalar solve afterwards, so every case gives what Run() gives.
#include "two_bone_ik_solve.h"

#if FA_HAS_X86_64_V3
#include <immintrin.h>
#endif

namespace fa {
namespace {

#if FA_HAS_X86_64_V3
#define FA_X4 FA_TARGET_X86_64_V3 inline

using D4 = __m256d;   // one double per limb
struct V3 {           // one Vec3 per limb
    D4 x, y, z;
};

FA_X4 D4 splat(double v) { return _mm256_set1_pd(v); }
FA_X4 V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
FA_X4 V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
FA_X4 V3 scaled(const V3& a, D4 s) { return {a.x * s, a.y * s, a.z * s}; }
FA_X4 D4 dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
FA_X4 V3 cross(const V3& a, const V3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
FA_X4 D4 lanesWhere(D4 mask, D4 yes, D4 no) { return _mm256_blendv_pd(no, yes, mask); }
FA_X4 D4 greater(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
FA_X4 D4 greaterOrEqual(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
FA_X4 D4 lessOrEqual(D4 a, D4 b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }

FA_X4 V3 gather(const std::array<TwoBoneIkJob, 4>& jobs, Vec3 TwoBoneIkJob::*field) {
    const Vec3 &p = jobs[0].*field, &q = jobs[1].*field, &r = jobs[2].*field, &s = jobs[3].*field;
    return {_mm256_setr_pd(p.x, q.x, r.x, s.x), _mm256_setr_pd(p.y, q.y, r.y, s.y),
            _mm256_setr_pd(p.z, q.z, r.z, s.z)};
}

// ik_detail::Arc with four lanes: the unnormalised quaternion (w, u) and 1 / |q|^2.
struct Arc4 {
    D4 w;
    V3 u;
    D4 inverseNorm2;
};
FA_X4 V3 apply(const Arc4& arc, const V3& v) {
    const V3 uv = cross(arc.u, v);
    return v + scaled(scaled(uv, arc.w) + cross(arc.u, uv), arc.inverseNorm2 + arc.inverseNorm2);
}
// ik_detail::arcBetween's usual case; `ok` loses the lanes near a half turn.
FA_X4 Arc4 arcBetween(const V3& from, D4 fromLength, const V3& to, D4 toLength, D4& ok) {
    const D4 lengths = fromLength * toLength;
    const V3 half = scaled(from, toLength) + scaled(to, fromLength);
    ok = _mm256_and_pd(ok, greater(dot(half, half), splat(1e-6) * lengths * lengths));
    Arc4 arc;
    arc.u = cross(from, to);
    arc.w = lengths + dot(from, to);
    arc.inverseNorm2 = splat(1.0) / (arc.w * arc.w + dot(arc.u, arc.u));
    return arc;
}

FA_KERNEL FA_TARGET_X86_64_V3 void runFourX86_64_v3(std::array<TwoBoneIkJob, 4>& jobs) {
    const V3 root = gather(jobs, &TwoBoneIkJob::root), middle = gather(jobs, &TwoBoneIkJob::middle);
    const V3 end = gather(jobs, &TwoBoneIkJob::end), target = gather(jobs, &TwoBoneIkJob::target);
    const V3 pole = gather(jobs, &TwoBoneIkJob::pole);
    const D4 zero = _mm256_setzero_pd();
    // Validate(): finite inputs (v * 0 is 0 only for finite v), bones and pole not zero; and
    // no softening, which this form leaves to the scalar solve.
    D4 ok = _mm256_setr_pd(jobs[0].soften == 1.0 ? -1.0 : 0.0, jobs[1].soften == 1.0 ? -1.0 : 0.0,
                           jobs[2].soften == 1.0 ? -1.0 : 0.0, jobs[3].soften == 1.0 ? -1.0 : 0.0);
    ok = _mm256_cmp_pd(ok, zero, _CMP_NEQ_OQ);
    const V3 all = root + middle + end + target + pole;
    ok = _mm256_and_pd(ok, _mm256_cmp_pd((all.x + all.y + all.z) * zero, zero, _CMP_EQ_OQ));
    const V3 upper = middle - root, lower = end - middle;
    const D4 upper2 = dot(upper, upper), lower2 = dot(lower, lower), pole2 = dot(pole, pole);
    ok = _mm256_and_pd(ok, _mm256_and_pd(greater(upper2, zero), _mm256_and_pd(greater(lower2, zero), greater(pole2, zero))));

    // The steps of ik_detail::runTwoBoneIk, numbered as there.
    const D4 a = _mm256_sqrt_pd(upper2), b = _mm256_sqrt_pd(lower2);
    const D4 reach = a + b;
    const D4 tiny = splat(1e-12) * reach;
    // 1.
    const V3 toTarget = target - root;
    const D4 targetDistance2 = dot(toTarget, toTarget);
    const D4 targetDistance = _mm256_sqrt_pd(targetDistance2);
    ok = _mm256_and_pd(ok, greater(targetDistance, tiny));
    const V3 u = scaled(toTarget, splat(1.0) / targetDistance);
    // 2. (std::clamp(c, |a - b|, reach), the bounds in order)
    const D4 folded = _mm256_andnot_pd(splat(-0.0), a - b);
    const D4 c = _mm256_min_pd(_mm256_max_pd(targetDistance, folded), reach);
    // 3.
    const V3 polePart = pole - scaled(toTarget, dot(pole, toTarget) / targetDistance2);
    const D4 polePart2 = dot(polePart, polePart);
    ok = _mm256_and_pd(ok, greater(polePart2, splat(1e-18) * pole2));
    const V3 w = scaled(polePart, splat(1.0) / _mm256_sqrt_pd(polePart2));
    // 4. (c > tiny wherever `ok`: c is at least targetDistance or reach)
    const D4 straight = greaterOrEqual(c, reach);
    const D4 flat = _mm256_or_pd(straight, lessOrEqual(c, folded));
    const D4 xBent = ((a - b) * (a + b) + c * c) / (c + c);
    const D4 hBent = _mm256_sqrt_pd(_mm256_max_pd(zero, (a - xBent) * (a + xBent)));
    const D4 xFlat = lanesWhere(_mm256_or_pd(straight, greaterOrEqual(a, b)), a, -a);
    const D4 x = lanesWhere(flat, xFlat, xBent);
    const D4 h = lanesWhere(flat, zero, hBent);
    const V3 newUpper = scaled(u, x) + scaled(w, h);
    const V3 newLower = scaled(u, c) - newUpper;
    // 5.
    const Arc4 rootArc = arcBetween(upper, a, newUpper, a, ok);
    const V3 newMiddle = root + apply(rootArc, upper);
    const V3 carriedLower = apply(rootArc, lower);
    const Arc4 middleArc = arcBetween(carriedLower, b, newLower, b, ok);
    const D4 rootScale = _mm256_sqrt_pd(rootArc.inverseNorm2), middleScale = _mm256_sqrt_pd(middleArc.inverseNorm2);
    // 6.
    const V3 solvedEnd = newMiddle + apply(middleArc, carriedLower);
    const V3 miss = solvedEnd - target;
    const D4 reached = lessOrEqual(dot(miss, miss), splat(ik_detail::kReachTolerance * ik_detail::kReachTolerance));

    alignas(32) double out[14][4];
    const D4 lanes[14] = {rootArc.w * rootScale, rootArc.u.x * rootScale, rootArc.u.y * rootScale,
                          rootArc.u.z * rootScale, middleArc.w * middleScale, middleArc.u.x * middleScale,
                          middleArc.u.y * middleScale, middleArc.u.z * middleScale, newMiddle.x, newMiddle.y,
                          newMiddle.z, solvedEnd.x, solvedEnd.y, solvedEnd.z};
    for (int k = 0; k < 14; ++k) _mm256_store_pd(out[k], lanes[k]);
    const int usual = _mm256_movemask_pd(ok), wasReached = _mm256_movemask_pd(reached);
    for (int l = 0; l < 4; ++l) {
        TwoBoneIkJob& job = jobs[l];
        if (!(usual >> l & 1)) {
            ik_detail::runTwoBoneIk(job);
            continue;
        }
        job.rootRotation = Quat(out[0][l], out[1][l], out[2][l], out[3][l]);
        job.middleRotation = Quat(out[4][l], out[5][l], out[6][l], out[7][l]);
        job.solvedMiddle = Vec3(out[8][l], out[9][l], out[10][l]);
        job.solvedEnd = Vec3(out[11][l], out[12][l], out[13][l]);
        job.reached = wasReached >> l & 1;
    }
}
#endif

}  // namespace

void runTwoBoneIkJobs(std::array<TwoBoneIkJob, 4>& jobs) {
#if FA_HAS_X86_64_V3
    if (cpu::current() != cpu::Path::Portable) return runFourX86_64_v3(jobs);
#endif
    for (TwoBoneIkJob& job : jobs) ik_detail::runTwoBoneIk(job);
}

}  // namespace fa
