// End to end: simulated users, the calibration flow of session-flow.md, and the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "calibration_flow.h"
#include "measurements.h"
#include "calibration_goals.h"
#include "calibration_truth.h"
#include "error.h"
#include "recording_playback.h"
#include "simulated_user.h"
#include "simulation.h"

namespace fa {
namespace {

using namespace testing_support;

void expectCalibrated(const Simulation& sim, const std::string& name, StoppingRule rule = StoppingRule::Fitted) {
    const Profile p = calibrateRecording(sim.recording, {rule});
    expectWithinGoals(compareWithTruth(p, sim.calibration), name, HipGoal::Unchecked);
    EXPECT_TRUE(p.walkin.has_value()) << name;
}

TEST(CalibrationFlow, StandardBodyAnySeed) {
    for (std::uint64_t seed : {1, 2, 3}) expectCalibrated(simulate(SimScript::Calibration, SimulatedBody{}, seed), "seed " + std::to_string(seed));
}

// Users facing +X, -X, +Z, -Z and in between: simulate places each seed at a random yaw;
// these seeds were chosen to cover the four quadrants (checked by the test itself).
TEST(CalibrationFlow, EveryFacingDirection) {
    int quadrants[4] = {0, 0, 0, 0};
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, seed);
        const Profile p = calibrateRecording(sim.recording, {});
        EXPECT_TRUE(compareWithTruth(p, sim.calibration).rolesRight) << "seed " << seed;
        const Vec3 across = sim.calibration.tposeJoints.upperArm[1] - sim.calibration.tposeJoints.upperArm[0];
        const double yaw = std::atan2(-across.z, across.x);  // the user's right in the stage
        quadrants[static_cast<int>(std::floor((yaw + M_PI) / (M_PI / 2))) % 4]++;
    }
    for (int q = 0; q < 4; ++q) EXPECT_GT(quadrants[q], 0) << "no user faced quadrant " << q;
}

TEST(CalibrationFlow, ChildTallAndAsymmetricBodies) {
    expectCalibrated(simulate(SimScript::Calibration, scaledStandardBody(1.12), 4), "1.2 m child");
    expectCalibrated(simulate(SimScript::Calibration, scaledStandardBody(1.95), 5), "2.1 m adult");
    SimulatedBody asymmetric;
    asymmetric.armLengthLeft = 0.55;
    asymmetric.armLengthRight = 0.61;
    const Simulation sim = simulate(SimScript::Calibration, asymmetric, 6);
    expectCalibrated(sim, "asymmetric arms");
    const Profile p = calibrateRecording(sim.recording, {});
    EXPECT_NEAR(p.measurements.armLengthRight - p.measurements.armLengthLeft, 0.06, 0.015);
}

// The published rule runs the same flow; its centres are worse (README, "Accuracy"), so only
// the roles and centimetre-level sanity are checked here.
TEST(CalibrationFlow, PaperRuleStillCalibrates) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 2);
    const Profile p = calibrateRecording(sim.recording, {StoppingRule::Paper});
    const CalibrationErrors e = compareWithTruth(p, sim.calibration);
    EXPECT_TRUE(e.rolesRight);
    EXPECT_LT(e.shoulderCentre[0], 0.10);
    EXPECT_LT(e.shoulderCentre[1], 0.10);
    EXPECT_LT(e.neckCentre, 0.05);
}

TEST(CalibrationFlow, LegSwingsGiveHipJoints) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 8);
    const Profile p = calibrateRecording(sim.recording, {});
    ASSERT_TRUE(p.hips.has_value());
    const CalibrationErrors e = compareWithTruth(p, sim.calibration);
    EXPECT_LT(*e.hipCentre[0], 0.015);
    EXPECT_LT(*e.hipCentre[1], 0.015);
    EXPECT_TRUE(p.joints.leftHip && p.joints.rightHip);
}

// With the fitted rule the head centre is the neck's centre as the HMD saw it (the published
// grid's pick was up to 1.8 cm off on these users, 10 cm on the second family's).
TEST(CalibrationFlow, HeadCentreIsAboveTheNeckPivot) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 3);
    const Profile p = calibrateRecording(sim.recording, {});
    EXPECT_LT(glm::distance(p.headCenter, sim.calibration.headCentreInHmd), 0.01);
}

// 2b skipped 1.5 s before the neck would have converged: the neck from those rotations with the
// default as a prior, and the head centre from that neck, not the default.
TEST(CalibrationFlow, ASkipMidwayThroughTheHeadRotationsTakesTheHeadCentreFromTheirNeck) {
    Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 3);
    double neckConverged = -1;
    calibrateRecording(sim.recording, {}, {}, [&](CalibrationStep ended, double time) {
        if (ended == CalibrationStep::HeadRotations) neckConverged = time;
    });
    ASSERT_GT(neckConverged, 0);
    sim.recording.events.push_back({neckConverged - 1.5, "skip", "2b"});
    std::string said;
    const Profile p = calibrateRecording(sim.recording, {}, [&](const std::string& line) { said += line + "\n"; });
    EXPECT_FALSE(p.fit[static_cast<int>(FitName::Neck)].has_value());
    EXPECT_NE(said.find("the neck from"), std::string::npos) << said;
    EXPECT_NE(p.headCenter, defaultHeadCentre(p.measurements.eyeHeight));
    EXPECT_LT(glm::distance(p.headCenter, sim.calibration.headCentreInHmd), 0.015);
}

TEST(CalibrationFlow, SkipEventsGiveDefaults) {
    Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 1);
    sim.recording.events.push_back({5.0, "skip", "2b"});
    sim.recording.events.push_back({5.0, "skip", "2c"});
    const Profile p = calibrateRecording(sim.recording, {});
    EXPECT_FALSE(p.fit[static_cast<int>(FitName::Neck)].has_value());
    EXPECT_FALSE(p.hips.has_value());
    EXPECT_NEAR(p.headCenter.z, 0.09, 0.01);
    EXPECT_LT(glm::distance(p.joints.neck, sim.calibration.neckCentre), 0.03);
}

TEST(CalibrationFlow, RecordingEndingEarlyNamesTheStep) {
    Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 1);
    auto& frames = sim.recording.frames;
    frames.erase(std::find_if(frames.begin(), frames.end(), [](const Frame& f) { return f.time > 26.0; }), frames.end());
    // The paper's rule counts to its n; the fitted rule to the points it needs.
    const std::pair<StoppingRule, const char*> cases[] = {{StoppingRule::Paper, " of 60 points"},
                                                          {StoppingRule::Fitted, " of 40 points"}};
    for (const auto& [rule, count] : cases) {
        try {
            calibrateRecording(sim.recording, {rule});
            ADD_FAILURE() << "a recording ending in 2b calibrated";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("recording ended during 2b, head rotations: "), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(count), std::string::npos) << e.what();
        }
    }
}

TEST(CalibrationFlow, NoTriggerPressMeansStepOne) {
    const Simulation sim = simulate(SimScript::Arms, SimulatedBody{}, 1);
    try {
        calibrateRecording(sim.recording, {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("recording ended during 1, T-pose identification"), std::string::npos);
    }
}

TEST(CalibrationFlow, PressWithAStaleDeviceIsRefusedAndTheNextOneCounts) {
    Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 1);
    // The HMD loses tracking for the two seconds before the T-pose press.
    const int hmd = static_cast<int>(std::find_if(sim.recording.devices.begin(), sim.recording.devices.end(),
                                                  [](auto& d) { return d.kind == DeviceKind::Hmd; }) -
                                     sim.recording.devices.begin());
    for (Frame& f : sim.recording.frames)
        if (f.time > 0.5 && f.time < 2.7)
            std::erase_if(f.samples, [&](const DeviceSample& s) { return s.device == hmd; });
    std::vector<std::string> log;
    EXPECT_THROW(calibrateRecording(sim.recording, {}, [&](const std::string& l) { log.push_back(l); }), InputError);
    ASSERT_FALSE(log.empty());
    EXPECT_NE(log[0].find("refused"), std::string::npos) << log[0];
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// session-flow.md: "walking (knees bending) never passes for a leg swing". Ten seconds of
// walking on the spot with lengthening strides (the simulated body's own kinematics: feet
// lifted up to 15 cm and swung up to 35 cm forward and back, knees bending through the legs'
// two-bone chains)
// give the hips' capture plenty of points, which must not converge.
TEST(CalibrationFlow, WalkingNeverPassesForALegSwing) {
    const SimulatedBody body;
    for (StoppingRule rule : {StoppingRule::Fitted, StoppingRule::Paper}) {
        SphereCapture left(hipCaptureParams(), rule), right(hipCaptureParams(), rule);
        for (double t = 0; t < 10.0; t += 1.0 / 90) {
            SimBodyState state;
            state.pelvisOffset.y = -0.03 - 0.02 * std::abs(std::sin(2 * M_PI * 0.9 * t));
            for (int side = 0; side < 2; ++side) {
                const double phase = 2 * M_PI * 0.9 * t + side * M_PI;
                // Strides lengthen, lift and wander sideways as a walk goes on.
                const double stride = 0.15 + 0.02 * t, lift = 0.05 + 0.01 * t;
                state.legs[side].ankle = Vec3((side ? 0.5 : -0.5) * body.hipWidth + 0.03 * std::sin(0.7 * t),
                                              body.ankleHeight + lift * std::max(0.0, std::sin(phase)),
                                              -stride * std::cos(phase));
            }
            SimJoints joints;
            SimDevices devices;
            solveSimulatedBody(body, state, joints, devices);
            left.offer(inverseTransformPoint(devices.root, devices.foot[0].position), t);
            right.offer(inverseTransformPoint(devices.root, devices.foot[1].position), t);
        }
        for (const SphereCapture* c : {&left, &right}) {
            EXPECT_GE(c->points(), c->requiredPoints()) << stoppingRuleName(rule) << ": too few points to mean anything";
            EXPECT_FALSE(c->converged()) << stoppingRuleName(rule) << ": rms " << c->fit()->rms;
        }
    }
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// A window plays the recording a slice of time per frame; `calibrate` plays it at once. Both
// go through RecordingPlayback, and must reach the same profile, step ends at the same times.
TEST(RecordingPlayback, SlicedPlaybackGivesTheWholeRecordingsProfile) {
    Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 7);
    sim.recording.events.insert(sim.recording.events.begin(), {1e-3, "skip", "2c"});  // before a frame, kept in order
    std::vector<std::pair<CalibrationStep, double>> whole, sliced;
    const Profile once = calibrateRecording(sim.recording, {}, {}, [&](CalibrationStep s, double t) { whole.push_back({s, t}); });
    CalibrationFlow flow(sim.recording.devices, sim.recording.wristOffset, {});
    RecordingPlayback playback(sim.recording, flow,
                               [&](CalibrationStep s, double t, const CalibrationFlow&) { sliced.push_back({s, t}); });
    for (double t = 0; !flow.done() && !playback.atEnd(); t += 0.23) playback.advanceTo(t);
    playback.finish();
    ASSERT_TRUE(flow.done()) << flow.status();
    EXPECT_EQ(sliced, whole);
    const Profile& p = flow.profile();
    EXPECT_EQ(p.roles, once.roles);
    EXPECT_EQ(p.measurements.shoulderWidth, once.measurements.shoulderWidth);
    EXPECT_EQ(p.measurements.armLengthRight, once.measurements.armLengthRight);
    EXPECT_EQ(p.headCenter, once.headCenter);
    EXPECT_FALSE(p.hips.has_value());  // the skip event was taken
    ASSERT_TRUE(p.walkin && once.walkin);
    EXPECT_EQ(p.walkin->time, once.walkin->time);
    // Nothing is fed past a time not yet reached.
    CalibrationFlow early(sim.recording.devices, sim.recording.wristOffset, {});
    RecordingPlayback part(sim.recording, early);
    part.advanceTo(0.5);
    EXPECT_LE(part.time(), 0.5);
    EXPECT_GT(part.framesFed(), 0u);
    EXPECT_LT(part.framesFed(), sim.recording.frames.size());
}

// The frames between a `pause` and a `resume` event do not count: a recording whose paused
// frames are garbage (the hands a metre off) calibrates exactly as one without those frames
// and with the time after them moved back by the pause, since the exercise's seconds leave the
// pause out (and the arm circles must last minSeconds of them).
TEST(CalibrationFlow, PausedFramesDoNotCountAndThePauseLeavesTheSeconds) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 2);
    const double pause = 4.0, resume = 7.0;  // during the arm circles (they start at 3 s, converge after 4-9 s)
    Recording paused = sim.recording, removed = sim.recording;
    for (Frame& f : paused.frames)
        if (f.time > pause && f.time <= resume)
            for (DeviceSample& s : f.samples)
                if (paused.devices[s.device].kind == DeviceKind::Controller) s.pose.position += Vec3(0.3, 0.2, -0.2);
    paused.events.push_back({pause, "pause", "the left controller (X) not tracked"});
    paused.events.push_back({resume, "resume", ""});
    std::sort(paused.events.begin(), paused.events.end(), [](auto& a, auto& b) { return a.time < b.time; });
    std::erase_if(removed.frames, [&](const Frame& f) { return f.time > pause && f.time <= resume; });
    for (Frame& f : removed.frames)
        if (f.time > resume) f.time -= resume - pause;
    for (RecordingEvent& e : removed.events)
        if (e.time > resume) e.time -= resume - pause;
    // The splice is where the devices came back: there the hands leap to where they went in
    // the meantime, which the jump filter would leave out as a tracking jump for a few
    // samples. A pause of no length marks it, as the live session's resume does.
    removed.events.push_back({pause, "pause", "splice"});
    removed.events.push_back({pause, "resume", ""});
    std::stable_sort(removed.events.begin(), removed.events.end(), [](auto& a, auto& b) { return a.time < b.time; });
    std::vector<std::string> log;
    const Profile a = calibrateRecording(paused, {}, [&](const std::string& l) { log.push_back(l); });
    const Profile b = calibrateRecording(removed, {});
    EXPECT_NEAR(a.measurements.armLengthLeft, b.measurements.armLengthLeft, 1e-12);
    EXPECT_NEAR(a.measurements.armLengthRight, b.measurements.armLengthRight, 1e-12);
    EXPECT_LT(glm::distance(a.joints.leftShoulder, b.joints.leftShoulder), 1e-12);
    EXPECT_LT(glm::distance(a.joints.neck, b.joints.neck), 1e-12);
    const auto& fitA = a.fit[static_cast<int>(FitName::LeftShoulder)];
    const auto& fitB = b.fit[static_cast<int>(FitName::LeftShoulder)];
    ASSERT_TRUE(fitA && fitB);
    EXPECT_NEAR(fitA->seconds, fitB->seconds, 1e-9);
    // And the garbage would have mattered had it counted.
    Recording unpaused = paused;
    unpaused.events.clear();
    try {
        const Profile c = calibrateRecording(unpaused, {});
        EXPECT_GT(glm::distance(c.joints.leftShoulder, b.joints.leftShoulder), 0.01);
    } catch (const InputError&) {
        // the jumps spoilt the arm circles altogether: also "mattered"
    }
    bool said = false;
    for (const std::string& l : log) said |= l.find("2a, arm circles: paused at 4.00 s: the left controller") != std::string::npos;
    EXPECT_TRUE(said);
}

Profile calibrateRedoing(const Recording& rec, const Profile& previous, CalibrationStep step) {
    CalibrationFlow flow(rec.devices, rec.wristOffset, {});
    flow.setWalkinSpot(rec.walkinSpot);
    flow.redo(previous, step);
    for (const Frame& f : rec.frames) {
        flow.addFrame(f);
        if (flow.done()) break;
    }
    if (!flow.done()) throw InputError("recording ended during " + flow.status());
    return flow.profile();
}

// --redo 2a on the same user: the arm circles' measurements are the new ones, everything else
// the previous profile's (here on the same recording, so its T-pose is the same instant and the
// carried joints do not move).
TEST(CalibrationFlow, RedoingTheArmCirclesReplacesTheirMeasurementsAndKeepsTheRest) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 3);
    const Profile full = calibrateRecording(sim.recording, {});
    Profile previous = full;
    previous.measurements.armLengthLeft = previous.measurements.armLengthRight = 0.75;
    previous.joints.leftShoulder += Vec3(0.05, 0.02, 0);
    previous.joints.neck += Vec3(0, 0.03, 0.02);
    previous.headCenter = Vec3(0.01, 0.0, 0.12);
    const Profile redone = calibrateRedoing(sim.recording, previous, CalibrationStep::ArmCircles);
    // The new shoulders are shared out about the kept neck (body_symmetry.h), which the redo
    // knows by its fit's largest uncertainty alone, not the covariance the full run had, so it
    // weighs less: they differ by a millimetre or so.
    EXPECT_NEAR(redone.measurements.armLengthLeft, full.measurements.armLengthLeft, 2e-3);
    EXPECT_NEAR(redone.measurements.armLengthRight, full.measurements.armLengthRight, 2e-3);
    EXPECT_LT(glm::distance(redone.joints.leftShoulder, full.joints.leftShoulder), 2e-3);
    EXPECT_NE(redone.measurements.armLengthLeft, previous.measurements.armLengthLeft);
    // Before that sharing out, the arm circles' spheres are the full run's, exactly.
    for (FitName name : {FitName::LeftShoulder, FitName::RightShoulder}) {
        const auto& a = redone.fit[static_cast<int>(name)];
        const auto& b = full.fit[static_cast<int>(name)];
        ASSERT_TRUE(a && b);
        EXPECT_NEAR(a->radius, b->radius, 1e-9);
        EXPECT_EQ(a->points, b->points);
        EXPECT_TRUE(a->movedBySymmetry.has_value());
    }
    // The neck and head centre kept (carried from the same T-pose: unmoved), and the lengths
    // recomputed from the kept neck and the new shoulders.
    EXPECT_LT(glm::distance(redone.joints.neck, previous.joints.neck), 1e-9);
    EXPECT_LT(glm::distance(redone.headCenter, previous.headCenter), 1e-12);
    EXPECT_NEAR(redone.measurements.neckLength, full.measurements.neckLength + 0.03, 1e-4);
    EXPECT_TRUE(redone.hips.has_value());
    EXPECT_TRUE(redone.walkin.has_value());
    const auto& neckFit = redone.fit[static_cast<int>(FitName::Neck)];
    ASSERT_TRUE(neckFit);
    EXPECT_EQ(neckFit->points, full.fit[static_cast<int>(FitName::Neck)]->points);
}

TEST(CalibrationFlow, ARedoTheProfileCannotCarryIsRefusedNamingTheField) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 1);
    Profile old = calibrateRecording(sim.recording, {});
    old.tpose.reset();  // written before the T-pose record existed
    CalibrationFlow flow(sim.recording.devices, sim.recording.wristOffset, {});
    try {
        flow.redo(old, CalibrationStep::HeadRotations);
        ADD_FAILURE() << "redo without a T-pose record";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("tpose: missing"), std::string::npos) << e.what();
    }
    Profile other = calibrateRecording(sim.recording, {});
    other.roles[index(BodyPart::Root)] = "LHR-NOTHERE";
    CalibrationFlow walkin(sim.recording.devices, sim.recording.wristOffset, {});
    try {
        walkin.redo(other, CalibrationStep::WalkIn);
        ADD_FAILURE() << "redo with a device that is not there";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("roles.root: device 'LHR-NOTHERE'"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fa
