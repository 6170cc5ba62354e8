// plane_fit (Algorithm 1, line 2): exact and noisy points on planes of every orientation, the
// vertical plane a z = f(x, y) fit cannot represent, and a refusal naming each degenerate input.
#include "plane_fit.h"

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

// Two unit vectors spanning the plane normal to n.
void basisOf(const Vec3& n, Vec3& u, Vec3& v) {
    const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    u = glm::normalize(glm::cross(n, helper));
    v = glm::cross(n, u);
}

// Points n * d + a u + b v, a and b uniform in [-halfSize, halfSize].
std::vector<Vec3> pointsOnPlane(Rng& rng, const Vec3& n, double d, int count, double halfSize) {
    Vec3 u, v;
    basisOf(n, u, v);
    std::vector<Vec3> points;
    for (int i = 0; i < count; ++i)
        points.push_back(d * n + rng.uniform(-halfSize, halfSize) * u + rng.uniform(-halfSize, halfSize) * v);
    return points;
}

// Normal equal to truth up to sign, and d with the same sign.
void expectPlane(const Plane& plane, const Vec3& normal, double d, double normalTolerance, double dTolerance) {
    const double sign = glm::dot(plane.normal, normal) < 0 ? -1.0 : 1.0;
    EXPECT_LT(glm::length(plane.normal - sign * normal), normalTolerance)
        << "normal (" << plane.normal.x << ", " << plane.normal.y << ", " << plane.normal.z << ")";
    EXPECT_NEAR(plane.d, sign * d, dTolerance);
    EXPECT_NEAR(glm::length(plane.normal), 1.0, 1e-12);
}

TEST(FitPlane, ExactPointsOnPlanesOfAnyOrientation) {
    Rng rng(1);
    for (int trial = 0; trial < 100; ++trial) {
        SCOPED_TRACE("random plane " + std::to_string(trial));
        const Vec3 n = rng.direction();
        const double d = rng.uniform(-5, 5);
        const std::vector<Vec3> points = pointsOnPlane(rng, n, d, 3 + trial % 20, 1.0);
        const Plane plane = fitPlane(points);
        expectPlane(plane, n, d, 1e-9, 1e-9);
        // rms is the square root of the smallest eigenvalue, which roundoff leaves at about
        // 1e-16 m^2: a tenth of a micrometre is "zero" here.
        EXPECT_LT(plane.rms, 1e-7) << "metres";
        Vec3 mean(0.0);
        for (const Vec3& p : points) mean += p;
        mean /= static_cast<double>(points.size());
        EXPECT_LT(glm::distance(plane.centroid, mean), 1e-12);
    }
}

TEST(FitPlane, ThreePointsDetermineTheirPlane) {
    const std::vector<Vec3> points{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const Plane plane = fitPlane(points);
    expectPlane(plane, glm::normalize(Vec3(1, 1, 1)), 1.0 / std::sqrt(3.0), 1e-12, 1e-12);
    EXPECT_LT(plane.rms, 1e-7);
}

// The body plane of a user facing +X or -X is x = const: z = a x + b y + d cannot represent it.
TEST(FitPlane, VerticalPlaneFacingPlusOrMinusX) {
    const std::vector<Vec3> points{{1.7, 1.62, 0.0},  {1.7, 1.45, -0.8}, {1.7, 1.45, 0.8},
                                   {1.7, 0.98, 0.02}, {1.7, 0.08, -0.1}, {1.7, 0.08, 0.1}};
    const Plane plane = fitPlane(points);
    expectPlane(plane, Vec3(1, 0, 0), 1.7, 1e-9, 1e-9);
    EXPECT_LT(plane.rms, 1e-7);

    std::vector<Vec3> mirrored = points;
    for (Vec3& p : mirrored) p.x = -p.x;
    expectPlane(fitPlane(mirrored), Vec3(-1, 0, 0), 1.7, 1e-9, 1e-9);
}

TEST(FitPlane, HorizontalPlane) {
    const std::vector<Vec3> points{{0, 0.5, 0}, {1, 0.5, 0}, {0, 0.5, 1}, {-2, 0.5, 3}};
    expectPlane(fitPlane(points), Vec3(0, 1, 0), 0.5, 1e-9, 1e-9);
}

// Six points spread like a T-pose's devices (1.8 m by 1.8 m), 0.5 mm of tracking noise.
TEST(FitPlane, NoisyTPoseSizedPointsNormalWithinHalfADegree) {
    Rng rng(20240611);
    for (int trial = 0; trial < 100; ++trial) {
        SCOPED_TRACE("random plane " + std::to_string(trial));
        const Vec3 n = rng.direction();
        const double d = rng.uniform(-3, 3);
        std::vector<Vec3> points = pointsOnPlane(rng, n, d, 6, 0.9);
        for (Vec3& p : points) p += rng.gaussian3(0.0005);
        const Plane plane = fitPlane(points);
        const double angle = std::acos(std::min(1.0, std::abs(glm::dot(plane.normal, n)))) * kDegrees;
        EXPECT_LT(angle, 0.5) << "degrees";
        EXPECT_LT(plane.rms, 0.002) << "metres";
    }
}

// With many points the RMS distance is the noise's normal component: 0.5 mm.
TEST(FitPlane, NoisyRmsIsTheNoiseLevel) {
    Rng rng(42);
    const Vec3 n = glm::normalize(Vec3(0.3, -0.2, 0.9));
    std::vector<Vec3> points = pointsOnPlane(rng, n, 0.7, 2000, 1.0);
    for (Vec3& p : points) p += rng.gaussian3(0.0005);
    const Plane plane = fitPlane(points);
    EXPECT_NEAR(plane.rms, 0.0005, 0.00005) << "metres";
    EXPECT_NEAR(std::abs(plane.d), 0.7, 0.0001) << "metres";
}

TEST(ProjectOntoPlane, PointOffThePlaneLandsOnItAlongTheNormal) {
    const std::vector<Vec3> points{{1.7, 1.62, 0.0}, {1.7, 1.45, -0.8}, {1.7, 1.45, 0.8}};
    const Plane plane = fitPlane(points);
    const Vec3 projected = projectOntoPlane(plane, Vec3(2.0, 0.3, -0.4));
    EXPECT_NEAR(projected.x, 1.7, 1e-12);
    EXPECT_NEAR(projected.y, 0.3, 1e-12);
    EXPECT_NEAR(projected.z, -0.4, 1e-12);
}

TEST(FitPlaneRefuses, FewerThanThreePoints) {
    std::vector<Vec3> points;
    EXPECT_THAT(inputErrorOf([&] { fitPlane(points); }), HasSubstr("at least 3 points, got 0"));
    points = {{0, 0, 0}, {1, 0, 0}};
    EXPECT_THAT(inputErrorOf([&] { fitPlane(points); }), HasSubstr("at least 3 points, got 2"));
}

TEST(FitPlaneRefuses, IdenticalPoints) {
    const std::vector<Vec3> points(5, Vec3(0.4, 1.2, -3.0));
    EXPECT_THAT(inputErrorOf([&] { fitPlane(points); }), HasSubstr("identical or collinear"));
}

TEST(FitPlaneRefuses, CollinearPoints) {
    Rng rng(8);
    for (int trial = 0; trial < 20; ++trial) {
        SCOPED_TRACE("random line " + std::to_string(trial));
        const Vec3 start(rng.uniform(-5, 5), rng.uniform(0, 2), rng.uniform(-5, 5));
        const Vec3 direction = rng.direction();
        std::vector<Vec3> points;
        for (int i = 0; i < 6; ++i) points.push_back(start + rng.uniform(-1, 1) * direction);
        EXPECT_THAT(inputErrorOf([&] { fitPlane(points); }), HasSubstr("collinear"));
    }
}

TEST(FitPlaneRefuses, NonFinitePointNamedByIndex) {
    std::vector<Vec3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    points[2].y = std::nan("");
    EXPECT_THAT(inputErrorOf([&] { fitPlane(points); }), HasSubstr("point 2 is not finite"));
    points[2].y = 1;
    points[3].z = INFINITY;
    EXPECT_THAT(inputErrorOf([&] { fitPlane(points); }), HasSubstr("point 3 is not finite"));
}

}  // namespace
}  // namespace fa
