// The shoulder-girdle fit: a centre that rises and comes forward with the arm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "error.h"
#include "shoulder_fit.h"

namespace fa {
namespace {

const Vec3 kUp(0, 1, 0), kForward(0, 0, -1);
const Vec3 kShoulder(0.4, 1.45, -0.2);
constexpr double kArm = 0.6;

// Arm circles about the right arm's lateral axis, half-angle up to `capDeg`, the centre moving
// by `rise` up and `protraction` forward as the model says.
std::vector<Vec3> circles(double capDeg, double rise, double protraction, double noise, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> jitter(0, noise);
    std::vector<Vec3> points;
    for (int ring = 1; ring <= 6; ++ring) {
        const double theta = capDeg * ring / 6.0 * M_PI / 180;
        for (int k = 0; k < 30; ++k) {
            const double phi = 2 * M_PI * k / 30 + ring;
            const Vec3 u = glm::normalize(Vec3(std::cos(theta), std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi)));
            const Vec3 centre = kShoulder + rise * std::max(0.0, glm::dot(u, kUp)) * kUp +
                                protraction * std::max(0.0, glm::dot(u, kForward)) * kForward;
            points.push_back(centre + kArm * u + Vec3(jitter(rng), jitter(rng), jitter(rng)));
        }
    }
    return points;
}

TEST(FitShoulderSphere, RecoversTheLevelShoulderUnderARisingGirdle) {
    const auto points = circles(40, 0.02, 0.01, 0.0, 1);
    const ShoulderFit fit = fitShoulderSphere(points, kUp, kForward);
    EXPECT_LT(glm::distance(fit.sphere.centre, kShoulder), 0.001) << "metres";
    EXPECT_NEAR(fit.sphere.radius, kArm, 0.001);
    EXPECT_NEAR(fit.riseUp, 0.02, 0.002);
    EXPECT_NEAR(fit.riseForward, 0.01, 0.002);
}

TEST(FitShoulderSphere, PlainSphereGivesNoRise) {
    const auto points = circles(40, 0.0, 0.0, 0.0003, 2);
    const ShoulderFit fit = fitShoulderSphere(points, kUp, kForward);
    EXPECT_LT(glm::distance(fit.sphere.centre, kShoulder), 0.003);
    EXPECT_NEAR(fit.riseUp, 0.0, 0.003);
    EXPECT_NEAR(fit.riseForward, 0.0, 0.003);
}

TEST(FitShoulderSphere, BeatsThePlainSphereOnARisingGirdle) {
    const auto points = circles(35, 0.02, 0.01, 0.0003, 3);
    const double girdle = glm::distance(fitShoulderSphere(points, kUp, kForward).sphere.centre, kShoulder);
    const double plain = glm::distance(fitSphere(points).centre, kShoulder);
    EXPECT_LT(girdle, 0.004);
    EXPECT_GT(plain, 2 * girdle);
}

TEST(FitShoulderSphere, DegenerateInputIsRefused) {
    std::vector<Vec3> same(20, kShoulder);
    EXPECT_THROW(fitShoulderSphere(same, kUp, kForward), InputError);
    std::vector<Vec3> few = {kShoulder, kShoulder + kUp, kShoulder + kForward};
    EXPECT_THROW(fitShoulderSphere(few, kUp, kForward), InputError);
}

}  // namespace
}  // namespace fa
