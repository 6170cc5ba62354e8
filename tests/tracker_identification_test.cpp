// tracker_identification (step 1, Algorithm 1): T-poses of children, adults and an asymmetric
// body, facing every 30 degrees of yaw, anywhere on the stage, devices in any order; and a
// refusal naming what is wrong with each pose that is not a T-pose.
#include "tracker_identification.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "error.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

// A device's place in the user's own frame: metres to the user's right, above the floor, and
// in front of the body plane (negative: behind it).
struct BodyPoint {
    double right = 0, up = 0, front = 0;
};

struct Body {
    const char* name;
    BodyPoint hmd, leftHand, rightHand, root, leftFoot, rightFoot;
};

// Proportions of a standing human of the given height: eyes at 0.936 h, shoulders at 0.818 h,
// the grip of a stretched arm 0.45 h from the midline, the lower back at 0.55 h.
Body proportionalBody(const char* name, double h) {
    Body b{name, {}, {}, {}, {}, {}, {}};
    b.hmd = {0.0, 0.936 * h, 0.08};
    b.leftHand = {-0.45 * h, 0.818 * h, 0.05};
    b.rightHand = {0.45 * h, 0.818 * h, 0.05};
    b.root = {0.0, 0.55 * h, -0.12};
    b.leftFoot = {-0.1, 0.08, 0.04};
    b.rightFoot = {0.1, 0.08, 0.04};
    return b;
}

std::vector<Body> bodies() {
    std::vector<Body> out{proportionalBody("1.2 m child", 1.2), proportionalBody("1.75 m adult", 1.75),
                          proportionalBody("2.1 m adult", 2.1)};
    // Head held off to the left (further left than the feet), a short bent right arm, arms at
    // different heights, the waist tracker off-centre, one foot raised and the feet unevenly apart.
    Body odd{"asymmetric adult", {}, {}, {}, {}, {}, {}};
    odd.hmd = {-0.15, 1.58, 0.10};
    odd.leftHand = {-0.85, 1.46, 0.10};
    odd.rightHand = {0.45, 1.32, 0.15};
    odd.root = {0.06, 0.97, -0.13};
    odd.leftFoot = {-0.04, 0.14, 0.08};
    odd.rightFoot = {0.18, 0.07, 0.0};
    out.push_back(odd);
    return out;
}

// OpenXR: yaw 0 looks along -Z; a yaw of psi about +Y looks along (-sin psi, 0, -cos psi) and
// has its right at (cos psi, 0, -sin psi).
Vec3 forwardAt(double yawDeg) { return Vec3(-std::sin(yawDeg * kRadians), 0, -std::cos(yawDeg * kRadians)); }
Vec3 rightAt(double yawDeg) { return Vec3(std::cos(yawDeg * kRadians), 0, -std::sin(yawDeg * kRadians)); }
Quat yawRotation(double yawDeg) { return glm::angleAxis(yawDeg * kRadians, Vec3(0, 1, 0)); }

struct TPose {
    std::vector<DeviceInTPose> devices;  // shuffled
    PerBodyPart<int> truth{};            // the device index that each body part wears
};

// The T-pose of `body` facing `yawDeg`, its midline on the floor at `spot`. Device indices are
// a random permutation, the list is shuffled, and only the HMD's rotation is meaningful.
TPose makeTPose(const Body& body, double yawDeg, const Vec3& spot, Rng& rng) {
    const Vec3 forward = forwardAt(yawDeg), right = rightAt(yawDeg), up(0, 1, 0);
    auto place = [&](const BodyPoint& p) { return spot + p.right * right + p.up * up + p.front * forward; };
    std::vector<int> indices{0, 1, 2, 3, 4, 5};
    rng.shuffle(indices);
    TPose t;
    const BodyPoint* points[kBodyPartCount] = {&body.hmd, &body.leftHand, &body.rightHand,
                                               &body.root, &body.leftFoot, &body.rightFoot};
    const DeviceKind kinds[kBodyPartCount] = {DeviceKind::Hmd,     DeviceKind::Controller, DeviceKind::Controller,
                                              DeviceKind::Tracker, DeviceKind::Tracker,    DeviceKind::Tracker};
    for (int part = 0; part < kBodyPartCount; ++part) {
        t.truth[part] = indices[part];
        const Quat rotation = part == index(BodyPart::Head) ? yawRotation(yawDeg) : rng.rotation();
        t.devices.push_back({indices[part], kinds[part], Pose{place(*points[part]), rotation}});
    }
    rng.shuffle(t.devices);
    return t;
}

std::string caseName(const Body& body, double yawDeg, const Vec3& spot) {
    char text[160];
    std::snprintf(text, sizeof text, "%s facing yaw %.0f deg (forward %+.2f, %+.2f) at (%.1f, %.1f)", body.name,
                  yawDeg, forwardAt(yawDeg).x, forwardAt(yawDeg).z, spot.x, spot.z);
    return text;
}

double angleDeg(const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) / kRadians;
}

TEST(IdentifyTrackers, EveryBodyEveryYawAnywhereOnTheStageInAnyOrder) {
    Rng rng(20240611);
    const std::vector<Vec3> spots{{0, 0, 0}, {1.5, 0, -1.2}, {-2.3, 0, 0.7}, {40, 0, -35}};
    int cases = 0;
    for (const Body& body : bodies()) {
        for (int yaw = 0; yaw < 360; yaw += 30) {
            for (const Vec3& spot : spots) {
                SCOPED_TRACE(caseName(body, yaw, spot));
                const TPose t = makeTPose(body, yaw, spot, rng);
                const TrackerIdentification id = identifyTrackers(t.devices);
                for (int part = 0; part < kBodyPartCount; ++part)
                    EXPECT_EQ(id.device[part], t.truth[part]) << bodyPartName(static_cast<BodyPart>(part));
                // The body plane's horizontal normal is the facing: the devices' offsets in front
                // of and behind the plane tilt it in pitch, which is projected away.
                EXPECT_LT(angleDeg(id.frame.forward, forwardAt(yaw)), 1.0) << "forward, degrees";
                EXPECT_LT(angleDeg(id.frame.right, rightAt(yaw)), 1.0) << "right, degrees";
                EXPECT_NEAR(id.frame.forward.y, 0.0, 1e-12) << "forward is horizontal";
                EXPECT_NEAR(glm::dot(id.frame.right, id.frame.forward), 0.0, 1e-12);
                EXPECT_EQ(id.frame.up, Vec3(0, 1, 0));
                ++cases;
            }
        }
    }
    EXPECT_EQ(cases, 4 * 12 * 4);
}

// Accessibility (PRIOR-ART.md, users' complaint 4): a user who cannot hold the arms level can
// stand in an A-pose, arms 45 or only 30 degrees out from the sides. Step 1 needs the hands
// apart sideways, not level: the same bodies, every facing, identify the same.
TEST(IdentifyTrackers, AnAPoseIdentifiesAsATPoseDoes) {
    Rng rng(7);
    for (double outDeg : {45.0, 30.0})
        for (double h : {1.2, 1.75, 2.1}) {
            Body body = proportionalBody("A-pose", h);
            // Shoulders 0.11 h from the midline, the grip 0.34 h from the shoulder.
            const double right = 0.11 * h + 0.34 * h * std::sin(outDeg * kRadians);
            const double up = 0.818 * h - 0.34 * h * std::cos(outDeg * kRadians);
            body.leftHand = {-right, up, 0.05};
            body.rightHand = {right, up, 0.05};
            for (int yaw = 0; yaw < 360; yaw += 45) {
                SCOPED_TRACE(caseName(body, yaw, Vec3(0.5, 0, -1)) + ", arms " + std::to_string(outDeg) + " deg out");
                const TPose t = makeTPose(body, yaw, Vec3(0.5, 0, -1), rng);
                const TrackerIdentification id = identifyTrackers(t.devices);
                for (int part = 0; part < kBodyPartCount; ++part)
                    EXPECT_EQ(id.device[part], t.truth[part]) << bodyPartName(static_cast<BodyPart>(part));
            }
        }
}

// The symmetric bodies' plane faces exactly where the user does.
TEST(IdentifyTrackers, SymmetricBodyFrameIsTheFacingDirection) {
    Rng rng(5);
    for (int yaw = 0; yaw < 360; yaw += 30) {
        SCOPED_TRACE("yaw " + std::to_string(yaw));
        const TPose t = makeTPose(proportionalBody("1.75 m adult", 1.75), yaw, Vec3(0.4, 0, -0.3), rng);
        const TrackerIdentification id = identifyTrackers(t.devices);
        EXPECT_LT(angleDeg(id.frame.forward, forwardAt(yaw)), 0.01) << "degrees";
        EXPECT_LT(angleDeg(id.frame.right, rightAt(yaw)), 0.01) << "degrees";
    }
}

// The four cardinal facings spelled out: left is the user's own left.
TEST(IdentifyTrackers, LeftIsTheUsersOwnLeftForEachCardinalFacing) {
    struct Case {
        const char* name;
        double yawDeg;
        Vec3 leftDirection;  // where the user's left hand points, in stage space
    };
    const Case cases[] = {{"facing -Z: left hand has the smaller x", 0, Vec3(-1, 0, 0)},
                          {"facing -X: left hand has the larger z", 90, Vec3(0, 0, 1)},
                          {"facing +Z: left hand has the larger x", 180, Vec3(1, 0, 0)},
                          {"facing +X: left hand has the smaller z", 270, Vec3(0, 0, -1)}};
    Rng rng(9);
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        EXPECT_LT(glm::distance(-rightAt(c.yawDeg), c.leftDirection), 1e-12) << "the test's own geometry";
        const TPose t = makeTPose(proportionalBody("1.75 m adult", 1.75), c.yawDeg, Vec3(0.0), rng);
        const TrackerIdentification id = identifyTrackers(t.devices);
        auto positionOf = [&](BodyPart part) {
            for (const DeviceInTPose& d : t.devices)
                if (d.device == id.device[index(part)]) return d.pose.position;
            return Vec3(NAN);
        };
        EXPECT_GT(glm::dot(positionOf(BodyPart::LeftHand) - positionOf(BodyPart::RightHand), c.leftDirection), 1.0)
            << "metres the left hand is further along the user's left";
        EXPECT_GT(glm::dot(positionOf(BodyPart::LeftFoot) - positionOf(BodyPart::RightFoot), c.leftDirection), 0.1)
            << "metres the left foot is further along the user's left";
        EXPECT_EQ(id.device[index(BodyPart::LeftHand)], t.truth[index(BodyPart::LeftHand)]);
        EXPECT_EQ(id.device[index(BodyPart::LeftFoot)], t.truth[index(BodyPart::LeftFoot)]);
    }
}

// Looking down at the mirror's floor or up at its top still faces the body plane.
TEST(IdentifyTrackers, HeadPitchedUpOrDownStillIdentifies) {
    Rng rng(13);
    for (double pitch : {-30.0, -15.0, 15.0, 30.0}) {
        for (int yaw = 0; yaw < 360; yaw += 90) {
            SCOPED_TRACE("yaw " + std::to_string(yaw) + ", pitch " + std::to_string(pitch));
            TPose t = makeTPose(proportionalBody("1.75 m adult", 1.75), yaw, Vec3(1, 0, 1), rng);
            for (DeviceInTPose& d : t.devices)
                if (d.kind == DeviceKind::Hmd)
                    d.pose.rotation = yawRotation(yaw) * glm::angleAxis(pitch * kRadians, Vec3(1, 0, 0));
            const TrackerIdentification id = identifyTrackers(t.devices);
            for (int part = 0; part < kBodyPartCount; ++part) EXPECT_EQ(id.device[part], t.truth[part]);
        }
    }
}

// A T-pose of the adult facing -Z with one change applied to it.
std::vector<DeviceInTPose> adultTPose(Rng& rng) {
    return makeTPose(proportionalBody("1.75 m adult", 1.75), 0, Vec3(0.3, 0, -0.2), rng).devices;
}

DeviceInTPose* find(std::vector<DeviceInTPose>& devices, DeviceKind kind, int which = 0) {
    for (DeviceInTPose& d : devices)
        if (d.kind == kind && which-- == 0) return &d;
    return nullptr;
}

TEST(IdentifyTrackersRefuses, HandsTogetherIsNotATPose) {
    Rng rng(1);
    std::vector<DeviceInTPose> devices = adultTPose(rng);
    // Hands together in front of the chest, facing -Z from (0.3, 0, -0.2).
    find(devices, DeviceKind::Controller, 0)->pose.position = Vec3(0.25, 1.25, -0.55);
    find(devices, DeviceKind::Controller, 1)->pose.position = Vec3(0.35, 1.25, -0.55);
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(devices); }), HasSubstr("controllers are only"));
}

TEST(IdentifyTrackersRefuses, HandsTogetherInTheBodyPlaneIsNotATPose) {
    Rng rng(1);
    std::vector<DeviceInTPose> devices = adultTPose(rng);
    // Arms hanging down at the sides, the controllers 0.4 m apart.
    find(devices, DeviceKind::Controller, 0)->pose.position = Vec3(0.1, 0.85, -0.25);
    find(devices, DeviceKind::Controller, 1)->pose.position = Vec3(0.5, 0.85, -0.25);
    const std::string message = inputErrorOf([&] { identifyTrackers(devices); });
    EXPECT_THAT(message, HasSubstr("controllers are only 40.0 cm apart"));
    EXPECT_THAT(message, HasSubstr("arms straight out"));
}

TEST(IdentifyTrackersRefuses, HeadLooking90DegreesAwayFromTheBodyPlane) {
    for (double away : {90.0, -90.0}) {
        SCOPED_TRACE("head turned " + std::to_string(away) + " degrees");
        Rng rng(2);
        std::vector<DeviceInTPose> devices = adultTPose(rng);
        find(devices, DeviceKind::Hmd)->pose.rotation = yawRotation(away);
        EXPECT_THAT(inputErrorOf([&] { identifyTrackers(devices); }),
                    HasSubstr("head does not face the same way as the body"));
    }
}

TEST(IdentifyTrackersRefuses, AllTrackersAtTheSameHeight) {
    Rng rng(3);
    std::vector<DeviceInTPose> devices = adultTPose(rng);
    find(devices, DeviceKind::Tracker, 0)->pose.position = Vec3(0.2, 0.08, -0.16);
    find(devices, DeviceKind::Tracker, 1)->pose.position = Vec3(0.3, 0.08, -0.24);
    find(devices, DeviceKind::Tracker, 2)->pose.position = Vec3(0.4, 0.08, -0.16);
    const std::string message = inputErrorOf([&] { identifyTrackers(devices); });
    EXPECT_THAT(message, HasSubstr("no tracker is clearly above the others"));
    EXPECT_THAT(message, HasSubstr("root tracker belongs on the lower back"));
}

TEST(IdentifyTrackersRefuses, FeetTogether) {
    Rng rng(4);
    TPose t = makeTPose(proportionalBody("1.75 m adult", 1.75), 0, Vec3(0.0), rng);
    for (DeviceInTPose& d : t.devices) {
        if (d.device == t.truth[index(BodyPart::LeftFoot)]) d.pose.position = Vec3(-0.005, 0.08, -0.04);
        if (d.device == t.truth[index(BodyPart::RightFoot)]) d.pose.position = Vec3(0.005, 0.09, -0.04);
    }
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(t.devices); }), HasSubstr("foot trackers are only 1.0 cm apart"));
}

TEST(IdentifyTrackersRefuses, WrongDeviceCounts) {
    Rng rng(5);
    const std::vector<DeviceInTPose> full = adultTPose(rng);
    auto without = [&](DeviceKind kind) {
        std::vector<DeviceInTPose> devices = full;
        devices.erase(std::find_if(devices.begin(), devices.end(), [&](auto& d) { return d.kind == kind; }));
        return devices;
    };
    auto withExtra = [&](DeviceKind kind) {
        std::vector<DeviceInTPose> devices = full;
        devices.push_back({6, kind, Pose{Vec3(0.3, 1.0, 0.5), Quat(1, 0, 0, 0)}});
        return devices;
    };
    const std::vector<DeviceInTPose> none;
    const std::vector<DeviceInTPose> noHmd = without(DeviceKind::Hmd);
    const std::vector<DeviceInTPose> oneController = without(DeviceKind::Controller);
    const std::vector<DeviceInTPose> twoTrackers = without(DeviceKind::Tracker);
    const std::vector<DeviceInTPose> fourTrackers = withExtra(DeviceKind::Tracker);
    const std::vector<DeviceInTPose> threeControllers = withExtra(DeviceKind::Controller);
    const std::vector<DeviceInTPose> twoHmds = withExtra(DeviceKind::Hmd);
    const char* expectation = "needs 1 hmd, 2 controllers and 3 trackers, got ";
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(none); }), HasSubstr(std::string(expectation) + "0, 0 and 0"));
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(noHmd); }), HasSubstr(std::string(expectation) + "0, 2 and 3"));
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(oneController); }),
                HasSubstr(std::string(expectation) + "1, 1 and 3"));
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(twoTrackers); }),
                HasSubstr(std::string(expectation) + "1, 2 and 2"));
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(fourTrackers); }),
                HasSubstr(std::string(expectation) + "1, 2 and 4"));
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(threeControllers); }),
                HasSubstr(std::string(expectation) + "1, 3 and 3"));
    EXPECT_THAT(inputErrorOf([&] { identifyTrackers(twoHmds); }), HasSubstr("more than one hmd"));
}

TEST(IdentifyTrackersRefuses, NonFinitePosition) {
    for (DeviceKind kind : {DeviceKind::Hmd, DeviceKind::Controller, DeviceKind::Tracker}) {
        SCOPED_TRACE(deviceKindName(kind));
        Rng rng(6);
        std::vector<DeviceInTPose> devices = adultTPose(rng);
        find(devices, kind)->pose.position.y = std::nan("");
        EXPECT_THAT(inputErrorOf([&] { identifyTrackers(devices); }), HasSubstr("position is not finite"));
    }
}

}  // namespace
}  // namespace fa
