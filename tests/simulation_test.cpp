// The simulated user is the project's instrument: check that it is as imperfect as promised
// and as consistent as the tests need.
#include <gtest/gtest.h>

#include <algorithm>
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
