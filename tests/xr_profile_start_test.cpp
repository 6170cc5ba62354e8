// `session --xr --profile`'s start (app/xr_profile_start.h): the profile's roles found among
// the runtime's devices and checked for kind, the exercises' start at the first moment all six
// are seen, and the warnings where the devices do not stand as the roles have them, for users
// standing at two places turned four ways.
#include <gtest/gtest.h>

#include <cmath>

#include "error.h"
#include "xr_profile_start.h"

namespace fa {
namespace {

// The session's devices in UserPath order (head, hands, waist, feet), as DeviceSource names them.
std::vector<RecordedDevice> sessionDevices() {
    return {{"user_head", DeviceKind::Hmd},
            {"user_hand_left", DeviceKind::Controller},
            {"user_hand_right", DeviceKind::Controller},
            {"user_vive_tracker_htcx_role_waist", DeviceKind::Tracker},
            {"user_vive_tracker_htcx_role_left_foot", DeviceKind::Tracker},
            {"user_vive_tracker_htcx_role_right_foot", DeviceKind::Tracker}};
}

Profile profileOf(const std::vector<RecordedDevice>& devices) {
    Profile p;
    for (int part = 0; part < kBodyPartCount; ++part) p.roles[part] = devices[part].id;
    return p;
}

// A person standing at `at` facing `yaw` (radians, 0 faces -Z), each device by slot where it
// is worn; `swapFeet` puts the left foot's tracker on the right foot and back.
std::vector<std::optional<Pose>> standing(const Vec3& at, double yaw, bool swapFeet = false) {
    const Quat turn = glm::angleAxis(yaw, Vec3(0, 1, 0));
    auto place = [&](const Vec3& local) { return Pose{at + turn * local, turn}; };
    const double foot = swapFeet ? 0.1 : -0.1;  // the left foot's tracker, x in the body's frame
    return {place({0, 1.6, 0}),     place({-0.3, 1.0, -0.2}), place({0.3, 1.0, -0.2}),
            place({0, 1.0, 0.1}),   place({foot, 0.1, 0}),     place({-foot, 0.1, 0})};
}

TEST(XrProfileStart, TheProfilesRolesAreFoundAmongTheSessionsDevices) {
    std::vector<RecordedDevice> devices = sessionDevices();
    const Profile profile = profileOf(devices);
    std::swap(devices[1], devices[4]);  // the runtime lists them in another order
    const PerBodyPart<int> of = profileDevicesIn(profile, devices, "p.json");
    for (int part = 0; part < kBodyPartCount; ++part) EXPECT_EQ(devices[of[part]].id, profile.roles[part]) << part;
}

// What profileDevicesIn says refusing the profile; "" (and a failure) where it takes it.
std::string refusal(const Profile& profile, const std::vector<RecordedDevice>& devices) {
    try {
        profileDevicesIn(profile, devices, "p.json");
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "the profile was taken";
    return "";
}

TEST(XrProfileStart, ARoleOnADeviceOfAnotherKindOrMissingIsNamed) {
    const std::vector<RecordedDevice> devices = sessionDevices();
    Profile swapped = profileOf(devices);
    std::swap(swapped.roles[index(BodyPart::Head)], swapped.roles[index(BodyPart::LeftFoot)]);
    const std::string kind = refusal(swapped, devices);
    EXPECT_NE(kind.find("p.json: the profile's head device 'user_vive_tracker_htcx_role_left_foot' is a tracker in this "
                        "session, not a hmd"),
              std::string::npos)
        << kind;
    Profile foreign = profileOf(devices);
    foreign.roles[index(BodyPart::RightHand)] = "LHR-12345";
    const std::string missing = refusal(foreign, devices);
    EXPECT_NE(missing.find("the profile's right_hand device 'LHR-12345' is not one of this OpenXR session's devices"),
              std::string::npos)
        << missing;
}

TEST(XrProfileStart, TheExercisesStartOnceEveryDeviceIsSeen) {
    const std::vector<RecordedDevice> devices = sessionDevices();
    const PerBodyPart<int> of = profileDevicesIn(profileOf(devices), devices, "p.json");
    std::vector<std::optional<Pose>> latest = standing(Vec3(1, 0, 2), 0.5);
    const Pose waist = *latest[3], head = *latest[0];
    latest[5].reset();
    EXPECT_FALSE(exerciseStartFromProfile(of, latest, 0.3));
    latest[5] = Pose{};
    const std::optional<ExerciseStart> start = exerciseStartFromProfile(of, latest, 0.4);
    ASSERT_TRUE(start);
    EXPECT_EQ(start->time, 0.4);
    EXPECT_EQ(start->root.position, waist.position);
    EXPECT_EQ(start->hmd.position, head.position);
}

TEST(XrProfileStart, DevicesStandingAsTheRolesHaveThemGiveNoWarningWhereverTheUserIs) {
    const std::vector<RecordedDevice> devices = sessionDevices();
    const PerBodyPart<int> of = profileDevicesIn(profileOf(devices), devices, "p.json");
    for (const Vec3& at : {Vec3(0.0), Vec3(-2, 0, 3)})
        for (double yaw : {0.0, M_PI / 2, M_PI, -2.0}) {
            EXPECT_TRUE(roleWarnings(of, standing(at, yaw)).empty()) << yaw;
            const std::vector<std::string> feet = roleWarnings(of, standing(at, yaw, true));
            ASSERT_EQ(feet.size(), 1u) << yaw;
            EXPECT_NE(feet[0].find("the feet's trackers are swapped"), std::string::npos) << feet[0];
            EXPECT_NE(feet[0].find("fitted-avatars session --xr"), std::string::npos) << feet[0];
        }
    // The waist's tracker worn on a foot and a foot's on the waist.
    std::vector<std::optional<Pose>> low = standing(Vec3(0.0), 0.0);
    std::swap(low[3], low[4]);
    const std::vector<std::string> w = roleWarnings(of, low);
    ASSERT_FALSE(w.empty());
    EXPECT_NE(w[0].find("not above both feet's"), std::string::npos) << w[0];
}

}  // namespace
}  // namespace fa
