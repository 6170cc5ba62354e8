// The warnings a session shows when a measurement is implausible, each naming the step to redo.
#include <gtest/gtest.h>

#include "calibration_flow.h"
#include "plausibility.h"
#include "simulation.h"

namespace fa {
namespace {

Profile plausibleAdult() {
    Profile p;
    Measurements& m = p.measurements;
    m.eyeHeight = 1.62;
    m.rootHeight = 1.0;
    m.leftFootHeight = m.rightFootHeight = 0.07;
    m.armLengthLeft = m.armLengthRight = 0.58;
    m.shoulderWidth = 0.37;
    m.neckLength = 0.07;
    m.torsoLength = 0.50;
    p.fit[static_cast<int>(FitName::Neck)] = FitSummary{60, 0.14, 0.002, 3.0, {}, {}, {}, {}, {}, {}};
    return p;
}

bool warnsAbout(const Profile& p, const std::string& field, const std::string& step) {
    for (const PlausibilityWarning& w : checkPlausibility(p))
        if (w.measurement == field && w.repeatStep == step && !w.message.empty()) return true;
    return false;
}

TEST(Plausibility, ASimulatedCalibrationHasNoWarnings) {
    for (std::uint64_t seed : {1, 2, 3}) {
        const Profile p = calibrateRecording(simulate(SimScript::Calibration, SimulatedBody{}, seed).recording, {});
        for (const PlausibilityWarning& w : checkPlausibility(p)) ADD_FAILURE() << seed << ": " << w.message;
    }
    EXPECT_TRUE(checkPlausibility(plausibleAdult()).empty());
}

TEST(Plausibility, EachImplausibleMeasurementNamesItsStep) {
    Profile p = plausibleAdult();
    p.measurements.armLengthLeft = 1.9;  // longer than the user is tall
    EXPECT_TRUE(warnsAbout(p, "measurements.arm_length_left", "2a, arm circles"));
    p = plausibleAdult();
    p.measurements.shoulderWidth = 1.3;  // wider than both arms
    EXPECT_TRUE(warnsAbout(p, "measurements.shoulder_width", "2a, arm circles"));
    p = plausibleAdult();
    p.measurements.armLengthRight = 0.45;  // arms 13 cm apart
    EXPECT_TRUE(warnsAbout(p, "measurements.arm_length_left", "2a, arm circles"));
    p = plausibleAdult();
    p.fit[static_cast<int>(FitName::Neck)]->radius = 0.9;  // a head that did not turn
    EXPECT_TRUE(warnsAbout(p, "fit.neck", "2b, head rotations"));
    p = plausibleAdult();
    p.fit[static_cast<int>(FitName::Neck)].reset();  // skipped: defaults, said so
    EXPECT_TRUE(warnsAbout(p, "fit.neck", "2b, head rotations"));
    p = plausibleAdult();
    p.measurements.eyeHeight = 0.5;
    EXPECT_TRUE(warnsAbout(p, "measurements.eye_height", "1, T-pose"));
    p = plausibleAdult();
    p.hips = HipsInRoot{{}, {}, 0.80, 0.90};
    EXPECT_TRUE(warnsAbout(p, "hips", "2c, leg swings"));
}

TEST(Plausibility, AFloorSetWrongShowsInTheFootTrackers) {
    // Every height moves with the floor: the runtime's floor 10 cm too high puts the foot
    // trackers 10 cm lower, below the ground they stand on.
    Profile p = plausibleAdult();
    for (double* h : {&p.measurements.eyeHeight, &p.measurements.rootHeight, &p.measurements.leftFootHeight,
                      &p.measurements.rightFootHeight})
        *h -= 0.10;
    EXPECT_TRUE(warnsAbout(p, "measurements.left_foot_height", "1, T-pose"));
    EXPECT_EQ(checkPlausibility(p).size(), 1u);  // the feet agree with each other: one warning
    p = plausibleAdult();
    p.measurements.leftFootHeight += 0.30;  // floor 30 cm too low, seen at the higher foot
    p.measurements.rightFootHeight += 0.30;
    EXPECT_TRUE(warnsAbout(p, "measurements.left_foot_height", "1, T-pose"));
    p = plausibleAdult();
    p.measurements.rightFootHeight = 0.16;  // a foot lifted during the T-pose
    EXPECT_TRUE(warnsAbout(p, "measurements.right_foot_height", "1, T-pose"));
    p = plausibleAdult();
    p.measurements.leftFootHeight = 0.04;  // 3 cm apart, both on the ground: nothing to say
    p.measurements.rightFootHeight = 0.07;
    EXPECT_TRUE(checkPlausibility(p).empty());
}

}  // namespace
TEST(Plausibility, TheWarningNamesTheExactCommandThatRepeatsItsStep) {
    Profile p = plausibleAdult();
    p.measurements.armLengthLeft = 1.9;
    const std::vector<PlausibilityWarning> warnings = checkPlausibility(p);
    ASSERT_FALSE(warnings.empty());  // too long, and the two arms differ: both step 2a's
    for (const PlausibilityWarning& w : warnings) EXPECT_EQ(w.redoStep, "2a") << w.message;
    EXPECT_EQ(warningLine(warnings[0], "out/profile.json").substr(warningLine(warnings[0], "out/profile.json").find("; repeat")),
              "; repeat step 2a, arm circles: fitted-avatars session --profile out/profile.json --redo 2a");
    // A path with a blank is quoted, so the command pastes as it is.
    EXPECT_NE(warningLine(warnings[0], "my runs/p.json").find("--profile 'my runs/p.json' --redo 2a"), std::string::npos);
    p = plausibleAdult();
    p.measurements.eyeHeight = 3.0;
    bool tpose = false;
    for (const PlausibilityWarning& w : checkPlausibility(p)) tpose |= w.redoStep == "1" && w.repeatStep == "1, T-pose";
    EXPECT_TRUE(tpose);
}

}  // namespace fa
