// A body's pairs as a body has them (body_symmetry.h): a difference goes to the centre that is
// known least, along the direction it is known least, the limb's end staying.
#include <gtest/gtest.h>

#include <vector>

#include "body_symmetry.h"

namespace fa {
namespace {

const Vec3 kNeck(0.02, 1.50, -0.30);
constexpr double kHalfWidth = 0.19, kArm = 0.60;

// A shoulder whose centre is known to `along` metres along its arm (+X for the right, -X for
// the left) and 1 mm across it, sitting `inward` metres nearer the neck than the true one.
LimbCentre side(double sign, double inward, double along) {
    LimbCentre s;
    s.centre = kNeck + Vec3(sign * (kHalfWidth - inward), -0.05, 0);
    s.limbLength = kArm + inward;  // the wrist where it is
    s.limbDirection = Vec3(sign, 0, 0);
    s.covariance = glm::dmat3(1e-6);
    s.covariance[0][0] = along * along;
    return s;
}

double trueX(double sign) { return kNeck.x + sign * kHalfWidth; }

TEST(ShoulderBalance, SymmetricShouldersStayWhereTheyAre) {
    const ShoulderBalance b = balanceShouldersOnNeck(side(-1, 0, 0.01), side(1, 0, 0.01), kNeck, glm::dmat3(1e-6));
    EXPECT_NEAR(b.offSymmetric, 0.0, 1e-12);
    EXPECT_NEAR(b.moved[0], 0.0, 1e-12);
    EXPECT_NEAR(b.moved[1], 0.0, 1e-12);
}

// The right centre 4 cm inward and known to 2 cm along the arm, the left known to 3 mm: the
// right goes most of the way back out, its arm shorter by as much, and the left hardly moves.
TEST(ShoulderBalance, TheCentreKnownLeastTakesTheDifference) {
    const ShoulderBalance b = balanceShouldersOnNeck(side(-1, 0, 0.003), side(1, 0.04, 0.02), kNeck, glm::dmat3(1e-6));
    EXPECT_NEAR(b.offSymmetric, -0.02, 1e-9);
    EXPECT_LT(std::abs(b.right.centre.x - trueX(1)), 0.012);
    EXPECT_NEAR(b.right.limbLength - kArm, trueX(1) - b.right.centre.x, 1e-9);  // the wrist stays
    EXPECT_LT(std::abs(b.left.centre.x - trueX(-1)), 0.002);
    EXPECT_NEAR(b.right.centre.y, kNeck.y - 0.05, 1e-6);  // moved along the arm only
    EXPECT_NEAR(b.right.centre.z, kNeck.z, 1e-6);
}

// Known as well as each other, the two share the difference.
TEST(ShoulderBalance, EquallyKnownCentresShareTheDifference) {
    const ShoulderBalance b = balanceShouldersOnNeck(side(-1, 0, 0.01), side(1, 0.03, 0.01), kNeck, glm::dmat3(1e-6));
    EXPECT_NEAR(b.moved[0], b.moved[1], 1e-9);
    EXPECT_GT(b.moved[1], 0.008);
}

// Both 2 cm inward is symmetric: nothing here can see it, and nothing moves. A neck known
// poorly across the body moves the centres less.
TEST(ShoulderBalance, AnErrorBothShareIsNotSeenAndAPoorNeckMovesLess) {
    const ShoulderBalance both = balanceShouldersOnNeck(side(-1, 0.02, 0.02), side(1, 0.02, 0.02), kNeck, glm::dmat3(1e-6));
    EXPECT_NEAR(both.moved[0] + both.moved[1], 0.0, 1e-12);
    const ShoulderBalance sure = balanceShouldersOnNeck(side(-1, 0, 0.02), side(1, 0.04, 0.02), kNeck, glm::dmat3(1e-6));
    const ShoulderBalance unsure = balanceShouldersOnNeck(side(-1, 0, 0.02), side(1, 0.04, 0.02), kNeck, glm::dmat3(4e-4));
    EXPECT_LT(unsure.moved[1], 0.5 * sure.moved[1]);
}

TEST(ShoulderBalance, ANeckNotKnownOrCentresOnTopOfEachOtherMoveNothing) {
    // A centre whose fit has no finite error is not taken as exact: nothing moves.
    LimbCentre unknown = side(1, 0.04, 0.02);
    unknown.covariance = glm::dmat3(0.0);
    const ShoulderBalance a = balanceShouldersOnNeck(side(-1, 0, 0.003), unknown, kNeck, glm::dmat3(1e-6));
    EXPECT_EQ(a.moved[0] + a.moved[1], 0.0);
    EXPECT_EQ(a.right.limbLength, unknown.limbLength);
    const ShoulderBalance b = balanceShouldersOnNeck(side(-1, 0, 0.02), side(1, 0.04, 0.02), Vec3(NAN, 0, 0), glm::dmat3(1e-6));
    EXPECT_EQ(b.moved[0] + b.moved[1], 0.0);
    LimbCentre same = side(1, 0, 0.02);
    const ShoulderBalance c = balanceShouldersOnNeck(same, same, kNeck, glm::dmat3(1e-6));
    EXPECT_EQ(c.moved[0] + c.moved[1], 0.0);
}

// Hip joint centres `along` metres uncertain up and down and across, 1 mm fore and aft, the
// legs hanging down; the true hips level and either side of the head at kHead.x.
const Vec3 kHead(0.01, 1.60, -0.25);
constexpr double kHipHalf = 0.08, kLeg = 0.85;

LimbCentre hip(double sign, const Vec3& off, double along) {
    LimbCentre h;
    h.centre = Vec3(kHead.x + sign * kHipHalf, 0.90, kHead.z) + off;
    h.limbLength = kLeg + off.y;  // the foot where it is
    h.limbDirection = Vec3(0, -1, 0);
    h.covariance = glm::dmat3(1e-6);
    h.covariance[0][0] = h.covariance[1][1] = along * along;
    return h;
}

TEST(HipBalance, LevelSymmetricHipsStayWhereTheyAre) {
    const HipBalance b = balanceHips(hip(-1, Vec3(0.0), 0.01), hip(1, Vec3(0.0), 0.01), kHead);
    EXPECT_NEAR(b.offLevel, 0.0, 1e-12);
    EXPECT_NEAR(b.offSymmetric, 0.0, 1e-12);
    EXPECT_NEAR(b.moved[0] + b.moved[1], 0.0, 1e-12);
}

// The left hip 2 cm high and known to 1.5 cm, the right to 3 mm: the left comes most of the way
// down, its leg shorter by as much; the right hardly moves.
TEST(HipBalance, AHipKnownLeastComesToTheOthersHeight) {
    const HipBalance b = balanceHips(hip(-1, Vec3(0, 0.02, 0), 0.015), hip(1, Vec3(0.0), 0.003), kHead);
    EXPECT_NEAR(b.offLevel, 0.02, 1e-9);
    EXPECT_LT(std::abs(b.left.centre.y - 0.90), 0.008);
    EXPECT_NEAR(b.left.limbLength - kLeg, b.left.centre.y - 0.90, 1e-9);  // the foot stays
    EXPECT_LT(std::abs(b.right.centre.y - 0.90), 0.002);
}

// Both 2 cm to the right of the head: across, the pair comes back about the head; a centre with
// no finite error moves nothing.
TEST(HipBalance, HipsOffTheHeadComeBackAcrossAndAnUnknownFitMovesNothing) {
    const HipBalance b = balanceHips(hip(-1, Vec3(0.02, 0, 0), 0.01), hip(1, Vec3(0.02, 0, 0), 0.01), kHead);
    EXPECT_NEAR(b.offSymmetric, 0.02, 1e-9);
    // Each by its share of the 4 cm the two are off: their variance against the head's, four times.
    const double each = 0.04 * 1e-4 / (2e-4 + 4.0 * kHipsAboutHead * kHipsAboutHead);
    EXPECT_NEAR(b.moved[0], each, 1e-9);
    EXPECT_NEAR(b.right.centre.x, kHead.x + kHipHalf + 0.02 - each, 1e-9);
    LimbCentre unknown = hip(1, Vec3(0, 0.02, 0), 0.01);
    unknown.covariance = glm::dmat3(INFINITY);
    const HipBalance c = balanceHips(hip(-1, Vec3(0.0), 0.01), unknown, kHead);
    EXPECT_EQ(c.moved[0] + c.moved[1], 0.0);
}

// Both constraints at once, with a left hip whose error couples up and across (correlation
// 0.9): the result is the weighted least-squares optimum of the two together, where the
// gradient of sum (Δᵀ C⁻¹ Δ) + sum (r_k² / e_k) vanishes for each hip; one constraint after
// the other leaves it off (the second moves the first's direction again).
TEST(HipBalance, BothConstraintsAreMetTogetherWhereAnErrorCouplesThem) {
    LimbCentre left = hip(-1, Vec3(0.02, 0.02, 0), 0.05);
    left.covariance[0][1] = left.covariance[1][0] = 0.9 * 0.05 * 0.05;
    const LimbCentre right = hip(1, Vec3(0.0), 0.003);
    const HipBalance b = balanceHips(left, right, kHead);
    ASSERT_TRUE(b.applied);
    const Vec3 up(0, 1, 0), across(1, 0, 0);
    const double level = b.left.centre.y - b.right.centre.y;                              // r1, target 0
    const double middle = b.left.centre.x + b.right.centre.x - 2.0 * kHead.x;            // r2, target 0
    const double e1 = kPelvisLevel * kPelvisLevel, e2 = 4.0 * kHipsAboutHead * kHipsAboutHead;
    const Vec3 gradLeft = glm::inverse(left.covariance) * (b.left.centre - left.centre) + up * (level / e1) +
                          across * (middle / e2);
    const Vec3 gradRight = glm::inverse(right.covariance) * (b.right.centre - right.centre) - up * (level / e1) +
                           across * (middle / e2);
    EXPECT_LT(glm::length(gradLeft), 1e-6 * glm::length(up * (level / e1)) + 1e-6);
    EXPECT_LT(glm::length(gradRight), 1e-6 * glm::length(up * (level / e1)) + 1e-6);
    EXPECT_LT(std::abs(level), 0.005);   // from 2 cm
    EXPECT_LT(std::abs(middle), 0.005);  // from 2 cm
}

// A hip fitted in the root tracker's frame, the tracker turned 90 degrees about +Y: its centre,
// the direction of its leg and the axes its covariance is long on turn with the tracker.
TEST(HipBalance, AFitInTheTrackersFrameIsTurnedIntoTheStages) {
    SphereFit f;
    f.centre = Vec3(0.1, 0.2, 0.0);
    f.centreCovariance = glm::dmat3(0.0);
    f.centreCovariance[0][0] = 4e-6;  // long on the tracker's x
    f.centreCovariance[1][1] = 1e-6;
    f.centreCovariance[2][2] = 9e-6;  // longest on its z
    f.centreStdError = 0.003;
    f.centreUncertainty = 0.003;
    const Pose root{Vec3(1.0, 1.0, 2.0), glm::angleAxis(0.5 * 3.14159265358979323846, Vec3(0, 1, 0))};
    const std::vector<Vec3> points = {Vec3(0.1, -0.6, 0.0), Vec3(0.1, -0.6, 0.2)};  // below and toward +z
    const LimbCentre c = limbCentreIn(root, f, points, 0.8);
    // +90 degrees about +Y takes x to -z and z to x.
    EXPECT_NEAR(glm::distance(c.centre, Vec3(1.0, 1.2, 2.0 - 0.1)), 0.0, 1e-12);
    EXPECT_NEAR(c.covariance[0][0], 9e-6, 1e-15);
    EXPECT_NEAR(c.covariance[2][2], 4e-6, 1e-15);
    EXPECT_NEAR(c.covariance[1][1], 1e-6, 1e-15);
    EXPECT_NEAR(glm::distance(c.limbDirection, glm::normalize(Vec3(0.1, -0.8, 0.0))), 0.0, 1e-12);
    EXPECT_EQ(c.limbLength, 0.8);
}

// The correlated covariance is the covariance grown by (uncertainty / standard error)^2; a fit
// with no finite error gives none (and so no weight to move it by).
TEST(ShoulderBalance, CorrelatedCovarianceScalesByTheResidualsCorrelation) {
    SphereFit f;
    f.centreCovariance = glm::dmat3(4e-6);
    f.centreStdError = 0.002;
    f.centreUncertainty = 0.006;
    EXPECT_NEAR(correlatedCovariance(f)[0][0], 36e-6, 1e-12);
    f.centreStdError = INFINITY;
    EXPECT_EQ(correlatedCovariance(f)[0][0], 0.0);
}

}  // namespace
}  // namespace fa
