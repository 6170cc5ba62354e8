// Drawing a person: anthropometric proportions varied independently around the segment
// ratios of Drillis & Contini (stature H: hip ~0.50 H, shoulder ~0.80 H, arm ~0.33 H), children
// with relatively shorter legs and larger heads; devices placed a little differently each time.
#include <cstdio>

#include "cohort_internal.h"

namespace fa::cohort {

using namespace detail;

namespace {

// Knees short of straight by this much hip-to-ankle distance when standing (about 5 degrees).
constexpr double kStandingSlack = 0.0015;

Quat smallRotation(Rng& rng, double maxDeg) {
    return axisAngle(rng.unitVector(), radians(rng.uniform(-maxDeg, maxDeg)));
}

}  // namespace

Person drawPerson(std::uint64_t seed) {
    Rng rng(seed ^ 0x636f686f72747031ull);
    Person p;
    p.seed = seed;
    const bool child = rng.uniform() < 0.2;
    p.eyeHeight = child ? rng.uniform(1.26, 1.50)
                        : std::clamp(1.62 + 0.09 * rng.normal(), 1.45, 1.85);
    p.stature = p.eyeHeight + (child ? rng.uniform(0.095, 0.11) : rng.uniform(0.105, 0.125));
    const double H = p.stature;
    const double k = H / 1.75;  // scale for the head, feet and devices

    // Legs.
    p.ankleHeight = H * rng.uniform(0.038, 0.046);
    const double hipStraight = H * (rng.uniform(0.485, 0.52) - (child ? 0.02 : 0.0));
    const double leg = hipStraight - p.ankleHeight;
    p.shankLength = leg * rng.uniform(0.46, 0.52);  // knee height varies on its own
    p.thighLength = leg - p.shankLength;
    p.hipWidth = H * rng.uniform(0.085, 0.11);
    p.stanceWidth = p.hipWidth + rng.uniform(0.0, 0.12) * k;
    p.ankleBehindHip = rng.uniform(-0.01, 0.03) * k;
    p.toeOutDeg = rng.uniform(3.0, 15.0);
    p.spineBase = rng.uniform(0.08, 0.12) * k;
    {
        const double dx = 0.5 * (p.stanceWidth - p.hipWidth);
        const double dh = std::hypot(dx, p.ankleBehindHip);
        const double reach = p.legLength() - kStandingSlack;
        p.standingHipHeight = p.ankleHeight + std::sqrt(reach * reach - dh * dh);
    }
    const double chestY = p.standingHipHeight + p.spineBase;

    // Neck pivot below and behind the eyes; shoulders below it.
    p.neckBelowEyes = rng.uniform(0.10, 0.16) * k;  // the functional pivot, low in the neck
    p.neckBehindEyes = rng.uniform(0.06, 0.11) * k;
    const double neckY = p.eyeHeight - p.neckBelowEyes;
    const double shoulderForward = rng.uniform(-0.01, 0.03) * k;
    double shoulderY = H * rng.uniform(0.79, 0.82);
    shoulderY = std::min(shoulderY, neckY - 0.05 * k);
    p.rightShoulderInChest = {0.5 * H * rng.uniform(0.19, 0.235), shoulderY - chestY,
                              -shoulderForward};
    p.neckInChest = {0.0, neckY - chestY, -shoulderForward + rng.uniform(0.02, 0.05) * k};
    p.headPitchDeg = rng.uniform(-6.0, 4.0);

    // Arms: each side on its own, up to 2 cm apart.
    const double arm = H * rng.uniform(0.315, 0.35);
    const double asymmetry = rng.uniform(-0.02, 0.02);
    const double upperShare = rng.uniform(0.53, 0.59);
    for (int side : {kLeft, kRight}) {
        const double length = arm + 0.5 * sideSign(side) * asymmetry;
        const double share = upperShare + rng.uniform(-0.005, 0.005);
        p.upperArm[side] = length * share;
        p.forearm[side] = length - p.upperArm[side];
    }

    // Devices.
    p.hmdOnHead = axisAngle(Vec3(1, 0, 0), radians(rng.uniform(-6.0, 6.0))) *
                  axisAngle(Vec3(0, 1, 0), radians(rng.uniform(-1.5, 1.5))) *
                  axisAngle(Vec3(0, 0, 1), radians(rng.uniform(-1.5, 1.5)));
    p.hmdLateral = rng.uniform(-0.003, 0.003);
    p.rootTrackerInPelvis = {rng.uniform(-0.02, 0.02) * k, rng.uniform(0.04, 0.12) * k,
                             rng.uniform(0.09, 0.14) * k};
    // The puck faces backward, tilted with the lower back.
    p.rootTrackerRotation = axisAngle(Vec3(0, 1, 0), kPi) *
                            axisAngle(Vec3(1, 0, 0), radians(rng.uniform(-12.0, 12.0))) *
                            axisAngle(Vec3(0, 0, 1), radians(rng.uniform(-10.0, 10.0)));
    for (int side : {kLeft, kRight}) {
        // On the top of the foot, in front of and above the ankle joint.
        p.footTrackerInFoot[side] = {rng.uniform(-0.015, 0.015) * k, rng.uniform(0.025, 0.055) * k,
                                     -rng.uniform(0.02, 0.08) * k};
        p.footTrackerRotation[side] =
            axisAngle(Vec3(1, 0, 0), radians(-90.0 + rng.uniform(-15.0, 15.0))) *
            axisAngle(Vec3(0, 0, 1), radians(rng.uniform(-20.0, 20.0)));
        p.gripInHand[side] = smallRotation(rng, 8.0);
    }

    // Habits.
    p.tposeElevationDeg = rng.uniform(-4.0, 4.0);
    p.tposeForwardDeg = rng.uniform(-6.0, 6.0);
    p.tposeElbowDeg = rng.uniform(0.0, 4.0);
    p.swayMm = rng.uniform(2.0, 7.0);
    p.swayHz = {rng.uniform(0.1, 0.2), rng.uniform(0.25, 0.45)};
    for (double& phase : p.swayPhase) phase = rng.uniform(0.0, 2.0 * kPi);
    p.reactionSeconds = rng.uniform(0.5, 1.0);
    p.easeSeconds = rng.uniform(0.8, 1.2);

    // Anywhere in a 3 m square, facing anywhere.
    p.stageX = rng.uniform(-1.5, 1.5);
    p.stageZ = rng.uniform(-1.5, 1.5);
    p.yawDeg = rng.uniform(-180.0, 180.0);
    return p;
}

std::string Person::describe() const {
    char text[1024];
    std::snprintf(
        text, sizeof text,
        "person seed %llu: eye height %.3f m, stature %.3f m\n"
        "  shoulders %.3f m apart, %.3f m above the lumbar pivot; neck pivot %.3f m below, "
        "%.3f m behind the eyes\n"
        "  arms L %.3f (upper %.3f) R %.3f (upper %.3f) m\n"
        "  hips %.3f m apart, %.3f m high; thigh %.3f shank %.3f ankle %.3f m; stance %.3f m\n"
        "  root tracker %.3f m above, %.3f m behind the hips\n"
        "  sway %.1f mm, reaction %.2f s, ease %.2f s; at (%.2f, %.2f) facing %.0f deg",
        static_cast<unsigned long long>(seed), eyeHeight, stature,
        2.0 * rightShoulderInChest.x, rightShoulderInChest.y, neckBelowEyes, neckBehindEyes,
        armLength(kLeft), upperArm[kLeft], armLength(kRight), upperArm[kRight], hipWidth,
        standingHipHeight, thighLength, shankLength, ankleHeight, stanceWidth,
        rootTrackerInPelvis.y, rootTrackerInPelvis.z, swayMm, reactionSeconds, easeSeconds,
        stageX, stageZ, yawDeg);
    return text;
}

namespace detail {

Stance stanceAt(const Person& person, double x, double z, double yaw) {
    Stance s;
    s.x = x;
    s.z = z;
    s.yaw = yaw;
    const Quat facing = yawRotation(yaw);
    for (int side : {kLeft, kRight}) {
        const Vec3 local(0.5 * sideSign(side) * person.stanceWidth, person.ankleHeight,
                         person.ankleBehindHip);
        s.feet[side].ankle = Vec3(x, 0, z) + facing * local;
        // Toes turn outward: the left foot toward +yaw, the right toward -yaw.
        s.feet[side].foot = facing * yawRotation(-sideSign(side) * radians(person.toeOutDeg));
    }
    return s;
}

double pelvisHeight(const Person& person, const Vec3& pelvisXZ, const Quat& pelvisRotation,
                    const std::array<Vec3, 2>& ankles, const std::array<bool, 2>& planted,
                    double slack) {
    const double reach = person.legLength() - slack;
    double height = 1e9;
    for (int side : {kLeft, kRight}) {
        if (!planted[side]) continue;
        const Vec3 hip = pelvisRotation * Vec3(0.5 * sideSign(side) * person.hipWidth, 0, 0);
        const double dx = pelvisXZ.x + hip.x - ankles[side].x;
        const double dz = pelvisXZ.z + hip.z - ankles[side].z;
        const double dh2 = std::min(dx * dx + dz * dz, 0.95 * reach * reach);
        height = std::min(height, ankles[side].y + std::sqrt(reach * reach - dh2) - hip.y);
    }
    return height < 1e8 ? height : person.standingHipHeight;
}

}  // namespace detail
}  // namespace fa::cohort
