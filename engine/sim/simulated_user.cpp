#include "simulated_user.h"

#include <algorithm>
#include <cmath>

namespace fa {

Quat yawRotation(double yaw) { return glm::angleAxis(yaw, Vec3(0, 1, 0)); }

namespace {

// A frame whose -Z is `forward` and whose +Y leans toward `upHint`.
Quat lookRotation(const Vec3& forward, Vec3 upHint, const Vec3& fallbackHint) {
    const Vec3 z = -glm::normalize(forward);
    Vec3 y = upHint - glm::dot(upHint, z) * z;
    if (glm::length(y) < 1e-3) y = fallbackHint - glm::dot(fallbackHint, z) * z;
    y = glm::normalize(y);
    const Vec3 x = glm::cross(y, z);
    return glm::normalize(glm::quat_cast(glm::dmat3(x, y, z)));
}

// Two-bone chain from `root` toward `target` with bone lengths a, b; the middle joint bends
// toward `pole`. Returns the middle joint; out_end is where the end actually lands (short of
// the target when it is out of reach).
Vec3 twoBone(const Vec3& root, const Vec3& target, double a, double b, const Vec3& pole, Vec3& out_end) {
    Vec3 toTarget = target - root;
    double d = glm::length(toTarget);
    const Vec3 u = d > 1e-9 ? toTarget / d : Vec3(0, -1, 0);
    d = std::clamp(d, std::abs(a - b) + 1e-6, a + b - 1e-9);
    const double cosA = std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0);
    Vec3 w = pole - glm::dot(pole, u) * u;
    w = glm::length(w) > 1e-9 ? glm::normalize(w) : glm::normalize(glm::cross(u, Vec3(1, 0, 0)));
    const Vec3 middle = root + a * (cosA * u + std::sqrt(1 - cosA * cosA) * w);
    out_end = root + d * u;
    return middle;
}

// The frames the legs and arms hang from, once the trunk is placed.
struct Trunk {
    double s;            // for the small anatomical offsets: the eye height over 1.62 m
    Vec3 origin;         // the body's place on the stage
    Quat stageRot;       // and its yaw
    Quat rp, rt;         // the pelvis's and the torso's rotations, stage space
    Vec3 spine;          // the lumbar joint the torso turns about
    double toShoulders;  // from it up to the shoulders, metres
    Vec3 stage(const Vec3& bodyPoint) const { return origin + stageRot * bodyPoint; }
};

// The pelvis, and the torso turning about the lumbar spine, with the head on it: the hips, the
// spine's joints, the head, the root tracker and the HMD.
Trunk placeTrunk(const SimulatedBody& body, const SimBodyState& st, SimJoints& j, SimDevices& dev) {
    Trunk t;
    t.s = body.eyeHeight / 1.62;
    t.origin = st.origin;
    t.stageRot = yawRotation(st.yaw);
    const double s = t.s;
    t.rp = t.stageRot * st.pelvisRotation;
    const Quat& rp = t.rp;
    const Vec3 pelvis = t.stage(Vec3(0, body.hipHeight, 0) + st.pelvisOffset);
    j.hips = pelvis + rp * Vec3(0, 0.05 * s, 0);
    for (int side = 0; side < 2; ++side)
        j.upperLeg[side] = pelvis + rp * Vec3((side ? 0.5 : -0.5) * body.hipWidth, 0, 0);
    dev.root = {pelvis + rp * body.rootTracker, rp * yawRotation(3.14159265358979323846)};

    const double lumbar = 0.10 * s;
    t.rt = rp * st.torsoRotation;
    const Quat& rt = t.rt;
    t.spine = pelvis + rp * Vec3(0, lumbar, 0);
    t.toShoulders = body.shoulderHeight - body.hipHeight - lumbar;
    const Vec3& spine = t.spine;
    const double toShoulders = t.toShoulders;
    j.spine = spine;
    j.chest = spine + rt * Vec3(0, 0.40 * toShoulders, 0);
    j.upperChest = spine + rt * Vec3(0, 0.72 * toShoulders, 0);
    j.neck = spine + rt * Vec3(0, toShoulders + 0.03 * s, 0.01 * s);
    const double toPivot = body.eyeHeight - body.neckBelowEyes - body.hipHeight - lumbar;
    j.head = spine + rt * Vec3(0, toPivot, 0);
    const Quat rh = rt * st.headRotation;
    dev.hmd = {j.head + rh * Vec3(0, body.neckBelowEyes, -body.neckBehindEyes), rh};
    return t;
}

// A leg from its hip joint: planted (the ankle where the state puts it, the knee toward the
// foot's forward) or swinging (the knee bent backward); the foot tracker on it.
void placeLeg(const SimulatedBody& body, const SimLeg& leg, const Trunk& t, int side, SimJoints& j, SimDevices& dev) {
    const double s = t.s;
    const double thigh = body.hipHeight - body.kneeHeight, shank = body.kneeHeight - body.ankleHeight;
    const Vec3 hip = j.upperLeg[side];
    Quat footRot;
    if (leg.planted) {
        footRot = t.stageRot * yawRotation(leg.footYaw);
        const Vec3 kneeForward = footRot * Vec3(0, 0, -1);
        Vec3 ankle;
        j.lowerLeg[side] = twoBone(hip, t.stage(leg.ankle), thigh, shank, kneeForward, ankle);
        j.foot[side] = ankle;
    } else {
        const Vec3 down = glm::normalize(leg.swing);
        const Quat swing = shortestArc(Vec3(0, -1, 0), down);
        footRot = t.rp * swing;
        j.lowerLeg[side] = hip + thigh * (t.rp * down);
        // The knee bends backward: the shank turns toward the pelvis's back.
        const Vec3 thighDir = t.rp * down;
        Vec3 back = t.rp * (swing * Vec3(0, 0, 1));
        back = glm::normalize(back - glm::dot(back, thighDir) * thighDir);
        const Vec3 shankDir = std::cos(leg.kneeFlex) * thighDir + std::sin(leg.kneeFlex) * back;
        j.foot[side] = j.lowerLeg[side] + shank * shankDir;
    }
    j.toes[side] = j.foot[side] + footRot * Vec3(0, -body.ankleHeight + 0.02 * s, -0.7 * body.footLength);
    dev.foot[side] = {j.foot[side] + footRot * body.footTracker, footRot};
}

// An arm from its shoulder (shrugging with the arm up, forward with the arm forward) to the
// wrist, resting on the thigh, reaching for a target or pointing; the controller in its hand.
void placeArm(const SimulatedBody& body, const SimArm& arm, const Trunk& t, int side, SimJoints& j, SimDevices& dev) {
    const double s = t.s;
    const Quat& rt = t.rt;
    const double sign = side ? 1.0 : -1.0;
    const double length = side ? body.armLengthRight : body.armLengthLeft;
    const double upper = body.upperArmRatio * length, fore = length - upper;
    j.shoulder[side] = t.spine + rt * Vec3(sign * 0.02 * s, t.toShoulders, -0.01 * s);

    // The shoulder shrugs with the arm up and comes forward with the arm forward.
    const Vec3 d = glm::normalize(arm.direction);
    const Vec3 rise(0, body.shoulderRise * std::max(0.0, d.y), -0.5 * body.shoulderRise * std::max(0.0, -d.z));
    const Vec3 shoulder = t.spine + rt * (Vec3(sign * 0.5 * body.shoulderWidth, t.toShoulders, 0) + rise);
    j.upperArm[side] = shoulder;

    // Elbows point back and down, and out when reaching.
    Vec3 wristTarget;
    Vec3 pole = rt * glm::normalize(Vec3(sign * (arm.reach || arm.onThigh ? 0.8 : 0.0), -0.5, 1.0));
    if (arm.onThigh) {
        // The top of the thigh, a hand's width below the hip joint, on its front.
        const Vec3 thighDir = glm::normalize(j.lowerLeg[side] - j.upperLeg[side]);
        Vec3 front = t.rp * Vec3(0, 0, -1);
        front = glm::normalize(front - glm::dot(front, thighDir) * thighDir);
        wristTarget = j.upperLeg[side] + 0.12 * s * thighDir + 0.09 * s * front;
    } else if (arm.reach) {
        wristTarget = t.stage(arm.target);
    } else {
        const double span = std::sqrt(upper * upper + fore * fore + 2 * upper * fore * std::cos(arm.elbowFlex));
        wristTarget = shoulder + span * (rt * d);
    }
    Vec3 wrist;
    j.lowerArm[side] = twoBone(shoulder, wristTarget, upper, fore, pole, wrist);
    j.hand[side] = wrist;
    const Vec3 forearm = glm::normalize(wrist - j.lowerArm[side]);
    const Quat grip = lookRotation(forearm, rt * Vec3(0, 1, 0), rt * Vec3(0, 0, 1));
    dev.controller[side] = {wrist - grip * body.wristOffset, grip};
}

}  // namespace

void solveSimulatedBody(const SimulatedBody& body, const SimBodyState& st, SimJoints& j, SimDevices& dev) {
    const Trunk trunk = placeTrunk(body, st, j, dev);
    for (int side = 0; side < 2; ++side) placeLeg(body, st.legs[side], trunk, side, j, dev);
    for (int side = 0; side < 2; ++side) placeArm(body, st.arms[side], trunk, side, j, dev);
}

}  // namespace fa
