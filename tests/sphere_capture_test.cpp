// sphere_capture (Algorithm 2): which points are accepted, when each stopping rule finishes,
// and what the user is told while it has not.
#include "sphere_capture.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

// An orthonormal frame (u, v, axis) about an axis.
struct AxisFrame {
    Vec3 axis, u, v;
    explicit AxisFrame(const Vec3& a) : axis(glm::normalize(a)) {
        const Vec3 helper = std::abs(axis.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
        u = glm::normalize(glm::cross(axis, helper));
        v = glm::cross(axis, u);
    }
    // The direction `polarDeg` from the axis at azimuth `azimuthDeg`.
    Vec3 direction(double polarDeg, double azimuthDeg) const {
        const double t = polarDeg * kRadians, p = azimuthDeg * kRadians;
        return std::cos(t) * axis + std::sin(t) * (std::cos(p) * u + std::sin(p) * v);
    }
};

// Points uniform over the area of the cap of half-angle `halfAngleDeg` (180: the sphere).
std::vector<Vec3> randomCap(Rng& rng, const Vec3& centre, double radius, const Vec3& axis, double halfAngleDeg,
                            int count) {
    const AxisFrame frame(axis);
    const double lowestCos = std::cos(halfAngleDeg * kRadians);
    std::vector<Vec3> out;
    for (int i = 0; i < count; ++i) {
        const double c = rng.uniform(lowestCos, 1.0);
        out.push_back(centre + radius * frame.direction(std::acos(c) / kRadians, rng.uniform(0, 360)));
    }
    return out;
}

struct CaptureRun {
    int offered = 0;
    int convergedAtOffer = -1;  // which offer returned true
    double minProgress = 1, maxProgress = 0;
};

// Offers every point, 1/90 s apart, and checks progress() on the way.
CaptureRun offerAll(SphereCapture& capture, const std::vector<Vec3>& points) {
    CaptureRun run;
    for (const Vec3& p : points) {
        const bool done = capture.offer(p, run.offered / 90.0);
        if (done && run.convergedAtOffer < 0) run.convergedAtOffer = run.offered;
        ++run.offered;
        run.minProgress = std::min(run.minProgress, capture.progress());
        run.maxProgress = std::max(run.maxProgress, capture.progress());
        if (!capture.converged()) {
            EXPECT_LT(capture.progress(), 1.0) << "not converged yet";
        }
    }
    EXPECT_GE(run.minProgress, 0.0);
    EXPECT_LE(run.maxProgress, 1.0);
    return run;
}

const Vec3 kShoulder(0.18, 1.43, -0.02);

TEST(SphereCapture, PointCloserThanDToACapturedOneIsIgnored) {
    SphereCapture capture(shoulderCaptureParams(), StoppingRule::Paper);
    const double d = capture.params().d;
    EXPECT_TRUE(!capture.offer(kShoulder + Vec3(0.6, 0, 0), 0.0));
    EXPECT_EQ(capture.points(), 1);
    EXPECT_FALSE(capture.offer(kShoulder + Vec3(0.6, 0.99 * d, 0), 0.1)) << "0.99 d from the first";
    EXPECT_EQ(capture.points(), 1);
    EXPECT_FALSE(capture.offer(kShoulder + Vec3(0.6, 0, 0), 0.2)) << "the same point again";
    EXPECT_EQ(capture.points(), 1);
    capture.offer(kShoulder + Vec3(0.6, 1.01 * d, 0), 0.3);
    EXPECT_EQ(capture.points(), 2) << "1.01 d from the first";
    // Close to the second, far from the first: still too close.
    EXPECT_FALSE(capture.offer(kShoulder + Vec3(0.6, 1.5 * d, 0), 0.4));
    EXPECT_EQ(capture.points(), 2);
    EXPECT_EQ(capture.capturedPoints()[1], kShoulder + Vec3(0.6, 1.01 * d, 0));
}

TEST(SphereCapture, NonFinitePointIsIgnored) {
    SphereCapture capture(shoulderCaptureParams(), StoppingRule::Fitted);
    EXPECT_FALSE(capture.offer(Vec3(NAN, 1, 0), 0.0));
    EXPECT_EQ(capture.points(), 0);
}

// Exact points over the whole sphere: the fit is exact from the fourth point on, so the centre
// never moves and the paper's rule finishes at exactly the n-th point.
TEST(SphereCapture, PaperRuleOnExactPointsConvergesAtTheNthPoint) {
    Rng rng(1);
    const std::vector<Vec3> points = randomCap(rng, kShoulder, 0.6, Vec3(1, 0, 0), 180, 400);
    SphereCapture capture(shoulderCaptureParams(), StoppingRule::Paper);
    const int n = capture.params().n;
    const CaptureRun run = offerAll(capture, points);
    ASSERT_TRUE(capture.converged());
    EXPECT_EQ(capture.points(), n);
    EXPECT_DOUBLE_EQ(capture.secondsToConverge(), run.convergedAtOffer / 90.0);
    ASSERT_TRUE(capture.fit().has_value());
    EXPECT_LT(glm::distance(capture.fit()->centre, kShoulder), 1e-6) << "metres";
    EXPECT_NEAR(capture.fit()->radius, 0.6, 1e-6) << "metres";
    EXPECT_EQ(capture.progress(), 1.0);
    EXPECT_EQ(capture.missing(), "");
}

TEST(SphereCapture, PaperRuleWaitsForNPointsAndTellsHowMany) {
    Rng rng(2);
    std::vector<Vec3> points = randomCap(rng, kShoulder, 0.6, Vec3(1, 0, 0), 180, 400);
    SphereCapture capture(shoulderCaptureParams(), StoppingRule::Paper);
    const int n = capture.params().n;
    size_t next = 0;
    while (capture.points() < n - 1) capture.offer(points[next++], 0.0);
    EXPECT_FALSE(capture.converged()) << n - 1 << " points";
    EXPECT_EQ(capture.missing(), "keep going: " + std::to_string(n - 1) + " of " + std::to_string(n) + " points");
    EXPECT_NEAR(capture.progress(), (n - 1.0) / n, 1e-12);
}

// Lines 5-7: after n points, the capture finishes at the first point that moved the centre
// less than tau. With 2 mm of noise each point moves the centre by some tens of micrometres,
// so tau = 10 um rejects several points before one lands close enough.
TEST(SphereCapture, PaperRuleFinishesAtTheFirstPointThatMovedTheCentreLessThanTau) {
    Rng rng(3);
    std::vector<Vec3> points = randomCap(rng, kShoulder, 0.6, Vec3(1, 0, 0), 180, 400);
    for (Vec3& p : points) p += rng.gaussian3(0.002);
    CaptureParams params = shoulderCaptureParams();
    params.tau = 1e-5;
    SphereCapture capture(params, StoppingRule::Paper);
    std::optional<SphereFit> before;
    int rejectedForMoving = 0;
    for (const Vec3& p : points) {
        const int count = capture.points();
        const bool done = capture.offer(p, 0.0);
        if (capture.points() == count) continue;  // too close to a captured point
        if (capture.points() < params.n) {
            EXPECT_FALSE(done) << capture.points() << " points";
        } else {
            ASSERT_TRUE(before.has_value() && capture.fit().has_value());
            const double moved = glm::distance(before->centre, capture.fit()->centre);
            EXPECT_EQ(done, moved < params.tau) << "point " << capture.points() << " moved the centre " << moved << " m";
            if (!done) ++rejectedForMoving;
        }
        if (done) break;
        before = capture.fit();
    }
    EXPECT_TRUE(capture.converged());
    EXPECT_GE(rejectedForMoving, 3) << "the case must exercise the tau criterion";
}

// A narrow ring, the arm circling 9 to 11 degrees about its axis (two turns of a helix): the
// fitted rule must not finish and must ask for wider circles. d is lowered to 1 cm so that the
// ring can supply n points at all (at the published 5 cm it holds only about 15).
TEST(SphereCapture, FittedRuleOnANarrowRingDoesNotConvergeAndAsksForWider) {
    const AxisFrame frame(Vec3(1, -0.2, 0.1));
    std::vector<Vec3> points;
    for (int i = 0; i < 4000; ++i) {
        const double turns = 2.0 * i / 4000.0;
        points.push_back(kShoulder + 0.6 * frame.direction(9.0 + 1.0 * turns, 360.0 * turns));
    }
    CaptureParams params = shoulderCaptureParams();
    params.d = 0.01;
    params.fittedD = 0.01;
    SphereCapture capture(params, StoppingRule::Fitted);
    offerAll(capture, points);
    EXPECT_GE(capture.points(), params.n) << "the ring did supply n points";
    EXPECT_GE(capture.turns(), 1.6) << "and went round twice (counted from the first fit)";
    EXPECT_FALSE(capture.converged());
    EXPECT_LT(capture.capDegrees(), params.minCapDeg);
    // A ring of half-angle 10 degrees is an effective cap of about sqrt(2) 10 = 14 degrees.
    EXPECT_NEAR(capture.capDegrees(), 14.1, 1.0);
    EXPECT_THAT(capture.missing(), HasSubstr("wider"));
    EXPECT_LT(capture.progress(), 0.5);

    // The published rule, on the same ring, finishes: the weakness the fitted rule removes.
    SphereCapture paper(params, StoppingRule::Paper);
    offerAll(paper, points);
    EXPECT_TRUE(paper.converged());
}

// The arm swung up and down in one plane with a degree of wobble: a band 2 degrees wide
// along an 160 degree arc. capDegrees() is documented as the cap's narrower direction, which
// here is about 1 degree, so the fitted rule must ask for wider movement.
TEST(SphereCapture, ThinBandAlongALongArcIsANarrowCap) {
    // capOf projects the directions onto the plane tangent to their mean, so the arc's
    // curvature (its radial spread) does not pass for width.
    Rng rng(8);
    std::vector<Vec3> points;
    for (int i = 0; i < 20000; ++i) {
        const double along = rng.uniform(-80, 80) * kRadians, across = rng.uniform(-1, 1) * kRadians;
        points.push_back(kShoulder + 0.6 * Vec3(std::cos(along) * std::cos(across),
                                                std::sin(along) * std::cos(across), std::sin(across)));
    }
    CaptureParams params = shoulderCaptureParams();
    params.d = 0.02;  // so that the band can hold n points
    params.fittedD = 0.02;
    SphereCapture capture(params, StoppingRule::Fitted);
    offerAll(capture, points);
    EXPECT_GE(capture.points(), params.n);
    EXPECT_LT(capture.capDegrees(), 5.0) << "a 2 degree band: effective half-angle about 1.2 degrees";
    EXPECT_FALSE(capture.converged());
    EXPECT_THAT(capture.missing(), HasSubstr("wider"));
}

// A wide cap, 60 degrees about the arm's axis, in random order with 0.3 mm of noise.
// The headset's path for head rotations made of the given moves in turn (yaw: a shake, pitch:
// a nod, roll: a tilt), each 3 s at 0.5 Hz, 20 degrees the first time and 4 more each cycle
// (repeated the same, a path gives few points 8 mm apart), turning about a neck pivot with the
// headset 10 cm above and 9 cm in front of it; the user faces -z.
enum class Move { Shake, Nod, Tilt };
std::vector<Vec3> headPath(const std::vector<Move>& moves, int cycles) {
    const Vec3 pivot(0.1, 1.5, 0.3), offset(0, 0.10, -0.09);
    std::vector<Vec3> out;
    for (int c = 0; c < cycles; ++c)
        for (Move m : moves)
            for (int i = 0; i < 270; ++i) {
                const double a = (20.0 + 4.0 * c) * kRadians * std::sin(2.0 * kPi * 0.5 * i / 90.0);
                const Vec3 axis = m == Move::Shake ? Vec3(0, 1, 0) : m == Move::Nod ? Vec3(1, 0, 0) : Vec3(0, 0, 1);
                // Each cycle the head is held a little differently (a nod a little to one
                // side, a shake a little up), 1.5 degrees a cycle.
                const Vec3 held = m == Move::Nod ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
                const double by = (c - 0.5 * (cycles - 1)) * 1.5 * kRadians;
                out.push_back(pivot + glm::angleAxis(by, held) * (glm::angleAxis(a, axis) * offset));
            }
    return out;
}

// Shaking and tilting both move the headset sideways: the cap stays narrow up and down however
// far the head turns, so the person is asked to nod, not to turn further. One who only nods is
// asked to turn from side to side. Said once half the points are in: a repeated narrow path
// adds few points.
TEST(SphereCapture, HeadRotationsNameTheMovementTheCapLacks) {
    const Vec3 up(0, 1, 0), forward(0, 0, -1);
    SphereCapture shakeAndTilt(neckCaptureParams(), StoppingRule::Fitted);
    shakeAndTilt.useBodyFrame(up, forward);
    offerAll(shakeAndTilt, headPath({Move::Shake, Move::Tilt}, 6));
    EXPECT_FALSE(shakeAndTilt.converged());
    EXPECT_THAT(shakeAndTilt.missing(), HasSubstr("nod the head more: the movement covers"));
    EXPECT_THAT(shakeAndTilt.missing(), HasSubstr("degrees up and down"));

    SphereCapture nodOnly(neckCaptureParams(), StoppingRule::Fitted);
    nodOnly.useBodyFrame(up, forward);
    offerAll(nodOnly, headPath({Move::Nod}, 10));
    EXPECT_FALSE(nodOnly.converged());
    EXPECT_THAT(nodOnly.missing(), HasSubstr("turn the head more from side to side"));

    // With the nods among them the same rotations find the neck.
    SphereCapture all(neckCaptureParams(), StoppingRule::Fitted);
    all.useBodyFrame(up, forward);
    offerAll(all, headPath({Move::Shake, Move::Nod, Move::Tilt}, 6));
    EXPECT_TRUE(all.converged()) << all.missing();
    EXPECT_LT(glm::distance(all.fit()->centre, Vec3(0.1, 1.5, 0.3)), 1e-3);

    // Without the user's frame it cannot say which way, and asks as before.
    SphereCapture noFrame(neckCaptureParams(), StoppingRule::Fitted);
    offerAll(noFrame, headPath({Move::Shake, Move::Tilt}, 6));
    EXPECT_THAT(noFrame.missing(), HasSubstr("turn the head wider"));
}

TEST(SphereCapture, FittedRuleOnAWideCapConvergesWithinFiveMillimetres) {
    Rng rng(4);
    std::vector<Vec3> points = randomCap(rng, kShoulder, 0.6, Vec3(1, -0.2, 0.1), 60, 3000);
    for (Vec3& p : points) p += rng.gaussian3(0.0003);
    SphereCapture capture(shoulderCaptureParams(), StoppingRule::Fitted);
    const CaptureRun run = offerAll(capture, points);
    ASSERT_TRUE(capture.converged());
    EXPECT_GE(capture.points(), capture.params().fittedMinPoints);
    EXPECT_GE(capture.capDegrees(), capture.params().minCapDeg);
    EXPECT_LE(capture.fit()->centreStdError, capture.params().maxCentreStdError);
    EXPECT_LT(glm::distance(capture.fit()->centre, kShoulder), 0.005) << "metres";
    EXPECT_NEAR(capture.fit()->radius, 0.6, 0.005) << "metres";
    EXPECT_DOUBLE_EQ(capture.secondsToConverge(), run.convergedAtOffer / 90.0);
    EXPECT_EQ(capture.progress(), 1.0);
    EXPECT_EQ(capture.missing(), "");
}

// Arm circles on a cone of 40 degrees, a point every degree of azimuth with 0.3 mm of noise:
// after the first circle every test of the fit passes, but the arm has gone round only once, so
// the capture waits and says how often; the point that completes the fourth circle finishes
// it, though by then it falls within d of a captured one.
TEST(SphereCapture, FittedRuleWaitsForItsCirclesAndSaysHowMany) {
    Rng rng(4);
    const AxisFrame frame(Vec3(1, -0.2, 0.1));
    SphereCapture capture(shoulderCaptureParams(), StoppingRule::Fitted);
    ASSERT_EQ(capture.params().minTurns, 4.0);
    bool done = false;
    int degree = 0;
    for (; degree < 6 * 360 && !done; ++degree) {
        const Vec3 p = kShoulder + 0.6 * frame.direction(40.0 + 10.0 * std::sin(degree * kRadians * 3.1), degree) +
                       rng.gaussian3(0.0003);
        done = capture.offer(p, degree / 360.0);
        if (degree == 900) {
            EXPECT_FALSE(capture.converged()) << "two and a half circles";
            EXPECT_GE(capture.capDegrees(), capture.params().minCapDeg) << "the fit itself is ready";
            EXPECT_LE(capture.fit()->centreStdError, capture.params().maxCentreStdError);
            // Counted from the first fit, a few points in: a little under the circles made.
            EXPECT_THAT(capture.missing(), HasSubstr("keep circling: 2."));
            EXPECT_THAT(capture.missing(), HasSubstr(" of 4 circles"));
            EXPECT_NEAR(capture.progress(), capture.turns() / 4.0, 1e-12);
            EXPECT_NEAR(capture.turns(), 2.5, 0.2);
        }
    }
    ASSERT_TRUE(done);
    // Near the fourth circle's last degree: the count starts a few points in, and the noise's
    // back-and-forth adds a little to every step (a few percent over four circles).
    EXPECT_GE(degree, 4 * 360 - 90) << "not before the end of the fourth circle";
    EXPECT_LE(degree, 4 * 360 + 90) << "nor long after it";
    EXPECT_NEAR(capture.turns(), 4.0, 0.01);
    EXPECT_LT(glm::distance(capture.fit()->centre, kShoulder), 0.005) << "metres";
}

TEST(SphereCapture, PointsAfterConvergenceAreIgnored) {
    Rng rng(5);
    const std::vector<Vec3> points = randomCap(rng, kShoulder, 0.6, Vec3(1, 0, 0), 180, 400);
    SphereCapture capture(shoulderCaptureParams(), StoppingRule::Paper);
    offerAll(capture, points);
    ASSERT_TRUE(capture.converged());
    const int captured = capture.points();
    const Vec3 centre = capture.fit()->centre;
    const double seconds = capture.secondsToConverge();
    // Far from every captured point, and off the sphere: it would move the centre.
    EXPECT_FALSE(capture.offer(kShoulder + Vec3(0, 0, 3.0), 100.0));
    EXPECT_EQ(capture.points(), captured);
    EXPECT_EQ(capture.fit()->centre, centre);
    EXPECT_EQ(capture.secondsToConverge(), seconds);
    EXPECT_TRUE(capture.converged());
}

// Leg swings, the paper's rule: the hip's parameters refuse a swing of less than 40 degrees
// (session-flow.md) even when the fit is exact and every other criterion holds; the same leg
// swung 60 degrees finishes.
TEST(SphereCapture, PaperHipParamsNeverConvergeOnASweepUnder40Degrees) {
    const Vec3 hip(0.09, 0.93, 0.1);
    const double leg = 0.88;
    Rng rng(6);
    const std::vector<Vec3> narrow = randomCap(rng, hip, leg, Vec3(0, -1, 0), 18, 4000);  // sweep <= 36 degrees
    SphereCapture capture(hipCaptureParams(), StoppingRule::Paper);
    offerAll(capture, narrow);
    EXPECT_GE(capture.points(), capture.params().n);
    EXPECT_FALSE(capture.converged());
    EXPECT_LT(capture.sweepDegrees(), 36.0 + 1e-6);
    EXPECT_DOUBLE_EQ(capture.requiredSweep(), 40.0);
    EXPECT_THAT(capture.missing(), HasSubstr("swing the leg further"));

    const std::vector<Vec3> wide = randomCap(rng, hip, leg, Vec3(0, -1, 0), 30, 4000);  // sweep up to 60
    SphereCapture control(hipCaptureParams(), StoppingRule::Paper);
    offerAll(control, wide);
    ASSERT_TRUE(control.converged());
    EXPECT_GE(control.sweepDegrees(), 40.0);
    EXPECT_LT(glm::distance(control.fit()->centre, hip), 1e-6) << "metres";
}

// The fitted rule asks no sweep angle of the leg: a swing of 36 degrees with jitter, whose
// centre the fit knows to its 6 mm, converges near the true hip; with the paper's 40 degrees
// put back (fittedMinSweepDeg negative) the same points do not.
TEST(SphereCapture, FittedHipParamsTakeA36DegreeSwingWhoseCentreIsKnown) {
    const Vec3 hip(0.09, 0.93, 0.1);
    const double leg = 0.88;
    Rng rng(6);
    std::vector<Vec3> narrow = randomCap(rng, hip, leg, Vec3(0, -1, 0), 18, 1500);  // sweep <= 36 degrees
    for (Vec3& p : narrow) p += rng.gaussian3(0.0005);
    SphereCapture capture(hipCaptureParams(), StoppingRule::Fitted);
    offerAll(capture, narrow);
    ASSERT_TRUE(capture.converged()) << capture.missing();
    EXPECT_LT(capture.sweepDegrees(), 36.0 + 1);
    EXPECT_LE(capture.fit()->centreStdError, capture.params().maxCentreStdError);
    EXPECT_LT(glm::distance(capture.fit()->centre, hip), 0.01) << "metres";

    CaptureParams asPublished = hipCaptureParams();
    asPublished.fittedMinSweepDeg = -1;
    SphereCapture refused(asPublished, StoppingRule::Fitted);
    offerAll(refused, narrow);
    EXPECT_FALSE(refused.converged());
    EXPECT_THAT(refused.missing(), HasSubstr("swept 3"));
}

TEST(SphereCapture, HipParamsRefuseAFitThatIsNotASphere) {
    // A bent knee: the foot's distance from the hip changes by centimetres along the swing.
    const Vec3 hip(0.09, 0.93, 0.1);
    const AxisFrame frame(Vec3(0, -1, 0));
    Rng rng(7);
    std::vector<Vec3> points;
    for (int i = 0; i < 4000; ++i) {
        const double polar = std::acos(rng.uniform(std::cos(35 * kRadians), 1.0)) / kRadians;
        const double azimuth = rng.uniform(0, 360);
        const double length = 0.88 - 0.06 * std::sin(3 * azimuth * kRadians) * std::sin(2 * polar * kRadians);
        points.push_back(hip + length * frame.direction(polar, azimuth) + rng.gaussian3(0.001));
    }
    SphereCapture capture(hipCaptureParams(), StoppingRule::Fitted);
    offerAll(capture, points);
    EXPECT_FALSE(capture.converged());
    ASSERT_TRUE(capture.fit().has_value());
    EXPECT_GE(capture.fit()->rms, capture.params().maxRms);
    EXPECT_THAT(capture.missing(), HasSubstr("keep the leg straight"));
}

TEST(SphereCapture, ParameterSetsAndRuleNames) {
    EXPECT_STREQ(stoppingRuleName(StoppingRule::Paper), "paper");
    EXPECT_STREQ(stoppingRuleName(StoppingRule::Fitted), "fitted");
    // §3.2.1 and §3.2.2: n, d and tau as published.
    EXPECT_EQ(shoulderCaptureParams().n, 70);
    EXPECT_DOUBLE_EQ(shoulderCaptureParams().d, 0.05);
    EXPECT_DOUBLE_EQ(shoulderCaptureParams().tau, 0.02);
    EXPECT_EQ(neckCaptureParams().n, 60);
    EXPECT_DOUBLE_EQ(neckCaptureParams().d, 0.015);
    EXPECT_DOUBLE_EQ(hipCaptureParams().minSweepDeg, 40.0);
}

TEST(SphereCapture, EmptyCaptureHasNoFitAndZeroProgress) {
    SphereCapture capture(neckCaptureParams(), StoppingRule::Paper);
    EXPECT_FALSE(capture.fit().has_value());
    EXPECT_EQ(capture.progress(), 0.0);
    EXPECT_EQ(capture.sweepDegrees(), 0.0);
    EXPECT_THAT(capture.missing(), HasSubstr("0 of 60 points"));
}

}  // namespace
}  // namespace fa
