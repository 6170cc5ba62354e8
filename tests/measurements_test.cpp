// measurements (§3.2): the body's lengths from the T-pose heights and the joint centres,
// against values worked out by hand from the paper's formulas.
#include "measurements.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

// Exact but for the rounding of decimal metres: a nanometre.
constexpr double kExact = 1e-9;

// A 1.75 m adult at the T-pose. The shoulders are at 1.395 m and 1.425 m (mean 1.41 m) and
// (0.36, 0.03, -0.08) apart: d = sqrt(0.1296 + 0.0009 + 0.0064) = 0.37 m.
const TPoseHeights kHeights{1.62, 0.98, 0.09, 0.11};
const Vec3 kLeftShoulder(-0.18, 1.395, 0.04);
const Vec3 kRightShoulder(0.18, 1.425, -0.04);
const Vec3 kNeck(0.0, 1.52, 0.05);

TEST(ComputeMeasurements, PaperFormulasByHand) {
    const Measurements m = computeMeasurements(kHeights, kLeftShoulder, kRightShoulder, kNeck, 0.61, 0.63);
    EXPECT_NEAR(m.legLength, 0.88, kExact) << "L_leg = h(root) - (h(Lfoot) + h(Rfoot)) / 2 = 0.98 - 0.10";
    EXPECT_NEAR(m.torsoLength, 0.43, kExact) << "L_torso = h(C_shoulder) - h(root) = 1.41 - 0.98";
    EXPECT_NEAR(m.neckLength, 0.11, kExact) << "L_neck = h(C_neck) - h(C_shoulder) = 1.52 - 1.41";
    EXPECT_NEAR(m.eyesLength, 0.10, kExact) << "L_eyes = h(HMD) - h(C_neck) = 1.62 - 1.52";
    EXPECT_NEAR(m.shoulderWidth, 0.37, kExact) << "d = |C_Lshoulder - C_Rshoulder|";
    // The heights and arm lengths are carried through as measured.
    EXPECT_EQ(m.eyeHeight, 1.62);
    EXPECT_EQ(m.rootHeight, 0.98);
    EXPECT_EQ(m.leftFootHeight, 0.09);
    EXPECT_EQ(m.rightFootHeight, 0.11);
    EXPECT_EQ(m.armLengthLeft, 0.61);
    EXPECT_EQ(m.armLengthRight, 0.63);
}

// The lengths chain from the feet to the eyes: leg + torso + neck + eyes is the eye height
// above the feet's mean.
TEST(ComputeMeasurements, LengthsAddUpToEyeHeightAboveTheFeet) {
    const Measurements m = computeMeasurements(kHeights, kLeftShoulder, kRightShoulder, kNeck, 0.61, 0.63);
    EXPECT_NEAR(m.legLength + m.torsoLength + m.neckLength + m.eyesLength, 1.62 - 0.10, kExact);
}

// A user turned and moved on the stage: heights and distances do not change.
TEST(ComputeMeasurements, TurnedAndMovedUserGivesTheSameMeasurements) {
    const Measurements reference = computeMeasurements(kHeights, kLeftShoulder, kRightShoulder, kNeck, 0.61, 0.63);
    for (double yawDeg : {30.0, 90.0, 180.0, -135.0}) {
        SCOPED_TRACE("yaw " + std::to_string(yawDeg));
        const Quat turn = glm::angleAxis(yawDeg * kRadians, Vec3(0, 1, 0));
        const Vec3 moved(2.5, 0.0, -1.7);
        const Measurements m = computeMeasurements(kHeights, moved + turn * kLeftShoulder,
                                                   moved + turn * kRightShoulder, moved + turn * kNeck, 0.61, 0.63);
        EXPECT_NEAR(m.legLength, reference.legLength, kExact);
        EXPECT_NEAR(m.torsoLength, reference.torsoLength, kExact);
        EXPECT_NEAR(m.neckLength, reference.neckLength, kExact);
        EXPECT_NEAR(m.eyesLength, reference.eyesLength, kExact);
        EXPECT_NEAR(m.shoulderWidth, reference.shoulderWidth, kExact);
    }
}

// A child: every length scales with the body, nothing is clamped to adult values.
TEST(ComputeMeasurements, ChildBodyScales) {
    const double s = 1.2 / 1.75;
    const TPoseHeights child{1.62 * s, 0.98 * s, 0.09 * s, 0.11 * s};
    const Measurements m = computeMeasurements(child, s * kLeftShoulder, s * kRightShoulder, s * kNeck, 0.61 * s,
                                               0.63 * s);
    EXPECT_NEAR(m.legLength, 0.88 * s, kExact);
    EXPECT_NEAR(m.torsoLength, 0.43 * s, kExact);
    EXPECT_NEAR(m.neckLength, 0.11 * s, kExact);
    EXPECT_NEAR(m.eyesLength, 0.10 * s, kExact);
    EXPECT_NEAR(m.shoulderWidth, 0.37 * s, kExact);
}

// The standard simulated body: neck pivot 11 cm below and 9 cm behind the eyes at 1.62 m.
TEST(DefaultNeckCentre, StandardBodyFacingMinusZ) {
    const Vec3 neck = defaultNeckCentre(Pose{Vec3(1.0, 1.62, 2.0), Quat(1, 0, 0, 0)});
    EXPECT_NEAR(neck.x, 1.0, kExact);
    EXPECT_NEAR(neck.y, 1.51, kExact);
    EXPECT_NEAR(neck.z, 2.09, kExact) << "behind a user facing -Z is +Z";
}

TEST(DefaultNeckCentre, ScalesWithEyeHeightAndFollowsHeadingOnly) {
    // Facing +X (yaw -90 degrees), eyes at 1.215 m (a 0.75 scale), head pitched 30 degrees down.
    const Quat facing = glm::angleAxis(-90 * kRadians, Vec3(0, 1, 0)) * glm::angleAxis(-30 * kRadians, Vec3(1, 0, 0));
    const Vec3 neck = defaultNeckCentre(Pose{Vec3(0.5, 1.215, -0.5), facing});
    EXPECT_NEAR(neck.x, 0.5 - 0.75 * 0.09, kExact) << "behind a user facing +X is -X";
    EXPECT_NEAR(neck.y, 1.215 - 0.75 * 0.11, kExact);
    EXPECT_NEAR(neck.z, -0.5, kExact);
}

TEST(DefaultHeadCentre, NineCentimetresBehindScaledByEyeHeight) {
    const Vec3 standard = defaultHeadCentre(1.62);
    EXPECT_NEAR(standard.x, 0.0, kExact);
    EXPECT_NEAR(standard.y, 0.0, kExact);
    EXPECT_NEAR(standard.z, 0.09, kExact);
    EXPECT_NEAR(defaultHeadCentre(1.215).z, 0.0675, kExact);
}

}  // namespace
}  // namespace fa
