// The simulated user is the project's instrument: check that it is as imperfect as promised
// and as consistent as the tests need.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "error.h"
#include "recording_io.h"
#include "simulated_body.h"
#include "simulation.h"

namespace fa {
namespace {

TEST(Simulation, SameSeedSameRecording) {
    const Simulation a = simulate(SimScript::Arms, SimulatedBody{}, 7);
    const Simulation b = simulate(SimScript::Arms, SimulatedBody{}, 7);
    EXPECT_EQ(formatRecording(a.recording), formatRecording(b.recording));
}

TEST(Simulation, SameSeedSameDevicesInEveryScript) {
    const Simulation cal = simulate(SimScript::Calibration, SimulatedBody{}, 3);
    for (SimScript s : {SimScript::Arms, SimScript::Legs, SimScript::Free}) {
        const Simulation other = simulate(s, SimulatedBody{}, 3);
        std::set<std::string> a, b;
        for (const auto& d : cal.recording.devices) a.insert(d.id);
        for (const auto& d : other.recording.devices) b.insert(d.id);
        EXPECT_EQ(a, b) << simScriptName(s);
    }
}

TEST(Simulation, DifferentSeedsDifferentPlacesAndIds) {
    const Simulation a = simulate(SimScript::Free, SimulatedBody{}, 1);
    const Simulation b = simulate(SimScript::Free, SimulatedBody{}, 2);
    EXPECT_NE(a.recording.devices[0].id, b.recording.devices[0].id);
    EXPECT_GT(glm::distance(a.truth[0].joints.hips, b.truth[0].joints.hips), 0.01);
}

TEST(Simulation, RecordingHasTheSixDevicesAndValidRows) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 5);
    int hmd = 0, controllers = 0, trackers = 0;
    for (const auto& d : sim.recording.devices) {
        hmd += d.kind == DeviceKind::Hmd;
        controllers += d.kind == DeviceKind::Controller;
        trackers += d.kind == DeviceKind::Tracker;
    }
    EXPECT_EQ(hmd, 1);
    EXPECT_EQ(controllers, 2);
    EXPECT_EQ(trackers, 3);
    // The text survives the strict reader.
    const Recording back = parseRecording(formatRecording(sim.recording), "sim");
    EXPECT_EQ(back.frames.size(), sim.recording.frames.size());
}

TEST(Simulation, SampleTimesAreUnevenAndSomeSamplesDrop) {
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 11);
    const auto& frames = sim.recording.frames;
    double shortest = 1, longest = 0;
    size_t incomplete = 0;
    for (size_t i = 1; i < frames.size(); ++i) {
        const double dt = frames[i].time - frames[i - 1].time;
        shortest = std::min(shortest, dt);
        longest = std::max(longest, dt);
        incomplete += frames[i].samples.size() < 6;
    }
    EXPECT_LT(shortest, 1.0 / 90 - 0.0005);
    EXPECT_GT(longest, 1.5 / 90);  // a missed frame
    EXPECT_GT(incomplete, 10u);    // dropouts
    EXPECT_LT(incomplete, frames.size() / 10);
}

TEST(Simulation, JitterIsSubMillimetre) {
    // Recorded HMD positions against the HMD position implied by the truth: the truth gives
    // the head pivot, so compare the jitter through consecutive-sample differences at rest.
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 2);
    const int hmd = static_cast<int>(std::find_if(sim.recording.devices.begin(), sim.recording.devices.end(),
                                                  [](auto& d) { return d.kind == DeviceKind::Hmd; }) -
                                     sim.recording.devices.begin());
    std::vector<Vec3> still;
    for (const Frame& f : sim.recording.frames)
        if (f.time > 2.0 && f.time < 2.5)
            for (const auto& s : f.samples)
                if (s.device == hmd) still.push_back(s.pose.position);
    ASSERT_GT(still.size(), 20u);
    double worst = 0;
    for (size_t i = 1; i < still.size(); ++i) worst = std::max(worst, glm::distance(still[i], still[i - 1]));
    EXPECT_LT(worst, 0.003);   // jitter plus half a second of sway
    EXPECT_GT(worst, 0.00005); // but not noiseless
}

TEST(Simulation, TruthHasEveryJointAtEverySample) {
    const Simulation sim = simulate(SimScript::Legs, SimulatedBody{}, 4);
    const std::string csv = formatTruthJoints(sim.truth);
    const size_t rows = std::count(csv.begin(), csv.end(), '\n') - 1;
    EXPECT_EQ(rows, sim.truth.size() * 22);
    EXPECT_NE(csv.find(",leftLowerLeg,"), std::string::npos);
    EXPECT_EQ(csv.rfind("time,joint,x,y,z\n", 0), 0u);
}

TEST(Simulation, SquatsBendTheKnees) {
    const Simulation sim = simulate(SimScript::Legs, SimulatedBody{}, 4);
    double lowestHips = 10, highestHips = 0;
    for (const auto& f : sim.truth) {
        lowestHips = std::min(lowestHips, f.joints.hips.y);
        highestHips = std::max(highestHips, f.joints.hips.y);
    }
    EXPECT_GT(highestHips - lowestHips, 0.18);
}

TEST(Simulation, ArmsAreNeverQuiteStraight) {
    const SimulatedBody body;
    const Simulation sim = simulate(SimScript::Arms, body, 9);
    for (const auto& f : sim.truth) {
        const double reach = glm::distance(f.joints.upperArm[1], f.joints.hand[1]);
        ASSERT_LT(reach, body.armLengthRight) << "at " << f.time;
    }
}

TEST(Simulation, NoDeviceLeapsBetweenSamples) {
    // People move continuously: a hand at 10 m/s is a throw, and no movement of these scripts
    // is one. A leap between movements would also look like a runtime handing a role to
    // another device (device_continuity.h). Children to tall adults, every script.
    for (SimScript script : {SimScript::Calibration, SimScript::Arms, SimScript::Legs, SimScript::Free})
        for (double eyes : {1.15, 1.62, 1.95}) {
            SimulationOptions options;
            options.dropProbability = 0;
            const Recording r = simulate(script, scaledStandardBody(eyes), 3, options).recording;
            std::vector<std::optional<std::pair<double, Pose>>> last(r.devices.size());
            double fastest = 0, fastestTurn = 0;
            for (const Frame& f : r.frames)
                for (const DeviceSample& s : f.samples) {
                    if (const auto& l = last[s.device]) {
                        const double dt = f.time - l->first;
                        fastest = std::max(fastest, glm::distance(s.pose.position, l->second.position) / dt);
                        const double c = std::min(1.0, std::abs(double(glm::dot(s.pose.rotation, l->second.rotation))));
                        fastestTurn = std::max(fastestTurn, 2 * std::acos(c) / dt * 180 / 3.14159265358979);
                    }
                    last[s.device] = std::pair{f.time, s.pose};
                }
            EXPECT_LT(fastest, 5.0) << simScriptName(script) << ", eyes at " << eyes << " m (m/s)";
            EXPECT_LT(fastestTurn, 800.0) << simScriptName(script) << ", eyes at " << eyes << " m (degrees/s)";
        }
}

TEST(SimulatedBody, BadBodyFilesAreRefusedNamingTheField) {
    EXPECT_THROW(parseSimulatedBody("{", "b.json"), InputError);
    try {
        parseSimulatedBody(R"({"hip_height": 2.0})", "b.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("b.json: "), std::string::npos);
    }
    try {
        parseSimulatedBody(R"({"shoulder_width": "wide"})", "b.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("shoulder_width: not a number"), std::string::npos);
    }
    const SimulatedBody child = parseSimulatedBody(R"({"eye_height": 1.1})", "b.json");
    EXPECT_NEAR(child.hipHeight, 0.90 * 1.1 / 1.62, 1e-9);  // other fields scale with the stature
}

}  // namespace
}  // namespace fa

#include "simulation_prompted.h"

namespace fa {
namespace {

// How far the right arm is out of the body's frontal plane, degrees: 0 in a T-pose and while
// lowering the arms, tens of degrees while circling.
double outOfPlaneDeg(const SimBodyState& s) { return std::asin(std::min(1.0, std::abs(s.arms[1].direction.z))) * 57.2958; }

// The simulated first-time user circles its arms only once the prompt asks, and stops a moment
// after the prompt moves on: measured on its body, not on its own bookkeeping.
TEST(PromptedSimUser, StartsCirclingOnlyWhenAskedAndStopsWhenTold) {
    SimStyle style;
    style.circleTiltDeg = 0;  // the circles' axis in the frontal plane, so "still" reads 0 degrees
    PromptedUserTiming timing;
    PromptedSimUser user(SimulatedBody{}, style, SimPlacement{}, timing);
    const double askCircles = 4.0, askStop = 10.0;
    user.prompt(SessionPrompt::TPose, 0.0);
    double before = 0, during = 0, after = 0;
    bool pressed = false;
    for (double t = 0; t < 14.0; t += 1.0 / 90) {
        if (t >= askCircles) user.prompt(SessionPrompt::ArmCircles, askCircles);
        if (t >= askStop) user.prompt(SessionPrompt::HeadRotations, askStop);
        const SimBodyState s = user.stateAt(t);
        pressed |= s.trigger[0] || s.trigger[1];
        if (t < askCircles + timing.reactSeconds) before = std::max(before, outOfPlaneDeg(s));
        if (t > askCircles + 3.0 && t < askStop) during = std::max(during, outOfPlaneDeg(s));
        if (t > askStop + 1.25) after = std::max(after, outOfPlaneDeg(s));
    }
    EXPECT_TRUE(pressed) << "the T-pose prompt asks for a trigger press";
    EXPECT_LT(before, 2.0) << "circling before it was asked (and read the prompt)";
    EXPECT_GT(during, 8.0) << "not circling when asked";
    EXPECT_LT(after, 2.0) << "still circling 1.25 s after being told to stop";
    // Its record of what it did agrees.
    const auto& spans = user.activities();
    ASSERT_GE(spans.size(), 3u);
    const SimActivitySpan& circles = spans[2];
    EXPECT_EQ(circles.activity, SimActivity::ArmCircles);
    EXPECT_GE(circles.start, askCircles + 0.5);
    EXPECT_LE(circles.end, askStop + 1.25);
    EXPECT_EQ(spans.back().activity, SimActivity::HeadRotations);
}

// Without a prompt it only stands: no press, no exercise.
TEST(PromptedSimUser, WithoutAPromptItStandsStill) {
    PromptedSimUser user(SimulatedBody{}, SimStyle{}, SimPlacement{});
    for (double t = 0; t < 10.0; t += 1.0 / 90) {
        const SimBodyState s = user.stateAt(t);
        ASSERT_FALSE(s.trigger[0] || s.trigger[1]) << t;
        ASSERT_LT(glm::length(s.arms[1].direction - glm::normalize(Vec3(0.12, -1, 0.03))), 1e-9) << t;
    }
    EXPECT_EQ(user.activities().size(), 1u);
}

}  // namespace
}  // namespace fa
