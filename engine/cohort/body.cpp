// The kinematic skeleton: pelvis, lumbar pivot and chest, shoulder girdles, arms, the neck
// pivot carrying the head and HMD, hips, knees by two-bone IK, ankles and feet; and where the
// six devices sit on it.
#include "cohort_internal.h"

namespace fa::cohort::detail {

// The cohort's controller model: the wrist point in the grip frame. Held in a fist with the
// arm out to the side, palm down, the grip's -Z points forward and its +Y along the arm away
// from the body for either hand, so the wrist is toward -Y, a little behind the grip centre.
const Vec3 kWristOffset{0.0, -0.072, 0.028};

Vec3 headRotationCentre(const Skeleton& sk) {
    return (sk.joints.neck + kTorsoFollowsHead * sk.lumbar) / (1.0 + kTorsoFollowsHead);
}

Quat slerp(Quat a, Quat b, double w) {
    if (glm::dot(a, b) < 0.0) b = -b;
    const double d = std::min(1.0, glm::dot(a, b));
    if (d > 0.9995) return glm::normalize(a * (1.0 - w) + b * w);
    const double theta = std::acos(d);
    const double s = std::sin(theta);
    return glm::normalize(a * (std::sin((1.0 - w) * theta) / s) + b * (std::sin(w * theta) / s));
}

BodyState blend(const BodyState& a, const BodyState& b, double w) {
    if (w <= 0.0) return a;
    if (w >= 1.0) return b;
    BodyState r;
    r.pelvis = glm::mix(a.pelvis, b.pelvis, w);
    r.pelvisRotation = slerp(a.pelvisRotation, b.pelvisRotation, w);
    r.spine = slerp(a.spine, b.spine, w);
    r.head = slerp(a.head, b.head, w);
    for (int side : {kLeft, kRight}) {
        r.arms[side].upper = slerp(a.arms[side].upper, b.arms[side].upper, w);
        r.arms[side].elbow = a.arms[side].elbow + (b.arms[side].elbow - a.arms[side].elbow) * w;
        r.arms[side].hand = slerp(a.arms[side].hand, b.arms[side].hand, w);
        r.legs[side].ankle = glm::mix(a.legs[side].ankle, b.legs[side].ankle, w);
        r.legs[side].foot = slerp(a.legs[side].foot, b.legs[side].foot, w);
    }
    return r;
}

Vec3 girdleOffset(const Style& style, const Vec3& d) {
    // Scapular elevation starts once the arm passes about 30 degrees below level and is full
    // with the arm straight up; smooth (C1) in the arm's direction.
    const double raised = smoothstep((d.y + 0.5) / 1.5);
    const double forward = smoothstep((-d.z + 0.5) / 1.5);
    switch (style.girdle) {
        case GirdleMotion::Rises:
            return {0.0, style.girdleRise * raised, 0.0};
        case GirdleMotion::RisesAndForward:
            return {0.0, style.girdleRise * raised, -style.girdleForward * forward};
        case GirdleMotion::Still:
            return {0.0, std::min(style.girdleRise, 0.0015) * raised,
                    -std::min(style.girdleForward, 0.0005) * forward};
    }
    return Vec3(0.0);
}

namespace {

// The grip frame in the forearm's reference frame (arm out to the side, palm down).
Quat gripReference(int side) {
    const double s = sideSign(side);
    const glm::dmat3 m(Vec3(0, -s, 0), Vec3(s, 0, 0), Vec3(0, 0, 1));  // columns X, Y, Z
    return glm::normalize(glm::quat_cast(m));
}

// Two-bone IK for the leg: the knee in the plane of hip, ankle and the pole (forward).
void solveLeg(const Vec3& hip, const Vec3& target, double l1, double l2, const Vec3& pole,
              Vec3& outKnee, Vec3& outAnkle) {
    Vec3 toTarget = target - hip;
    double dist = glm::length(toTarget);
    const Vec3 dir = dist > 1e-9 ? toTarget / dist : Vec3(0, -1, 0);
    dist = std::clamp(dist, std::abs(l1 - l2) + 1e-6, l1 + l2);
    const double cosHip = std::clamp((l1 * l1 + dist * dist - l2 * l2) / (2.0 * l1 * dist), -1.0, 1.0);
    Vec3 perp = pole - glm::dot(pole, dir) * dir;
    const double perpLength = glm::length(perp);
    perp = perpLength > 1e-9 ? perp / perpLength : Vec3(0, 0, -1);
    const double sinHip = std::sqrt(std::max(0.0, 1.0 - cosHip * cosHip));
    outKnee = hip + l1 * (cosHip * dir + sinHip * perp);
    outAnkle = hip + dist * dir;
}

}  // namespace

Skeleton solveSkeleton(const Person& person, const Style& style, const BodyState& body) {
    Skeleton sk;
    Joints& j = sk.joints;
    const Quat& pelvisRotation = body.pelvisRotation;
    sk.pelvis = {body.pelvis, pelvisRotation};
    j.pelvis = body.pelvis;
    sk.root = {transformPoint(sk.pelvis, person.rootTrackerInPelvis),
               glm::normalize(pelvisRotation * person.rootTrackerRotation)};

    // Chest: about the lumbar pivot.
    const Pose chest{transformPoint(sk.pelvis, Vec3(0, person.spineBase, 0)),
                     glm::normalize(pelvisRotation * body.spine)};
    sk.lumbar = chest.position;
    j.neck = transformPoint(chest, person.neckInChest);
    const Quat head = glm::normalize(chest.rotation * body.head);
    sk.hmd.position =
        j.neck + head * Vec3(person.hmdLateral, person.neckBelowEyes, -person.neckBehindEyes);
    sk.hmd.rotation = glm::normalize(head * person.hmdOnHead);

    for (int side : {kLeft, kRight}) {
        const double s = sideSign(side);
        const Vec3 out(s, 0, 0);
        const ArmState& arm = body.arms[side];
        const Vec3 direction = arm.upper * out;  // chest frame
        const Vec3 shoulderLocal = Vec3(s * person.rightShoulderInChest.x,
                                        person.rightShoulderInChest.y,
                                        person.rightShoulderInChest.z) +
                                   girdleOffset(style, direction);
        j.shoulders[side] = transformPoint(chest, shoulderLocal);
        j.shouldersAtRest[side] = transformPoint(chest, shoulderLocal - girdleOffset(style, direction));
        const Quat upper = chest.rotation * arm.upper;
        j.elbows[side] = j.shoulders[side] + upper * (person.upperArm[side] * out);
        const Quat fore = glm::normalize(upper * axisAngle(Vec3(0, s, 0), arm.elbow));
        j.wrists[side] = j.elbows[side] + fore * (person.forearm[side] * out);
        // The controller sits so that its wrist point is exactly at the wrist.
        const Quat grip =
            glm::normalize(fore * gripReference(side) * person.gripInHand[side] * arm.hand);
        sk.controllers[side] = {j.wrists[side] - grip * kWristOffset, grip};

        j.hips[side] = transformPoint(sk.pelvis, Vec3(0.5 * s * person.hipWidth, 0, 0));
        const LegState& leg = body.legs[side];
        const Vec3 pole = leg.foot * Vec3(0, 0, -1) + pelvisRotation * Vec3(0, 0, -1);
        solveLeg(j.hips[side], leg.ankle, person.thighLength, person.shankLength, pole,
                 j.knees[side], j.ankles[side]);
        const Pose foot{j.ankles[side], leg.foot};
        sk.footTrackers[side] = {transformPoint(foot, person.footTrackerInFoot[side]),
                                 glm::normalize(leg.foot * person.footTrackerRotation[side])};
    }
    return sk;
}

}  // namespace fa::cohort::detail
