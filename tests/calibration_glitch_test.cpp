// Tracking jumps in a calibration (jump_filter.h, outlier_rule.h): a controller leaping 27 cm
// for two samples, as a Lighthouse reflection does, is left out and said in its step's line,
// and the profile is the one the clean recording gives, within 2 mm; a jump at a trigger press
// is caught and said; the paper's rule takes every sample, as published.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/recording_edits.h"
#include "calibration_flow.h"
#include "error.h"
#include "recording_io.h"
#include "simulation.h"

namespace fa {
namespace {

using ::testing::HasSubstr;
using bench::deviceWithId;
using bench::withJump;

int deviceOf(const Simulation& sim, BodyPart part) {
    for (size_t d = 0; d < sim.recording.devices.size(); ++d)
        if (sim.recording.devices[d].id == sim.calibration.roles[index(part)]) return static_cast<int>(d);
    return -1;
}

double largestJointChange(const Profile& a, const Profile& b) {
    double worst = std::max(glm::distance(a.joints.leftShoulder, b.joints.leftShoulder),
                            glm::distance(a.joints.rightShoulder, b.joints.rightShoulder));
    worst = std::max(worst, glm::distance(a.joints.neck, b.joints.neck));
    if (a.hips && b.hips)
        worst = std::max({worst, glm::distance(a.hips->leftInRoot, b.hips->leftInRoot),
                          glm::distance(a.hips->rightInRoot, b.hips->rightInRoot)});
    return worst;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& l : lines) all += l + "\n";
    return all;
}

TEST(CalibrationGlitch, AControllerJumpDuringTheArmCirclesIsLeftOutAndSaid) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 3);
    const int right = deviceOf(sim, BodyPart::RightHand);
    const double during = sim.calibration.tposeTime + 3.0;
    const Recording glitched = withJump(sim.recording, right, during, 2, Vec3(0.17, 0.2, -0.06));
    std::vector<std::string> log;
    const Profile clean = calibrateRecording(sim.recording, {});
    const Profile p = calibrateRecording(glitched, {}, [&](const std::string& l) { log.push_back(l); });
    EXPECT_LT(largestJointChange(clean, p), 0.002) << "metres";
    EXPECT_NEAR(p.measurements.armLengthRight, clean.measurements.armLengthRight, 0.002);
    EXPECT_THAT(joined(log), HasSubstr("right shoulder after"));
    EXPECT_THAT(joined(log), HasSubstr("1 tracking jump left out (right_hand 1; up to 2"));
    ASSERT_TRUE(p.fit[static_cast<int>(FitName::RightShoulder)]);
    EXPECT_EQ(p.fit[static_cast<int>(FitName::RightShoulder)]->jumps, 1);
    EXPECT_EQ(p.fit[static_cast<int>(FitName::LeftShoulder)]->jumps, 0);
}

TEST(CalibrationGlitch, AWaistTrackerJumpDuringTheLegSwingsMovesNoHip) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 4);
    const Profile clean = calibrateRecording(sim.recording, {});
    ASSERT_TRUE(clean.hips && clean.fit[static_cast<int>(FitName::LeftHip)]);
    // 50 s: the simulated user swings the left leg from 47 s to 57 s (README, "The simulated user").
    const Recording glitched =
        withJump(sim.recording, deviceOf(sim, BodyPart::Root), 50.0, 3, Vec3(0.0, 0.3, 0.0));
    const Profile p = calibrateRecording(glitched, {});
    ASSERT_TRUE(p.hips);
    EXPECT_LT(largestJointChange(clean, p), 0.002) << "metres";
}

TEST(CalibrationGlitch, AJumpAtTheTPosePressIsCaughtAndSaid) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 5);
    const int right = deviceOf(sim, BodyPart::RightHand);
    const Recording glitched = withJump(sim.recording, right, sim.calibration.tposeTime, 1, Vec3(0.0, 0.0, 0.3));
    std::vector<std::string> log;
    const Profile clean = calibrateRecording(sim.recording, {});
    const Profile p = calibrateRecording(glitched, {}, [&](const std::string& l) { log.push_back(l); });
    EXPECT_EQ(p.roles, sim.calibration.roles);
    EXPECT_THAT(joined(log), HasSubstr("jumped 30 cm at the press (a tracking glitch): its pose from 0.0"));
    ASSERT_TRUE(p.tpose && clean.tpose);
    EXPECT_LT(glm::distance(p.tpose->devices[index(BodyPart::RightHand)].position,
                            clean.tpose->devices[index(BodyPart::RightHand)].position),
              0.02)
        << "the pose from before the jump, the hand held still in the T-pose";
    EXPECT_LT(largestJointChange(clean, p), 0.002) << "metres";
}

TEST(CalibrationGlitch, TheWalkinPressTakesNoJumpedPose) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 6);
    const Profile clean = calibrateRecording(sim.recording, {});
    ASSERT_TRUE(clean.walkin);
    const Recording glitched =
        withJump(sim.recording, deviceOf(sim, BodyPart::LeftFoot), clean.walkin->time, 1, Vec3(0.25, 0.0, 0.0));
    std::vector<std::string> log;
    const Profile p = calibrateRecording(glitched, {}, [&](const std::string& l) { log.push_back(l); });
    ASSERT_TRUE(p.walkin);
    EXPECT_THAT(joined(log), HasSubstr("the left_foot ("));
    EXPECT_LT(glm::distance(p.walkin->devices[index(BodyPart::LeftFoot)].position,
                            clean.walkin->devices[index(BodyPart::LeftFoot)].position),
              0.01);
}

TEST(CalibrationGlitch, ThePapersRuleTakesEverySampleAsPublished) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 3);
    const int right = deviceOf(sim, BodyPart::RightHand);
    const Recording glitched = withJump(sim.recording, right, sim.calibration.tposeTime + 3.0, 2, Vec3(0.17, 0.2, -0.06));
    std::vector<std::string> log;
    try {
        const Profile p = calibrateRecording(glitched, {StoppingRule::Paper}, [&](const std::string& l) { log.push_back(l); });
        ASSERT_TRUE(p.fit[static_cast<int>(FitName::RightShoulder)]);
        EXPECT_EQ(p.fit[static_cast<int>(FitName::RightShoulder)]->outliers, 0);
    } catch (const InputError&) {
        // the jump spoilt Algorithm 2 altogether: also as published
    }
    for (const std::string& line : log) {
        if (line.find("2a") != std::string::npos) {
            EXPECT_THAT(line, HasSubstr(" 0 outliers")) << "none rejected";
            EXPECT_THAT(line, ::testing::Not(HasSubstr("left out")));
        }
    }
    EXPECT_THAT(joined(log), HasSubstr("1 tracking jump taken in, as the paper's rule takes every sample (right_hand 1"));
}

// The fixture: a person of the second family (engine/cohort, style tune-scheduled, seed
// 1005011; tests/fixtures/cohort_glitch_truth.txt), a fixed script that does not wait for
// prompts, whose right controller jumps 27 cm for 2 samples at 11.30 s in the arm circles and
// whose left controller jumps 12 cm at the walk-in press. Its truth, from that file:
const Vec3 kFixtureShoulders[2] = {Vec3(-0.7556, 1.4168, 0.7633), Vec3(-0.7831, 1.4181, 1.1522)};

Recording fixture() { return readRecording(std::string(FA_SOURCE_DIR) + "/tests/fixtures/cohort_glitch.csv"); }

// The device's rows from `time` on, `count` of them, each put back midway between the rows
// before and after the run: the recording as it would have been without the jump.
Recording withoutJump(Recording r, int device, double time, int count) {
    std::vector<DeviceSample*> rows;
    for (Frame& f : r.frames)
        for (DeviceSample& s : f.samples)
            if (s.device == device) rows.push_back(&s);
    size_t first = 0;
    for (Frame& f : r.frames)
        for (DeviceSample& s : f.samples)
            if (s.device == device && f.time < time) ++first;
    const Pose before = rows[first - 1]->pose, after = rows[first + count]->pose;
    for (int k = 0; k < count; ++k) {
        const double w = (k + 1.0) / (count + 1.0);
        rows[first + k]->pose.position = glm::mix(before.position, after.position, w);
        rows[first + k]->pose.rotation = glm::slerp(before.rotation, after.rotation, w);
    }
    return r;
}

TEST(CalibrationGlitch, TheSecondFamilysGlitchRecordingCalibratesAsWithoutItsJumps) {
    const Recording glitched = fixture();
    std::vector<std::string> log;
    const Profile p = calibrateRecording(glitched, {}, [&](const std::string& l) { log.push_back(l); });
    EXPECT_THAT(joined(log), HasSubstr("right shoulder after"));
    EXPECT_THAT(joined(log), HasSubstr("1 tracking jump left out (right_hand 1; up to 30 cm)"));
    EXPECT_THAT(joined(log), HasSubstr("the left_hand (LHR-7FBFAA80) jumped 12 cm at the press"));
    for (int side = 0; side < 2; ++side)
        EXPECT_LT(glm::distance(side ? p.joints.rightShoulder : p.joints.leftShoulder, kFixtureShoulders[side]), 0.02)
            << "side " << side;

    Recording clean = withoutJump(glitched, deviceWithId(glitched, "LHR-0FF94882"), 11.30, 2);
    ASSERT_TRUE(p.walkin);
    clean = withoutJump(clean, deviceWithId(glitched, "LHR-7FBFAA80"), p.walkin->time, 1);
    std::vector<std::string> cleanLog;
    const Profile q = calibrateRecording(clean, {}, [&](const std::string& l) { cleanLog.push_back(l); });
    EXPECT_THAT(joined(cleanLog), ::testing::Not(HasSubstr("tracking jump")));
    EXPECT_THAT(joined(cleanLog), ::testing::Not(HasSubstr("at the press (a tracking glitch)")));
    EXPECT_LT(largestJointChange(p, q), 0.002) << "metres";
    ASSERT_TRUE(q.walkin);
    EXPECT_LT(glm::distance(p.walkin->devices[index(BodyPart::LeftHand)].position,
                            q.walkin->devices[index(BodyPart::LeftHand)].position),
              0.005);
}

}  // namespace
}  // namespace fa
