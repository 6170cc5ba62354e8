// sphere_fit (§3.2): exact points on a full sphere and on a cap, noisy points on the cap of an
// arm circle, each re-run under identity, translated, rotated, scaled and mirrored inputs (the
// ozz-animation way), and a refusal naming each degenerate input.
#include "sphere_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "error.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

// `count` directions spread evenly (a Fibonacci spiral) over the cap of half-angle
// `halfAngleDeg` about `axis`; 180 degrees is the whole sphere.
std::vector<Vec3> capDirections(const Vec3& axis, double halfAngleDeg, int count) {
    const Vec3 a = glm::normalize(axis);
    const Vec3 helper = std::abs(a.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    const Vec3 u = glm::normalize(glm::cross(a, helper));
    const Vec3 v = glm::cross(a, u);
    const double lowestCos = std::cos(halfAngleDeg * kRadians);
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    std::vector<Vec3> out;
    for (int i = 0; i < count; ++i) {
        const double c = 1.0 - (1.0 - lowestCos) * (i + 0.5) / count;
        const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
        const double phi = golden * i;
        out.push_back(c * a + s * std::cos(phi) * u + s * std::sin(phi) * v);
    }
    return out;
}

std::vector<Vec3> onSphere(const Vec3& centre, double radius, const std::vector<Vec3>& directions) {
    std::vector<Vec3> out;
    for (const Vec3& d : directions) out.push_back(centre + radius * d);
    return out;
}

// x -> translation + linear x, with linear = scale times a rotation (or a reflection).
struct Placement {
    const char* name;
    glm::dmat3 linear;
    Vec3 translation;
    double scale;
    Vec3 apply(const Vec3& p) const { return translation + linear * p; }
};

std::vector<Placement> placements() {
    const glm::dmat3 turn = glm::mat3_cast(glm::angleAxis(1.1, glm::normalize(Vec3(0.3, -0.8, 0.5))));
    glm::dmat3 mirror(1.0);
    mirror[0][0] = -1.0;
    return {
        {"identity", glm::dmat3(1.0), Vec3(0.0), 1.0},
        {"translated by (3, -2, 5)", glm::dmat3(1.0), Vec3(3, -2, 5), 1.0},
        {"rotated 63 degrees about (0.3, -0.8, 0.5)", turn, Vec3(0.0), 1.0},
        {"scaled x2", glm::dmat3(2.0), Vec3(0.0), 2.0},
        {"mirrored in x", mirror, Vec3(0.0), 1.0},
        {"scaled x2, rotated and translated", 2.0 * turn, Vec3(3, -2, 5), 2.0},
    };
}

std::vector<Vec3> placed(const Placement& placement, const std::vector<Vec3>& points) {
    std::vector<Vec3> out;
    for (const Vec3& p : points) out.push_back(placement.apply(p));
    return out;
}

// Exact points: the centre and radius to a micrometre, whatever the placement.
void expectExactFit(const std::vector<Vec3>& points, const Vec3& centre, double radius) {
    for (const Placement& placement : placements()) {
        SCOPED_TRACE(placement.name);
        const SphereFit fit = fitSphere(placed(placement, points));
        EXPECT_LT(glm::distance(fit.centre, placement.apply(centre)), 1e-6 * placement.scale) << "metres";
        EXPECT_NEAR(fit.radius, radius * placement.scale, 1e-6 * placement.scale) << "metres";
        EXPECT_LT(fit.rms, 1e-9 * placement.scale) << "metres";
        EXPECT_LT(fit.centreStdError, 1e-6 * placement.scale) << "metres";
    }
}

TEST(FitSphere, ExactPointsOnFullSphere) {
    const Vec3 centre(0.2, 1.4, -0.3);
    expectExactFit(onSphere(centre, 0.6, capDirections(Vec3(0, 1, 0), 180, 100)), centre, 0.6);
}

TEST(FitSphere, ExactPointsOn30DegreeCap) {
    const Vec3 centre(-0.19, 1.42, 0.05);
    expectExactFit(onSphere(centre, 0.62, capDirections(Vec3(-1, -0.2, 0.3), 30, 70)), centre, 0.62);
}

TEST(FitSphere, FourPointsDetermineTheSphereExactlyButNotItsUncertainty) {
    const Vec3 centre(1, 2, 3);
    const std::vector<Vec3> points{centre + Vec3(0.5, 0, 0), centre + Vec3(0, 0.5, 0), centre + Vec3(0, 0, 0.5),
                                   centre + Vec3(-0.3, -0.4, 0)};
    const SphereFit fit = fitSphere(points);
    EXPECT_LT(glm::distance(fit.centre, centre), 1e-9);
    EXPECT_NEAR(fit.radius, 0.5, 1e-9);
    EXPECT_TRUE(std::isinf(fit.centreStdError)) << "no residual degrees of freedom";
}

// An arm circle's capture: 70 points on a 40 degree cap of an arm 0.6 m long, 0.3 mm of
// tracking noise. The centre to a centimetre, and a standard error that tells the truth.
TEST(FitSphere, NoisyArmCircleCapCentreWithinOneCentimetre) {
    const Vec3 centre(0.18, 1.43, -0.02);
    const double radius = 0.6;
    Rng rng(20240611);
    std::vector<Vec3> points = onSphere(centre, radius, capDirections(Vec3(1, -0.3, 0.2), 40, 70));
    for (Vec3& p : points) p += rng.gaussian3(0.0003);

    const SphereFit reference = fitSphere(points);
    for (const Placement& placement : placements()) {
        SCOPED_TRACE(placement.name);
        const double s = placement.scale;
        const SphereFit fit = fitSphere(placed(placement, points));
        const double error = glm::distance(fit.centre, placement.apply(centre));
        EXPECT_LT(error, 0.01 * s) << "metres";
        EXPECT_NEAR(fit.radius, radius * s, 0.01 * s) << "metres";
        EXPECT_GT(fit.centreStdError, 0.0001 * s) << "metres";
        EXPECT_LT(fit.centreStdError, 0.02 * s) << "metres";
        EXPECT_LT(error, 4.0 * fit.centreStdError) << "the standard error must not be optimistic";
        EXPECT_NEAR(fit.rms, 0.0003 * s, 0.0001 * s) << "metres: the noise's radial part";
        // Equivariance: the placed fit is the placed reference fit, to roundoff.
        EXPECT_LT(glm::distance(fit.centre, placement.apply(reference.centre)), 1e-8 * s);
        EXPECT_NEAR(fit.radius, reference.radius * s, 1e-8 * s);
        EXPECT_NEAR(fit.centreStdError, reference.centreStdError * s, 1e-6 * reference.centreStdError * s);
    }
}

// Many noisy captures: the standard error should match the spread of the actual errors, not
// only bound one draw.
TEST(FitSphere, StandardErrorMatchesTheScatterOfRepeatedCaptures) {
    const Vec3 centre(0.0, 1.4, 0.0);
    const std::vector<Vec3> exact = onSphere(centre, 0.6, capDirections(Vec3(1, 0, 0), 40, 70));
    Rng rng(77);
    double sumSquaredError = 0, sumSquaredStdError = 0;
    const int trials = 200;
    for (int trial = 0; trial < trials; ++trial) {
        std::vector<Vec3> points = exact;
        for (Vec3& p : points) p += rng.gaussian3(0.0003);
        const SphereFit fit = fitSphere(points);
        const double e = glm::distance(fit.centre, centre);
        sumSquaredError += e * e;
        // Total variance: the trace of the covariance (the std error is its largest axis only).
        const glm::dmat3& c = fit.centreCovariance;
        sumSquaredStdError += c[0][0] + c[1][1] + c[2][2];
    }
    const double rmsError = std::sqrt(sumSquaredError / trials);
    const double predicted = std::sqrt(sumSquaredStdError / trials);
    EXPECT_NEAR(rmsError / predicted, 1.0, 0.2) << "actual " << rmsError << " m, predicted " << predicted << " m";
}

TEST(FitSphereRefuses, ThreePoints) {
    const std::vector<Vec3> points{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    EXPECT_THAT(inputErrorOf([&] { fitSphere(points); }), HasSubstr("at least 4 points, got 3"));
}

TEST(FitSphereRefuses, IdenticalPoints) {
    const std::vector<Vec3> points(10, Vec3(0.2, 1.4, -0.3));
    EXPECT_THAT(inputErrorOf([&] { fitSphere(points); }), HasSubstr("identical, collinear or coplanar"));
}

TEST(FitSphereRefuses, CollinearPoints) {
    std::vector<Vec3> points;
    for (int i = 0; i < 10; ++i) points.push_back(Vec3(0.2, 1.4, -0.3) + 0.05 * i * glm::normalize(Vec3(1, 2, -0.5)));
    EXPECT_THAT(inputErrorOf([&] { fitSphere(points); }), HasSubstr("identical, collinear or coplanar"));
}

// A single circle (an arm swung in one plane) lies on infinitely many spheres.
TEST(FitSphereRefuses, CoplanarPointsOnOneCircle) {
    for (const Placement& placement : placements()) {
        SCOPED_TRACE(placement.name);
        std::vector<Vec3> circle;
        for (int i = 0; i < 40; ++i) {
            const double a = 2.0 * kPi * i / 40.0;
            circle.push_back(Vec3(0.2, 1.4, -0.3) + 0.6 * Vec3(std::cos(a), std::sin(a), 0.0));
        }
        const std::vector<Vec3> points = placed(placement, circle);
        EXPECT_THAT(inputErrorOf([&] { fitSphere(points); }), HasSubstr("identical, collinear or coplanar"));
    }
}

TEST(FitSphereRefuses, NonFinitePointNamedByIndex) {
    std::vector<Vec3> points = onSphere(Vec3(0.0), 0.6, capDirections(Vec3(0, 1, 0), 180, 20));
    points[5].x = std::nan("");
    EXPECT_THAT(inputErrorOf([&] { fitSphere(points); }), HasSubstr("point 5 is not finite"));
    points[5].x = 0;
    points[19].z = -INFINITY;
    EXPECT_THAT(inputErrorOf([&] { fitSphere(points); }), HasSubstr("point 19 is not finite"));
}

}  // namespace
}  // namespace fa
