// A recorded moment for the renderer: the devices at T, where the user faced, and a palette
// that puts the avatar's joints where the pose solver put them.
#include <gtest/gtest.h>

#include <cstring>

#include "avatar_source.h"
#include "calibration_flow.h"
#include "recorded_moment.h"
#include "simulation.h"
#include "spring_avatar.h"
#include "test_support.h"

namespace fa {
namespace {

using testing_support::inputErrorOf;

struct Calibrated {
    Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 5);
    Profile profile = calibrateRecording(sim.recording, {});
    Avatar avatar = resolveAvatar("SA_male");
};

const Calibrated& calibrated() {
    static const Calibrated c;
    return c;
}

TEST(RecordedMoment, AtTheWalkInTheHandsMeetTheControllersAndTheMirrorFacesTheUser) {
    const Calibrated& c = calibrated();
    ASSERT_TRUE(c.profile.walkin);
    const double t = c.profile.walkin->time;
    const RecordedMoment m = recordedMoment(c.sim.recording, "cal.csv", c.profile, "p.json", c.avatar, "SA_male", t);
    ASSERT_EQ(m.palette.size(), c.avatar.skeleton.joints.size());
    const Pose& hmd = c.profile.walkin->devices[index(BodyPart::Head)];
    EXPECT_NEAR(glm::length(m.facing.position - hmd.position), 0.0, 1e-12);
    // A joint's rest position through its palette entry is where the solver put the joint.
    const std::vector<glm::dmat4> rest = modelTransforms(c.avatar.skeleton);
    const HumanBone hands[2] = {HumanBone::LeftHand, HumanBone::RightHand};
    const BodyPart controllers[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    for (int s = 0; s < 2; ++s) {
        const int j = c.avatar.skeleton.bone[index(hands[s])];
        const Vec3 wrist(glm::dmat4(m.palette[j]) * rest[j][3]);
        const Vec3 target = transformPoint(m.devices[index(controllers[s])], c.sim.recording.wristOffset);
        EXPECT_LT(glm::length(wrist - target), 0.02) << humanBoneName(hands[s]);  // 2 cm: the solver's reach
    }
}

TEST(RecordedMoment, ADeviceNotYetSeenIsRefusedNamingIt) {
    const Calibrated& c = calibrated();
    Recording r = c.sim.recording;
    int head = -1;
    for (size_t d = 0; d < r.devices.size(); ++d)
        if (r.devices[d].id == c.profile.roles[index(BodyPart::Head)]) head = int(d);
    ASSERT_GE(head, 0);
    for (Frame& f : r.frames)
        if (f.time < 1.0) std::erase_if(f.samples, [&](const DeviceSample& s) { return s.device == head; });
    const std::string e =
        inputErrorOf([&] { recordedMoment(r, "cal.csv", c.profile, "p.json", c.avatar, "SA_male", 0.5); });
    EXPECT_NE(e.find("cal.csv: the head device"), std::string::npos) << e;
    EXPECT_NE(e.find("not been seen by 0.5 s"), std::string::npos) << e;
    EXPECT_NO_THROW(recordedMoment(r, "cal.csv", c.profile, "p.json", c.avatar, "SA_male", 1.5));
}

TEST(RecordedMoment, ARoleWhoseDeviceIsMissingNamesTheProfileField) {
    const Calibrated& c = calibrated();
    Profile p = c.profile;
    p.roles[index(BodyPart::Root)] = "LHR-NOBODY";
    const std::string e = inputErrorOf([&] { recordedMoment(c.sim.recording, "cal.csv", p, "p.json", c.avatar, "SA_male", 10); });
    EXPECT_NE(e.find("p.json: roles.root: device 'LHR-NOBODY' is not in cal.csv"), std::string::npos) << e;
}

bool same(const glm::mat4& a, const glm::mat4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Spring bones (issue 21), on the preset with hair hung from its head: the springs stepped from
// the recording's start give the same palette every time; off, the pose is the solver's.
TEST(RecordedMoment, SpringBonesGiveTheSamePaletteAtTheSameMomentAndOffTheSolversPose) {
    const Calibrated& c = calibrated();
    Avatar hair = c.avatar;
    testing_support::addHair(hair);
    const double t = c.profile.walkin->time + 0.5;  // just after the walk-in: the user still
    const RecordedMoment on = recordedMoment(c.sim.recording, "cal.csv", c.profile, "p.json", hair, "SA_male", t);
    const RecordedMoment again = recordedMoment(c.sim.recording, "cal.csv", c.profile, "p.json", hair, "SA_male", t);
    const RecordedMoment off = recordedMoment(c.sim.recording, "cal.csv", c.profile, "p.json", hair, "SA_male", t, false);
    const RecordedMoment plain = recordedMoment(c.sim.recording, "cal.csv", c.profile, "p.json", c.avatar, "SA_male", t);
    ASSERT_EQ(on.palette.size(), hair.skeleton.joints.size());
    for (size_t j = 0; j < on.palette.size(); ++j) ASSERT_TRUE(same(on.palette[j], again.palette[j])) << "joint " << j;
    // The body is the solver's whether the hair swings or not, bit for bit.
    const size_t body = c.avatar.skeleton.joints.size();
    for (size_t j = 0; j < body; ++j) {
        ASSERT_TRUE(same(off.palette[j], plain.palette[j])) << "joint " << j;
        ASSERT_TRUE(same(on.palette[j], plain.palette[j])) << "joint " << j;
    }
    // Off, the hair is rigid to the head as it rests (its palette the head's); on, it hangs
    // lower than it rests, gravity against stiffness (spring_bone_job_test has the angle).
    const int head = hair.skeleton.bone[index(HumanBone::Head)];
    double swung = 0;
    for (size_t j = body; j < hair.skeleton.joints.size(); ++j) {
        const glm::vec4 probe(glm::vec3(glm::inverse(hair.inverseBind[j])[3]), 1.0f);
        EXPECT_LT(glm::length(off.palette[j] * probe - off.palette[head] * probe), 1e-5f) << "joint " << j;
        swung = std::max(swung, double(glm::length(on.palette[j] * probe - off.palette[j] * probe)));
    }
    EXPECT_GT(swung, 0.005) << "metres: the hair's farthest joint moved this little";
}

}  // namespace
}  // namespace fa
