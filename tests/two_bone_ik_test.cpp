// TwoBoneIkJob: reachable, unreachable and too-close targets, the pole's side and its degenerate
// fallbacks, targets at the root and at full extension, a target behind the body, a sweep that
// must not snap, and refusals. Like ozz-animation's IK tests, every case runs again with the
// whole setup under identity, translated, rotated, uniformly scaled and mirrored parents; each
// run is also checked against the identity solution carried through the same transform. The
// whole suite runs twice: with the processor's best instruction set, and with the portable copy
// of the solve that processors without AVX2 run (engine/anim/cpu_dispatch.h).
#include "two_bone_ik.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cpu_dispatch.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

constexpr double kReachTolerance = 1e-4;   // metres, before scaling: "reached" is 0.1 mm
constexpr double kLengthTolerance = 1e-9;  // metres, before scaling: bones never stretch

// A parent transform applied to every input: p -> offset + scale * rotation * mirror(p).
// Directions (the pole) take the linear part only.
struct Frame {
    std::string name;
    Vec3 offset{0.0};
    Quat rotation{1, 0, 0, 0};
    double scale = 1.0;
    bool mirror = false;  // x -> -x before the rest: reverses handedness
    cpu::Path path = cpu::Path::Avx512;  // the instruction set the solve runs with (or the best there is)

    Vec3 direction(Vec3 v) const {
        if (mirror) v.x = -v.x;
        return rotation * v;
    }
    Vec3 point(const Vec3& p) const { return offset + scale * direction(p); }
    // point() undone: mirror(conj(rotation) * (p - offset) / scale).
    Vec3 untransformed(const Vec3& p) const {
        Vec3 v = glm::conjugate(rotation) * (p - offset) / scale;
        if (mirror) v.x = -v.x;
        return v;
    }
};

// A chain and its goal in the untransformed frame, metres.
struct Chain {
    Vec3 root, middle, end, target, pole;
    double soften = 1.0;
};

// Upper arm 0.30 m, forearm 0.25 m, slightly bent, pole forward (+z).
Chain arm() {
    Chain c;
    c.root = Vec3(0.0);
    c.middle = c.root + 0.30 * glm::normalize(Vec3(0.1, -1.0, 0.05));
    c.end = c.middle + 0.25 * glm::normalize(Vec3(0.3, -1.0, 0.2));
    c.target = Vec3(0.1, -0.35, 0.2);
    c.pole = Vec3(0, 0, 1);
    return c;
}

TwoBoneIkJob jobFor(const Chain& c, const Frame& f) {
    TwoBoneIkJob job;
    job.root = f.point(c.root);
    job.middle = f.point(c.middle);
    job.end = f.point(c.end);
    job.target = f.point(c.target);
    job.pole = f.direction(c.pole);
    job.soften = c.soften;
    return job;
}

// The rotation angle of unit `q`, radians in [0, pi]; atan2 keeps small angles accurate.
double angleOf(const Quat& q) {
    return 2.0 * std::atan2(glm::length(Vec3(q.x, q.y, q.z)), std::abs(q.w));
}
double angleBetween(const Vec3& a, const Vec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

struct Solved {
    TwoBoneIkJob job;      // in the frame
    Vec3 middle{0.0};      // new middle, metres, in the frame
    Vec3 end{0.0};         // new end, metres, in the frame
};

// Runs the chain in `f` and checks what must hold for every case: Run() succeeds, nothing is
// NaN, both bone lengths are kept, and (unless the case has no unique answer) the new joints are
// the identity frame's new joints carried through `f` — the mirror included.
Solved solve(const Chain& c, const Frame& f, bool equivariant = true) {
    Solved s;
    s.job = jobFor(c, f);
    EXPECT_TRUE(s.job.Run());
    const TwoBoneIkPositions p = applyTwoBoneIk(s.job);
    s.middle = p.middle;
    s.end = p.end;
    EXPECT_TRUE(isFinite(s.middle) && isFinite(s.end)) << "NaN in the solved chain";
    const double tol = kLengthTolerance * f.scale;
    EXPECT_NEAR(glm::length(s.middle - s.job.root), glm::length(s.job.middle - s.job.root), tol) << "upper bone";
    EXPECT_NEAR(glm::length(s.end - s.middle), glm::length(s.job.end - s.job.middle), tol) << "lower bone";
    // Shortest arcs: each rotation turns its bone by exactly the angle between the bone's old and
    // new directions, no more (any extra would be twist about the bone).
    const Vec3 carried = s.job.rootRotation * (s.job.end - s.job.middle);
    EXPECT_NEAR(angleOf(s.job.rootRotation), angleBetween(s.job.middle - s.job.root, s.middle - s.job.root), 1e-7)
        << "root rotation, radians";
    EXPECT_NEAR(angleOf(s.job.middleRotation), angleBetween(carried, s.end - s.middle), 1e-7)
        << "middle rotation, radians";
    if (equivariant) {
        TwoBoneIkJob identity = jobFor(c, Frame{});
        identity.Run();
        const TwoBoneIkPositions q = applyTwoBoneIk(identity);
        EXPECT_LT(glm::length(s.middle - f.point(q.middle)), 1e-9 * f.scale) << "middle vs transformed identity";
        EXPECT_LT(glm::length(s.end - f.point(q.end)), 1e-9 * f.scale) << "end vs transformed identity";
    }
    return s;
}

// The new middle's offset from the root along the pole's part perpendicular to `axis`: positive
// on the pole's side of the plane through the root containing the axis.
double poleSideOf(const Solved& s, const Vec3& axis) {
    const Vec3 p = glm::normalize(s.job.pole - glm::dot(s.job.pole, axis) * axis);
    return glm::dot(s.middle - s.job.root, p);
}

// The same about root -> target: the side of the plane through the root, the target and the
// pole's perpendicular normal.
double poleSide(const Solved& s) { return poleSideOf(s, glm::normalize(s.job.target - s.job.root)); }

// Step `i` of a sweep whose every solve starts from the last: solves `c` in `f`, checks that
// the middle moved less than `maxStep` (metres before scaling) from `previousMiddle`, and feeds
// the result back into `c`, in the untransformed frame the chain is described in.
Solved sweepStep(Chain& c, const Frame& f, int i, double maxStep, Vec3& previousMiddle) {
    const Solved s = solve(c, f, /*equivariant=*/i == 0);
    if (i > 0) {
        EXPECT_LT(glm::length(s.middle - previousMiddle), maxStep * f.scale) << "metres";
    }
    previousMiddle = s.middle;
    c.middle = f.untransformed(s.middle);
    c.end = f.untransformed(s.end);
    return s;
}

class TwoBoneIk : public ::testing::TestWithParam<Frame> {
protected:
    void SetUp() override { cpu::use(GetParam().path); }
    void TearDown() override { cpu::use(cpu::best()); }
};

TEST_P(TwoBoneIk, ReachableTargetsAreReached) {
    const Frame& f = GetParam();
    Rng rng(7);
    for (int i = 0; i < 200; ++i) {
        SCOPED_TRACE("target " + std::to_string(i));
        Chain c = arm();
        // Anywhere from just outside the fold limit (0.05 m) to just inside full reach (0.55 m).
        c.target = c.root + rng.uniform(0.051, 0.549) * rng.direction();
        const Solved s = solve(c, f);
        EXPECT_TRUE(s.job.reached);
        EXPECT_LT(glm::length(s.end - s.job.target), kReachTolerance * f.scale) << "metres";
    }
}

TEST_P(TwoBoneIk, UnreachableTargetStraightensTowardIt) {
    const Frame& f = GetParam();
    Chain c = arm();
    const Vec3 dir = glm::normalize(Vec3(0.4, -0.7, 0.6));
    c.target = c.root + 2.0 * dir;
    const Solved s = solve(c, f);
    EXPECT_FALSE(s.job.reached);
    // Straight, on the root -> target ray, at full length 0.55 m; no stretch toward the target.
    EXPECT_LT(glm::length(s.end - f.point(c.root + 0.55 * dir)), 1e-9 * f.scale);
    EXPECT_LT(glm::length(s.middle - f.point(c.root + 0.30 * dir)), 1e-6 * f.scale);
}

TEST_P(TwoBoneIk, UnreachableTargetsInEveryDirectionAreApproached) {
    const Frame& f = GetParam();
    Rng rng(13);
    for (int i = 0; i < 200; ++i) {
        SCOPED_TRACE("target " + std::to_string(i));
        Chain c = arm();
        const Vec3 dir = rng.direction();
        c.target = c.root + rng.uniform(0.551, 5.0) * dir;
        const Solved s = solve(c, f);  // bone lengths checked there
        EXPECT_FALSE(s.job.reached);
        // Straight along root -> target: the end at full reach on the ray, the middle on it too.
        EXPECT_LT(glm::length(s.end - f.point(c.root + 0.55 * dir)), 1e-9 * f.scale) << "metres";
        EXPECT_LT(glm::length(s.middle - f.point(c.root + 0.30 * dir)), 1e-6 * f.scale) << "metres";
    }
}

TEST_P(TwoBoneIk, RadialSweepThroughFullExtensionIsContinuous) {
    const Frame& f = GetParam();
    Chain c = arm();
    const Vec3 dir = glm::normalize(Vec3(0.2, -0.9, 0.3));
    // From near the fold limit out past full reach (0.55 m) in 1 mm steps, each solve starting
    // from the last: the elbow stays on the pole's side and never jumps. Near full extension
    // the middle moves fastest (its offset from the line goes as the square root of the
    // distance left), about 2.3 cm over the last millimetre; a flip would be twice its offset.
    Vec3 previousMiddle(0.0);
    for (int i = 0; i <= 700; ++i) {
        SCOPED_TRACE("step " + std::to_string(i));
        c.target = c.root + (0.06 + 0.001 * i) * dir;
        const Solved s = sweepStep(c, f, i, 0.03, previousMiddle);
        EXPECT_EQ(s.job.reached, 0.06 + 0.001 * i <= 0.55 + 1e-4);
        EXPECT_GT(poleSide(s), -1e-9 * f.scale);
    }
}

TEST_P(TwoBoneIk, TooCloseTargetFoldsTowardIt) {
    const Frame& f = GetParam();
    const Vec3 dir = glm::normalize(Vec3(-0.2, 0.3, 0.9));
    {
        SCOPED_TRACE("upper longer: fold limit 0.05 m");
        Chain c = arm();
        c.target = c.root + 0.01 * dir;
        const Solved s = solve(c, f);
        EXPECT_FALSE(s.job.reached);
        EXPECT_LT(glm::length(s.end - f.point(c.root + 0.05 * dir)), 1e-9 * f.scale);
    }
    {
        SCOPED_TRACE("lower longer: fold limit 0.10 m, middle behind the root");
        Chain c = arm();
        c.end = c.middle + 0.40 * glm::normalize(Vec3(0.3, -1.0, 0.2));
        c.target = c.root + 0.03 * dir;
        const Solved s = solve(c, f);
        EXPECT_FALSE(s.job.reached);
        EXPECT_LT(glm::length(s.end - f.point(c.root + 0.10 * dir)), 1e-9 * f.scale);
        EXPECT_LT(glm::length(s.middle - f.point(c.root - 0.30 * dir)), 1e-6 * f.scale);
    }
}

TEST_P(TwoBoneIk, MiddleBendsTowardThePole) {
    const Frame& f = GetParam();
    Rng rng(11);
    for (int i = 0; i < 200; ++i) {
        SCOPED_TRACE("case " + std::to_string(i));
        Chain c = arm();
        c.target = c.root + rng.uniform(0.06, 0.54) * rng.direction();
        c.pole = rng.uniform(0.1, 3.0) * rng.direction();
        const Vec3 u = glm::normalize(c.target - c.root);
        if (glm::length(glm::cross(u, glm::normalize(c.pole))) < 0.05) continue;  // near-parallel: own test
        const Solved s = solve(c, f);
        EXPECT_TRUE(s.job.reached);
        // Bent targets only (well inside reach), so the side is clear of zero: > 1 mm.
        EXPECT_GT(poleSide(s), 1e-3 * f.scale);
        // And in the plane of root, target and pole: no component along their normal.
        const Vec3 n = glm::normalize(glm::cross(s.job.target - s.job.root, s.job.pole));
        EXPECT_LT(std::abs(glm::dot(s.middle - s.job.root, n)), 1e-9 * f.scale);
    }
}

TEST_P(TwoBoneIk, PoleAlongTheAxisKeepsTheCurrentBendSide) {
    const Frame& f = GetParam();
    for (const double sign : {1.0, -1.0}) {
        SCOPED_TRACE(sign > 0 ? "pole toward the target" : "pole away from the target");
        Chain c = arm();
        c.pole = sign * 2.0 * (c.target - c.root);
        const Solved s = solve(c, f);
        EXPECT_TRUE(s.job.reached);
        // The side the old middle was on, perpendicular to root -> target.
        const Vec3 u = glm::normalize(s.job.target - s.job.root);
        const Vec3 oldUpper = s.job.middle - s.job.root;
        const Vec3 oldSide = glm::normalize(oldUpper - glm::dot(oldUpper, u) * u);
        EXPECT_GT(glm::dot(s.middle - s.job.root, oldSide), 1e-3 * f.scale);
    }
    {
        SCOPED_TRACE("pole along the axis and the chain straight along it: any bend, no NaN");
        Chain c = arm();
        const Vec3 dir = glm::normalize(Vec3(0.1, -1.0, 0.05));
        c.middle = c.root + 0.30 * dir;
        c.end = c.root + 0.55 * dir;
        c.target = c.root + 0.40 * dir;
        c.pole = dir;
        const Solved s = solve(c, f, /*equivariant=*/false);  // the perpendicular is arbitrary
        EXPECT_TRUE(s.job.reached);
        EXPECT_LT(glm::length(s.end - s.job.target), kReachTolerance * f.scale);
    }
}

TEST_P(TwoBoneIk, TargetAtTheRootKeepsTheChainDirection) {
    const Frame& f = GetParam();
    {
        SCOPED_TRACE("unequal bones: folds to 0.05 m along the current end direction");
        Chain c = arm();
        c.target = c.root;
        const Solved s = solve(c, f);
        const Vec3 oldDir = glm::normalize(s.job.end - s.job.root);
        EXPECT_LT(glm::length(s.end - (s.job.root + 0.05 * f.scale * oldDir)), 1e-9 * f.scale);
    }
    {
        SCOPED_TRACE("equal bones: the end folds onto the root");
        Chain c = arm();
        c.end = c.middle + 0.30 * glm::normalize(Vec3(0.3, -1.0, 0.2));
        c.target = c.root;
        const Solved s = solve(c, f);
        EXPECT_TRUE(s.job.reached);
        EXPECT_LT(glm::length(s.end - s.job.root), 1e-9 * f.scale);
        // With nowhere to point, the middle stands out toward the pole at full upper length.
        EXPECT_NEAR(poleSideOf(s, glm::normalize(s.job.end - s.job.root)), 0.30 * f.scale, 1e-9 * f.scale);
    }
}

TEST_P(TwoBoneIk, ExactlyFullExtensionIsReached) {
    const Frame& f = GetParam();
    Chain c = arm();
    const Vec3 dir = glm::normalize(Vec3(0.3, -0.8, 0.5));
    c.target = c.root + 0.55 * dir;
    // At exactly full reach, rounding in the parent transform decides whether the target is a
    // hair inside reach, where the middle's offset from the line is sqrt(rounding) * length
    // (nanometres): the transformed-identity check's 1e-9 does not apply; the 1e-6 below does.
    const Solved s = solve(c, f, /*equivariant=*/false);
    EXPECT_TRUE(s.job.reached);
    EXPECT_LT(glm::length(s.end - s.job.target), kReachTolerance * f.scale);
    EXPECT_LT(glm::length(s.middle - f.point(c.root + 0.30 * dir)), 1e-6 * f.scale);
    {
        SCOPED_TRACE("straight chain turned exactly around: half turns, no NaN");
        Chain back = arm();
        back.middle = back.root - 0.30 * dir;
        back.end = back.root - 0.55 * dir;
        back.target = back.root + 0.55 * dir;
        const Solved t = solve(back, f);
        EXPECT_TRUE(t.job.reached);
        EXPECT_LT(glm::length(t.end - t.job.target), kReachTolerance * f.scale);
    }
}

TEST_P(TwoBoneIk, TargetBehindTheBodyStillBendsTowardThePole) {
    const Frame& f = GetParam();
    Chain c = arm();
    c.target = Vec3(0.05, -0.25, -0.30);  // behind: opposite side of the forward (+z) pole
    c.pole = Vec3(0, 0, 1);
    const Solved s = solve(c, f);
    EXPECT_TRUE(s.job.reached);
    EXPECT_LT(glm::length(s.end - s.job.target), kReachTolerance * f.scale);
    EXPECT_GT(poleSide(s), 1e-3 * f.scale);
}

TEST_P(TwoBoneIk, SweepNeverSnapsAcrossThePolePlane) {
    const Frame& f = GetParam();
    Chain c = arm();
    // 1000 targets on an arc from in front, down, to behind and up again (300 degrees), 0.1 m to
    // the side so root -> target never lines up with the pole; each solve starts from the last.
    Vec3 previousMiddle(0.0);
    for (int i = 0; i < 1000; ++i) {
        SCOPED_TRACE("step " + std::to_string(i));
        const double angle = (-30.0 + 300.0 * i / 999.0) * kRadians;
        c.target = Vec3(0.1, -0.42 * std::sin(angle + kPi / 2), 0.42 * std::cos(angle + kPi / 2));
        // Target steps are ~2.2 mm; the middle moving more than 2 cm in one step is a snap.
        const Solved s = sweepStep(c, f, i, 0.02, previousMiddle);
        EXPECT_TRUE(s.job.reached);
        EXPECT_GT(poleSide(s), 0.0);
    }
}

TEST_P(TwoBoneIk, SoftenEasesTheLastOfTheReach) {
    const Frame& f = GetParam();
    Chain c = arm();
    c.soften = 0.9;  // easing starts at 0.495 m
    const Vec3 dir = glm::normalize(Vec3(0.3, -0.8, 0.5));
    c.target = c.root + 0.55 * dir;
    const Solved s = solve(c, f);
    EXPECT_FALSE(s.job.reached);
    const double distance = glm::length(s.end - s.job.root) / f.scale;
    EXPECT_GT(distance, 0.495);
    EXPECT_LT(distance, 0.55);
    c.target = c.root + 0.40 * dir;  // below the easing band: exact
    EXPECT_TRUE(solve(c, f).job.reached);
}

TEST_P(TwoBoneIk, InvalidInputsAreRefused) {
    const Frame& f = GetParam();
    const auto refused = [](TwoBoneIkJob job) {
        job.rootRotation = Quat(0.5, 0.5, 0.5, 0.5);
        job.reached = true;
        EXPECT_FALSE(job.Validate());
        EXPECT_FALSE(job.Run());
        EXPECT_EQ(job.rootRotation, Quat(1, 0, 0, 0));
        EXPECT_EQ(job.middleRotation, Quat(1, 0, 0, 0));
        EXPECT_FALSE(job.reached);
    };
    const TwoBoneIkJob good = jobFor(arm(), f);
    EXPECT_TRUE(good.Validate());
    {
        SCOPED_TRACE("zero-length upper bone");
        TwoBoneIkJob job = good;
        job.middle = job.root;
        refused(job);
    }
    {
        SCOPED_TRACE("zero-length lower bone");
        TwoBoneIkJob job = good;
        job.end = job.middle;
        refused(job);
    }
    {
        SCOPED_TRACE("NaN target");
        TwoBoneIkJob job = good;
        job.target.y = std::numeric_limits<double>::quiet_NaN();
        refused(job);
    }
    {
        SCOPED_TRACE("zero pole");
        TwoBoneIkJob job = good;
        job.pole = Vec3(0.0);
        refused(job);
    }
    {
        SCOPED_TRACE("soften outside (0, 1]");
        TwoBoneIkJob job = good;
        job.soften = 0.0;
        refused(job);
    }
}

std::vector<Frame> parents(cpu::Path path) {
    std::vector<Frame> frames = {
        Frame{"identity"}, Frame{"translated", Vec3(3, -2, 5)},
        Frame{"rotated", Vec3(0.0), glm::normalize(Quat(0.8, -0.3, 0.5, 0.2))},
        Frame{"scaled", Vec3(0.0), Quat(1, 0, 0, 0), 2.5}, Frame{"mirrored", Vec3(0.0), Quat(1, 0, 0, 0), 1.0, true},
        Frame{"allAtOnce", Vec3(-1, 4, 0.5), glm::normalize(Quat(0.3, 0.6, -0.2, 0.7)), 0.4, true}};
    for (Frame& f : frames) f.path = path;
    return frames;
}

INSTANTIATE_TEST_SUITE_P(Parents, TwoBoneIk, ::testing::ValuesIn(parents(cpu::Path::Avx512)),
                         [](const ::testing::TestParamInfo<Frame>& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(PortableParents, TwoBoneIk, ::testing::ValuesIn(parents(cpu::Path::Portable)),
                         [](const ::testing::TestParamInfo<Frame>& info) { return info.param.name; });

// Four jobs at once (the pose solver's limbs) give what each job's own Run() gives, under both
// instruction sets: usual chains, and in the other lanes the special cases the side-by-side
// form hands back to the scalar solve (a refused job, a target at the root, a pole along the
// target direction, softening, a bone turned by half a turn), in every lane position.
TEST(TwoBoneIkJob, FourSideBySideGiveWhatEachGivesAlone) {
    std::vector<TwoBoneIkJob> cases;
    for (int k = 0; k < 24; ++k) {
        Chain c = arm();
        const double t = 0.4 * k;
        c.target = Vec3(0.7 * std::sin(t), -0.6 * std::cos(1.3 * t), 0.5 * std::sin(0.7 * t));  // some out of reach
        c.pole = Vec3(std::cos(t), 0.2, 1.0);
        cases.push_back(jobFor(c, Frame{}));
    }
    TwoBoneIkJob special = cases[0];
    special.pole = Vec3(0.0);  // refused
    cases.push_back(special);
    special = cases[1];
    special.target = special.root;  // target at the root
    cases.push_back(special);
    special = cases[2];
    special.pole = special.target - special.root;  // pole along the target direction
    cases.push_back(special);
    special = cases[3];
    special.soften = 0.9;
    cases.push_back(special);
    special = cases[4];
    special.target = special.root - 0.5 * (special.middle - special.root);  // the upper bone turns by half a turn
    cases.push_back(special);
    special = cases[5];
    special.target.x = std::numeric_limits<double>::quiet_NaN();  // refused
    cases.push_back(special);
    for (cpu::Path path : {cpu::Path::Portable, cpu::Path::Avx512}) {
        SCOPED_TRACE(cpu::name(cpu::use(path)));
        for (size_t first = 0; first < cases.size(); ++first) {
            std::array<TwoBoneIkJob, 4> four;
            for (int l = 0; l < 4; ++l) four[l] = cases[(first + 7 * l) % cases.size()];
            std::array<TwoBoneIkJob, 4> alone = four;
            std::array<bool, 4> valid{};
            for (int l = 0; l < 4; ++l) valid[l] = alone[l].Run();
            runTwoBoneIkJobs(four);
            for (int l = 0; l < 4; ++l) {
                SCOPED_TRACE("case " + std::to_string((first + 7 * l) % cases.size()));
                EXPECT_EQ(four[l].reached, alone[l].reached);
                EXPECT_LT(glm::distance(four[l].solvedMiddle, alone[l].solvedMiddle), 1e-12) << "metres";
                EXPECT_LT(glm::distance(four[l].solvedEnd, alone[l].solvedEnd), 1e-12) << "metres";
                EXPECT_LT(glm::length(glm::dvec4(four[l].rootRotation.w - alone[l].rootRotation.w,
                                                 Vec3(four[l].rootRotation.x, four[l].rootRotation.y, four[l].rootRotation.z) -
                                                     Vec3(alone[l].rootRotation.x, alone[l].rootRotation.y, alone[l].rootRotation.z))),
                          1e-12);
                EXPECT_LT(glm::length(glm::dvec4(four[l].middleRotation.w - alone[l].middleRotation.w,
                                                 Vec3(four[l].middleRotation.x, four[l].middleRotation.y, four[l].middleRotation.z) -
                                                     Vec3(alone[l].middleRotation.x, alone[l].middleRotation.y, alone[l].middleRotation.z))),
                          1e-12);
                if (!valid[l]) {
                    EXPECT_EQ(four[l].rootRotation, Quat(1, 0, 0, 0)) << "a refused job keeps the identity";
                }
            }
        }
    }
    cpu::use(cpu::best());
}

// The two copies of the solve agree to rounding on the chains the body meets (FMA contracts
// some products in the AVX2 copy, so bit-identical is not asked).
TEST(TwoBoneIkJob, PortableAndAvx2CopiesAgree) {
    if (cpu::best() == cpu::Path::Portable) GTEST_SKIP() << "this processor has no AVX2 + FMA";
    for (int k = 0; k < 200; ++k) {
        Chain c = arm();
        const double t = 0.05 * k;
        c.target = Vec3(0.6 * std::sin(t), -0.5 * std::cos(1.3 * t), 0.4 * std::sin(0.7 * t));
        c.pole = Vec3(std::cos(t), 0.2, 1.0);
        TwoBoneIkJob portable = jobFor(c, Frame{}), wide = portable;
        cpu::use(cpu::Path::Portable);
        ASSERT_TRUE(portable.Run());
        cpu::use(cpu::best());
        ASSERT_TRUE(wide.Run());
        const TwoBoneIkPositions p = applyTwoBoneIk(portable), w = applyTwoBoneIk(wide);
        EXPECT_LT(glm::distance(p.middle, w.middle), 1e-12) << "metres, case " << k;
        EXPECT_LT(glm::distance(p.end, w.end), 1e-12) << "metres, case " << k;
        EXPECT_EQ(portable.reached, wide.reached) << "case " << k;
    }
}

}  // namespace
}  // namespace fa
