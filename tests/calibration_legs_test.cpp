// The leg swings (2c) and the neck's fallback on people of the second family (engine/cohort/):
// swings of ordinary size find both hips; a leg that never swings gets its hip mirrored from
// the other, said; a walk is no leg swing; head rotations too small to converge still inform
// the neck, with the default as a prior.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "calibration_flow.h"
#include "cohort.h"
#include "error.h"
#include "plausibility.h"
#include "sphere_fit.h"

namespace fa {
namespace {

using ::testing::HasSubstr;

std::string calibrated(const Recording& r, Profile& out_profile) {
    std::string log;
    out_profile = calibrateRecording(r, {}, [&](const std::string& l) { log += l + "\n"; });
    return log;
}

// Issue 17's "ordinary size": 3 s a leg, forward and back through more than the spec's 40
// degrees (session-flow.md), and only 10 degrees out to the side.
cohort::Style ordinarySwings() {
    cohort::Style s = *cohort::findStyle("report");
    s.name = "ordinary-swings";
    s.legSeconds = 3;
    s.legForwardDeg = 25;
    s.legBackDeg = 25;
    s.legSideDeg = 10;
    s.legCircles = false;
    return s;
}

// Twenty people: every one ends 2c with both hips, near the truth, and most with both fitted.
// A leg that begins to swing while 2b still waits (head rotations too small to converge) loses
// its first swings to 2b, and some of those first legs never converge; the other hip is then
// mirrored (below). Measured: 16 of 20 with both fitted in the GCC build, 13 of 20 under clang
// (its arithmetic ends 2b a frame apart on some of them).
TEST(CalibrationLegs, OrdinarySwingsFindBothHips) {
    int bothFitted = 0;
    for (std::uint64_t seed = 7001; seed < 7021; ++seed) {
        const cohort::Take take = cohort::record(cohort::drawPerson(seed), ordinarySwings(), seed);
        Profile p;
        const std::string log = calibrated(take.recording, p);
        ASSERT_TRUE(p.hips) << "seed " << seed << "\n" << log;
        const bool left = log.find("left hip after") != std::string::npos;
        const bool right = log.find("right hip after") != std::string::npos;
        EXPECT_TRUE(left || right) << "seed " << seed;
        bothFitted += left && right;
        EXPECT_LT(glm::distance(p.hips->leftInRoot, take.truth.hipInRoot[0]), left ? 0.015 : 0.025) << "seed " << seed;
        EXPECT_LT(glm::distance(p.hips->rightInRoot, take.truth.hipInRoot[1]), right ? 0.015 : 0.025) << "seed " << seed;
    }
    EXPECT_GE(bothFitted, 12) << "of 20 people with both hips fitted";
}

// Swings of 20 degrees forward and 20 back, easing in and out, sweep 36-38 degrees: under
// session-flow.md's 40, which the paper's rule keeps. The fitted rule asks for no sweep angle
// (its fit says when the centre is known): five of six people get hips, every fitted one
// within 1.5 cm (a leg whose fit is not known mirrored from the other, as above). The sixth
// swung one leg with nothing to the side: an arc, which lies on a whole line of spheres.
// Measured: 5 of 6 with hips, 6 of 12 fitted (the paper's 40 degrees in the fitted rule: fewer of both).
TEST(CalibrationLegs, SwingsUnder40DegreesFindTheHipsWithTheFittedRule) {
    cohort::Style s = ordinarySwings();
    s.legForwardDeg = 20;
    s.legBackDeg = 20;
    int fitted = 0, withHips = 0;
    for (std::uint64_t seed = 7101; seed < 7107; ++seed) {
        const cohort::Take take = cohort::record(cohort::drawPerson(seed), s, seed);
        Profile p;
        const std::string log = calibrated(take.recording, p);
        if (!p.hips) continue;
        ++withHips;
        const bool left = log.find("left hip after") != std::string::npos;
        const bool right = log.find("right hip after") != std::string::npos;
        fitted += left + right;
        EXPECT_LT(glm::distance(p.hips->leftInRoot, take.truth.hipInRoot[0]), left ? 0.015 : 0.025) << "seed " << seed;
        EXPECT_LT(glm::distance(p.hips->rightInRoot, take.truth.hipInRoot[1]), right ? 0.015 : 0.025) << "seed " << seed;
    }
    EXPECT_GE(withHips, 5) << "of 6 people";
    EXPECT_GE(fitted, 6) << "of 12 hips fitted";
}

// The right foot held where it stood from the start of its swing on: the right never swings,
// the left hip is fitted and the right one is its mirror image, said in 2c's lines.
TEST(CalibrationLegs, ALegThatNeverSwingsGetsTheOtherHipMirroredAndSaid) {
    const std::uint64_t seed = 7004;
    cohort::Take take = cohort::record(cohort::drawPerson(seed), ordinarySwings(), seed);
    double rightSwingStart = -1, rightSwingEnd = -1;
    for (const cohort::Phase& ph : take.phases)
        if (ph.name.find("right") != std::string::npos && ph.name.find("leg") != std::string::npos)
            rightSwingStart = ph.start, rightSwingEnd = ph.end;
    ASSERT_GT(rightSwingStart, 0) << "the script names its right leg swing";
    const std::string& rightFoot = take.truth.roles[index(BodyPart::RightFoot)];
    int device = -1;
    for (size_t d = 0; d < take.recording.devices.size(); ++d)
        if (take.recording.devices[d].id == rightFoot) device = static_cast<int>(d);
    ASSERT_GE(device, 0);
    std::optional<Pose> held;
    for (Frame& f : take.recording.frames)
        for (DeviceSample& s : f.samples) {
            if (s.device != device) continue;
            if (f.time < rightSwingStart) held = s.pose;
            else if (f.time < rightSwingEnd && held) s.pose = *held;
        }
    Profile p;
    const std::string log = calibrated(take.recording, p);
    ASSERT_TRUE(p.hips) << log;
    EXPECT_THAT(log, HasSubstr("with one hip joint converged"));
    EXPECT_THAT(log, HasSubstr("the right hip is the left one mirrored across the body's middle"));
    EXPECT_FALSE(p.fit[static_cast<int>(FitName::RightHip)]) << "no fit is claimed for the mirrored hip";
    EXPECT_LT(glm::distance(p.hips->leftInRoot, take.truth.hipInRoot[0]), 0.015);
    EXPECT_LT(glm::distance(p.hips->rightInRoot, take.truth.hipInRoot[1]), 0.02);
}

// A small cap fixes the centre across the limb, not along it: the prior decides along the
// axis and hardly moves the centre across it; on a full sphere the prior hardly matters.
TEST(FitSphereNear, ThePriorDecidesOnlyWhatThePointsLeaveOpen) {
    const Vec3 centre(0.2, 1.5, -0.3);
    const double radius = 0.13;
    auto pointsOnCap = [&](double capDeg) {
        std::vector<Vec3> points;
        for (int i = 0; i < 12; ++i)
            for (int j = 1; j <= 5; ++j) {
                const double a = glm::radians(capDeg) * j / 5.0, b = 2 * 3.14159265358979 * i / 12;
                // The cap around +z, with a millimetre's deterministic wobble.
                const double wobble = 0.001 * std::sin(7.0 * i + 3.0 * j);
                points.push_back(centre + (radius + wobble) * Vec3(std::sin(a) * std::cos(b), std::sin(a) * std::sin(b),
                                                                  std::cos(a)));
            }
        return points;
    };
    const Vec3 prior = centre + Vec3(0.03, 0.0, 0.03);  // 3 cm off across (x) and along (z)
    const SphereFit small = fitSphereNear(pointsOnCap(12), prior, 0.02);
    EXPECT_LT(std::abs(small.centre.x - centre.x), 0.003) << "across the cap the points decide";
    EXPECT_GT(std::abs(small.centre.z - centre.z), 0.005) << "along the axis the prior has its say";
    const SphereFit full = fitSphereNear(pointsOnCap(80), prior, 0.02);
    EXPECT_LT(glm::distance(full.centre, centre), 0.002);
    EXPECT_THROW(fitSphereNear(pointsOnCap(12), prior, 0.0), InputError);
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// A recording whose person circles a 20 degree cone and never wider (the fitted rule wants 28)
// and then lowers the arms: 2a ends with the fits as they stand, said, and the profile says
// what each lacked; the shoulders are still within a few centimetres.
TEST(CalibrationArms, SmallCirclesThatStopGiveShouldersMarkedUnfinished) {
    cohort::Style s = *cohort::findStyle("report");
    s.name = "small-cone";
    s.circleStartDeg = s.circleEndDeg = 20;
    s.circleSeconds = 16;
    for (std::uint64_t seed : {7101u, 7102u}) {
        const cohort::Take take = cohort::record(cohort::drawPerson(seed), s, seed);
        Profile p;
        const std::string log = calibrated(take.recording, p);
        EXPECT_THAT(log, HasSubstr("the arms have hung still for 1.0 s, the circles over")) << seed;
        bool unfinished = false;
        for (FitName f : {FitName::LeftShoulder, FitName::RightShoulder}) {
            ASSERT_TRUE(p.fit[static_cast<int>(f)]) << seed;
            unfinished |= p.fit[static_cast<int>(f)]->unfinished.has_value();
        }
        EXPECT_TRUE(unfinished) << seed;
        for (int side = 0; side < 2; ++side)
            EXPECT_LT(glm::distance(side ? p.joints.rightShoulder : p.joints.leftShoulder, take.truth.shoulderCentre[side]),
                      0.02)
                << "seed " << seed << " side " << side;
        bool warned = false;
        for (const PlausibilityWarning& w : checkPlausibility(p))
            warned |= w.measurement.rfind("fit.", 0) == 0 && w.message.find("stopped before") != std::string::npos;
        EXPECT_TRUE(warned) << "the profile's check warns of the unfinished shoulder, seed " << seed;
    }
}

}  // namespace
}  // namespace fa
