// The hips when the leg swings end before a hip converged (a recording's press, a skip), on
// people of the second family (engine/cohort/): the fit as it stands is taken where its
// uncertainty with the residuals' correlation says it beats the fallback (sphere_capture.h:
// L_leg, or beside a converged hip that one mirrored), said in 2c's line, kept in the profile's
// fit entry as `unfinished` and warned of; a fit known too poorly is not, and the legs keep
// L_leg.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "calibration_flow.h"
#include "cohort.h"
#include "plausibility.h"

namespace fa {
namespace {

using ::testing::HasSubstr;

// Swings of ordinary size: 3 s a leg, 25 degrees forward and back, up to 20 out to the side (each
// person draws how far).
cohort::Style ordinarySwings() {
    cohort::Style s = *cohort::findStyle("report");
    s.name = "ordinary-swings";
    s.legSeconds = 3;
    s.legForwardDeg = s.legBackDeg = 25;
    s.legSideDeg = 20;
    s.legCircles = false;
    return s;
}

// A stop that asks for the hips' centre to 0.5 mm, which no 3 s of swings gives: 2c ends at the
// recording's walk-in press with neither hip converged, as the second family's noisier and
// shorter styles end it with the ordinary stop.
CalibrationOptions hipsThatNeverConverge() {
    CalibrationOptions o;
    o.hips.maxCentreStdError = 0.0005;
    return o;
}

std::string calibrated(const Recording& r, const CalibrationOptions& o, Profile& out_profile) {
    std::string log;
    out_profile = calibrateRecording(r, o, [&](const std::string& l) { log += l + "\n"; });
    return log;
}

// Each hip is its fit as it stands where that is known well enough, else the other mirrored, else
// (neither known) L_leg; a fit taken is within the bound the rule trusts and far nearer than
// L_leg's centimetres; most are taken. Without the rule the same recordings have no hips.
TEST(CalibrationHipFallback, SwingsEndedBeforeConvergingGiveTheFitsAsTheyStandNotLLeg) {
    int taken = 0;
    for (std::uint64_t seed = 7201; seed < 7207; ++seed) {
        const cohort::Take take = cohort::record(cohort::drawPerson(seed), ordinarySwings(), seed);
        Profile p;
        const std::string log = calibrated(take.recording, hipsThatNeverConverge(), p);
        EXPECT_THAT(log, HasSubstr("without hip joints converged")) << seed;

        // Without the rule (no fit as it stands is ever taken) the same recording has no hips.
        CalibrationOptions never = hipsThatNeverConverge();
        never.hips.unfinishedMaxUncertainty = 0;
        Profile old;
        calibrated(take.recording, never, old);
        EXPECT_FALSE(old.hips) << seed;

        if (!p.hips) {  // neither fit known well enough: L_leg, and the lines say why
            EXPECT_THAT(log, HasSubstr("is not taken")) << seed;
            continue;
        }
        int here = 0;
        for (int side = 0; side < 2; ++side) {
            const auto& fit = p.fit[static_cast<int>(side ? FitName::RightHip : FitName::LeftHip)];
            const double error = glm::distance(side ? p.hips->rightInRoot : p.hips->leftInRoot, take.truth.hipInRoot[side]);
            if (!fit) {  // mirrored from the other
                EXPECT_LT(error, 0.025) << "seed " << seed << " side " << side;
                continue;
            }
            ++here;
            ASSERT_TRUE(fit->unfinished && fit->centreUncertainty) << "seed " << seed << " side " << side;
            EXPECT_LT(error, kHipErrorPerUncertainty * *fit->centreUncertainty) << "seed " << seed << " side " << side;
            EXPECT_LT(error, 0.015) << "seed " << seed << " side " << side;
            const char* name = side ? "fit.right_hip" : "fit.left_hip";
            bool warned = false;
            for (const PlausibilityWarning& w : checkPlausibility(p)) warned |= w.measurement == name && w.redoStep == "2c";
            EXPECT_TRUE(warned) << "the profile's check warns of the unfinished hip, seed " << seed << " side " << side;
        }
        EXPECT_GE(here, 1) << "seed " << seed << "\n" << log;
        taken += here;
        EXPECT_THAT(log, HasSubstr("did not converge")) << seed;
        EXPECT_THAT(log, HasSubstr("is taken: centre within")) << seed;
    }
    std::printf("[ hips    ] %d of 12 taken from their fits as they stood\n", taken);
    EXPECT_GE(taken, 8) << "of 12 hips";
}

// Swings straight forward and back, nothing to the side, cut short: an arc, which lies on a
// whole line of spheres, so the fit is known only to centimetres along it and L_leg stays.
TEST(CalibrationHipFallback, AFitKnownTooPoorlyLeavesLLegAndSaysWhy) {
    cohort::Style s = ordinarySwings();
    s.legSideDeg = 0;
    for (std::uint64_t seed : {7211u, 7212u}) {
        const cohort::Take take = cohort::record(cohort::drawPerson(seed), s, seed);
        Profile p;
        const std::string log = calibrated(take.recording, hipsThatNeverConverge(), p);
        EXPECT_FALSE(p.hips) << "seed " << seed << "\n" << log;
        EXPECT_FALSE(p.fit[static_cast<int>(FitName::LeftHip)]) << "no fit is claimed for a hip not taken";
        EXPECT_THAT(log, HasSubstr("and no fit of it had the points, the cap and the RMS the rule needs: legs use L_leg"))
            << seed;
    }
}

}  // namespace
}  // namespace fa
