// Devices keep their ids when a runtime hands their roles to other devices mid-session.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "calibration_flow.h"
#include "device_continuity.h"
#include "error.h"
#include "simulation.h"

namespace fa {
namespace {

const Recording& calibrationRecording() {
    static const Recording r = simulate(SimScript::Calibration, SimulatedBody{}, 5).recording;
    return r;
}

std::vector<int> ofKind(const Recording& r, DeviceKind kind) {
    std::vector<int> out;
    for (int d = 0; d < static_cast<int>(r.devices.size()); ++d)
        if (r.devices[d].kind == kind) out.push_back(d);
    return out;
}

// The recording as a runtime reporting by role would give it, with `roleOf` deciding, frame by
// frame, which role each device's row is reported under (-1: not reported).
using RoleOf = std::function<int(int device, double time)>;
std::vector<Frame> byRole(const Recording& r, const RoleOf& roleOf) {
    std::vector<Frame> out;
    for (const Frame& f : r.frames) {
        Frame g{f.time, {}};
        for (DeviceSample s : f.samples) {
            s.device = roleOf(s.device, f.time);
            if (s.device >= 0) g.samples.push_back(s);
        }
        out.push_back(g);
    }
    return out;
}

struct Followed {
    std::vector<Frame> frames;
    std::vector<std::string> said;
};
Followed follow(const Recording& r, const std::vector<Frame>& frames) {
    DeviceContinuity continuity(r.devices);
    Followed out;
    for (const Frame& f : frames)
        out.frames.push_back(continuity.follow(f, [&](const std::string& line) { out.said.push_back(line); }));
    return out;
}

// Frame by frame, device by device: the same rows, apart from those `dropped` says are gone.
void expectSameDevices(const Recording& r, const std::vector<Frame>& got,
                       const std::function<bool(int, double)>& dropped = [](int, double) { return false; }) {
    ASSERT_EQ(got.size(), r.frames.size());
    int wrong = 0;
    for (size_t i = 0; i < got.size(); ++i) {
        std::map<int, Vec3> want, have;
        for (const DeviceSample& s : r.frames[i].samples)
            if (!dropped(s.device, r.frames[i].time)) want[s.device] = s.pose.position;
        for (const DeviceSample& s : got[i].samples) have[s.device] = s.pose.position;
        if (want != have && ++wrong <= 3) ADD_FAILURE() << "frame at " << r.frames[i].time << " s holds other devices";
    }
    EXPECT_EQ(wrong, 0);
}

TEST(DeviceContinuity, ARecordingWithoutRoleChangesPassesUnchanged) {
    // Arms circling, crossing in front of the body at the walk-in, feet side by side: no leap.
    const Recording& r = calibrationRecording();
    const Followed f = follow(r, r.frames);
    expectSameDevices(r, f.frames);
    EXPECT_TRUE(f.said.empty()) << f.said.front();
}

TEST(DeviceContinuity, NoScriptOfTheSimulatedUserIsTakenForASwap) {
    // Squats, arms up to the sky and across, free movement, children and adults, with the
    // simulator's own short dropouts: devices that move fast or come back must not be regrouped.
    const SimulatedBody child = scaledStandardBody(1.15);
    for (SimScript script : {SimScript::Calibration, SimScript::Arms, SimScript::Legs, SimScript::Free})
        for (std::uint64_t seed : {1, 2, 3})
            for (const SimulatedBody& body : {SimulatedBody{}, child}) {
                SimulationOptions options;
                options.dropProbability = 0.01;
                const Recording r = simulate(script, body, seed, options).recording;
                const Followed f = follow(r, r.frames);
                EXPECT_TRUE(f.said.empty()) << simScriptName(script) << " seed " << seed << " eyes " << body.eyeHeight << ": " << f.said.front();
            }
}

TEST(DeviceContinuity, ControllersSwappedByTheRuntimeKeepTheirIds) {
    const Recording& r = calibrationRecording();
    const std::vector<int> hands = ofKind(r, DeviceKind::Controller);
    const std::vector<int> trackers = ofKind(r, DeviceKind::Tracker);
    // From 20 s (arm circles) the runtime reports each controller under the other's role, and
    // from 45 s two trackers swap as well.
    const Followed f = follow(r, byRole(r, [&](int d, double t) {
        if (t >= 20 && d == hands[0]) return hands[1];
        if (t >= 20 && d == hands[1]) return hands[0];
        if (t >= 45 && d == trackers[0]) return trackers[2];
        if (t >= 45 && d == trackers[2]) return trackers[0];
        return d;
    }));
    expectSameDevices(r, f.frames);
    ASSERT_EQ(f.said.size(), 2u);
    EXPECT_NE(f.said[0].find("at 20."), std::string::npos) << f.said[0];
    EXPECT_NE(f.said[0].find("role " + r.devices[hands[0]].id + " now holds " + r.devices[hands[1]].id),
              std::string::npos)
        << f.said[0];
}

TEST(DeviceContinuity, AControllerSwitchedOffGivesItsRoleToTheOtherAndGetsTheOtherBack) {
    // SteamVR's way: the left controller goes off at 10 s; the remaining one becomes "left"
    // at once; the left one comes back at 13 s as "right".
    const Recording& r = calibrationRecording();
    const std::vector<int> hands = ofKind(r, DeviceKind::Controller);
    auto off = [&](int d, double t) { return d == hands[0] && t >= 10 && t < 13; };
    const Followed f = follow(r, byRole(r, [&](int d, double t) {
        if (off(d, t)) return -1;
        if (t >= 10 && d == hands[1]) return hands[0];
        if (t >= 13 && d == hands[0]) return hands[1];
        return d;
    }));
    expectSameDevices(r, f.frames, off);
    EXPECT_EQ(f.said.size(), 1u);
}

TEST(DeviceContinuity, TheWholeRoomJumpingKeepsTheRoles) {
    // After a tracking loss the reference frame can jump: every device moves by the same 0.6 m.
    Recording r = calibrationRecording();
    for (Frame& f : r.frames)
        if (f.time >= 30)
            for (DeviceSample& s : f.samples) s.pose.position += Vec3(0.6, 0.0, -0.2);
    const Followed f = follow(r, r.frames);
    expectSameDevices(r, f.frames);
    EXPECT_TRUE(f.said.empty());
}

TEST(DeviceContinuity, CalibrationOfTheFollowedFramesIsTheCalibrationOfTheDevices) {
    // A swap after step 1 would otherwise put the left hand's circles on the right shoulder.
    const Recording& r = calibrationRecording();
    const std::vector<int> hands = ofKind(r, DeviceKind::Controller);
    Recording swapped = r, followed = r;
    swapped.frames = byRole(r, [&](int d, double t) {
        if (t >= 3.5 && d == hands[0]) return hands[1];
        if (t >= 3.5 && d == hands[1]) return hands[0];
        return d;
    });
    followed.frames = follow(r, swapped.frames).frames;
    const Profile want = calibrateRecording(r, {});
    const Profile got = calibrateRecording(followed, {});
    EXPECT_DOUBLE_EQ(got.measurements.armLengthLeft, want.measurements.armLengthLeft);
    EXPECT_DOUBLE_EQ(got.joints.leftShoulder.x, want.joints.leftShoulder.x);
    EXPECT_DOUBLE_EQ(got.joints.leftShoulder.z, want.joints.leftShoulder.z);
    // Unfollowed, the left controller's circles are made by the right hand about the right
    // shoulder: the fit either never settles (it is judged against step 1's left side) or
    // finds the wrong shoulder.
    try {
        const Profile wrong = calibrateRecording(swapped, {});
        EXPECT_GT(glm::length(wrong.joints.leftShoulder - want.joints.leftShoulder), 0.2);
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("arm circles"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fa
