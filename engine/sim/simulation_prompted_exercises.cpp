#include "simulation_prompted_exercises.h"

#include <algorithm>
#include <cmath>

#include "simulation_motions.h"

namespace fa {
namespace {

using namespace sim;

constexpr double kPalmAhead = 0.08;      // m: as TouchPromptSequence::palm
constexpr double kEaseSeconds = 1.5;     // free movement in and out of standing
constexpr double kBendRate = 1.2;        // per second: a full bend in under a second
constexpr double kTurnRate = 1.5;        // rad/s
constexpr double kStepRate = 0.6;        // m/s
constexpr double kComfortableReach = 0.96;  // of the arm's length: a reach never locks the elbow
constexpr double kNoTurnWithin = 0.6;    // rad either side of the home facing: reached without turning
constexpr double kNoStepWithin = 0.4;    // m from the body's origin: reached without a step

double approach(double x, double to, double maxStep) { return x + std::clamp(to - x, -maxStep, maxStep); }

Vec3 horizontal(Vec3 v) {
    v.y = 0;
    return v;
}

// Between two states of the same body: positions and directions mixed, rotations slerped.
SimBodyState blendStates(const SimBodyState& a, const SimBodyState& b, double w) {
    SimBodyState s = a;
    s.origin = glm::mix(a.origin, b.origin, w);
    s.yaw = a.yaw + w * (b.yaw - a.yaw);
    s.pelvisOffset = glm::mix(a.pelvisOffset, b.pelvisOffset, w);
    s.pelvisRotation = glm::slerp(a.pelvisRotation, b.pelvisRotation, w);
    s.torsoRotation = glm::slerp(a.torsoRotation, b.torsoRotation, w);
    s.headRotation = glm::slerp(a.headRotation, b.headRotation, w);
    for (int side = 0; side < 2; ++side) {
        s.arms[side].direction = blend(a.arms[side].direction, b.arms[side].direction, w);
        s.arms[side].elbowFlex = a.arms[side].elbowFlex + w * (b.arms[side].elbowFlex - a.arms[side].elbowFlex);
        s.legs[side].ankle = glm::mix(a.legs[side].ankle, b.legs[side].ankle, w);
    }
    return s;
}

double armLength(const SimulatedBody& b, int side) { return side ? b.armLengthRight : b.armLengthLeft; }

// Body frame of `s` (simulated_user.h) from stage space.
Vec3 toBody(const SimBodyState& s, const Vec3& stage) { return glm::inverse(yawRotation(s.yaw)) * (stage - s.origin); }

}  // namespace

Vec3 simPalm(const SimJoints& j, int side) {
    const Vec3 forearm = j.hand[side] - j.lowerArm[side];
    const double length = glm::length(forearm);
    return length > 1e-9 ? j.hand[side] + forearm * (kPalmAhead / length) : j.hand[side];
}

std::optional<Vec3> simJoint(const SimJoints& j, HumanBone bone) {
    switch (bone) {
        case HumanBone::Hips: return j.hips;
        case HumanBone::Spine: return j.spine;
        case HumanBone::Chest: return j.chest;
        case HumanBone::UpperChest: return j.upperChest;
        case HumanBone::Neck: return j.neck;
        case HumanBone::Head: return j.head;
        case HumanBone::LeftShoulder: return j.shoulder[0];
        case HumanBone::LeftUpperArm: return j.upperArm[0];
        case HumanBone::LeftLowerArm: return j.lowerArm[0];
        case HumanBone::LeftHand: return j.hand[0];
        case HumanBone::RightShoulder: return j.shoulder[1];
        case HumanBone::RightUpperArm: return j.upperArm[1];
        case HumanBone::RightLowerArm: return j.lowerArm[1];
        case HumanBone::RightHand: return j.hand[1];
        case HumanBone::LeftUpperLeg: return j.upperLeg[0];
        case HumanBone::LeftLowerLeg: return j.lowerLeg[0];
        case HumanBone::LeftFoot: return j.foot[0];
        case HumanBone::LeftToes: return j.toes[0];
        case HumanBone::RightUpperLeg: return j.upperLeg[1];
        case HumanBone::RightLowerLeg: return j.lowerLeg[1];
        case HumanBone::RightFoot: return j.foot[1];
        case HumanBone::RightToes: return j.toes[1];
        case HumanBone::LeftEye:
        case HumanBone::RightEye: return std::nullopt;
    }
    return std::nullopt;
}

SimPlacement homeAfterWalkin(const SimPlacement& calibration) {
    SimPlacement home = calibration;
    home.origin = calibration.walkinSpot + calibration.walkinMisalignment;
    home.origin.y = 0;
    home.yaw = calibration.walkinYaw;
    return home;
}

ExercisingSimUser::ExercisingSimUser(const SimulatedBody& body, const SimStyle& style, const SimPlacement& home)
    : body_(body), style_(style), home_(home) {}

void ExercisingSimUser::moveFreely(double start, double seconds) {
    freeStart_ = start;
    freeSeconds_ = std::max(0.0, seconds);
}

void ExercisingSimUser::touch(int side, HumanBone target) {
    goal_[side] = {Goal::Kind::Body, target, Vec3(0.0), false};
}

void ExercisingSimUser::reach(int side, const Vec3& point, bool trigger) {
    goal_[side] = {Goal::Kind::Point, HumanBone::Hips, point, trigger};
}

void ExercisingSimUser::rest(int side) { goal_[side] = {}; }

SimBodyState ExercisingSimUser::posture(double t, double bend, const Vec3& step, double turn) const {
    SimBodyState s = standing(body_, style_, t);
    place(s, home_);
    const double freeEnd = freeStart_ + freeSeconds_;
    if (freeSeconds_ > 0 && t > freeStart_ && t < freeEnd) {
        const double ease = std::min(kEaseSeconds, 0.5 * freeSeconds_);
        const double w = smooth(freeStart_, freeStart_ + ease, t) * (1 - smooth(freeEnd - ease, freeEnd, t));
        s = blendStates(s, scriptState(SimScript::Free, body_, style_, home_, t - freeStart_), w);
    }
    s.yaw += turn;
    s.origin += step;
    // Reaching low: the knees give and the torso comes forward over them, as in the legs
    // script's squats but bent further at the waist; the eyes stay up on the mirror.
    const double scale = body_.eyeHeight / SimulatedBody{}.eyeHeight;
    const double drop = 0.30 * scale * bend;
    s.pelvisOffset += Vec3(0, -drop, 0.35 * drop);
    s.pelvisRotation = glm::angleAxis(-0.5 * bend, Vec3(1, 0, 0)) * s.pelvisRotation;
    s.torsoRotation = glm::angleAxis(-0.7 * bend, Vec3(1, 0, 0)) * s.torsoRotation;
    s.headRotation = glm::angleAxis(0.8 * bend, Vec3(1, 0, 0)) * s.headRotation;
    return s;
}

Vec3 ExercisingSimUser::goalPoint(int side, const SimJoints& j) const {
    const Goal& g = goal_[side];
    if (g.kind == Goal::Kind::Point) return g.point;
    const std::optional<Vec3> joint = simJoint(j, g.bone);
    if (!joint) return simPalm(j, side);  // a bone the body lacks: the hand stays where it is
    // The palm rests on the skin over the joint, on the side it comes from.
    const Vec3 toShoulder = j.upperArm[side] - *joint;
    const double d = glm::length(toShoulder);
    return d > 1e-9 ? *joint + toShoulder * (kSurfaceOffset / d) : *joint;
}

double ExercisingSimUser::bendFor(int side, double t, const Vec3& step, double turn) const {
    for (int k = 0; k <= 20; ++k) {
        const double bend = 0.05 * k;
        SimJoints j;
        SimDevices d;
        solveSimulatedBody(body_, posture(t, bend, step, turn), j, d);
        const Vec3 wrist = goalPoint(side, j) - kPalmAhead * forearm_[side];
        if (glm::distance(j.upperArm[side], wrist) <= kComfortableReach * armLength(body_, side)) return bend;
    }
    return 1.0;
}

SimBodyState ExercisingSimUser::stateAt(double t) {
    const double dt = last_ ? std::max(0.0, t - *last_) : 0.0;
    last_ = t;

    // Where the body goes: a point in the room out of reach turns it and steps it toward the
    // point; a low one bends it.
    Vec3 stepTo(0.0);
    double turnTo = 0;
    for (int side = 0; side < 2; ++side) {
        if (goal_[side].kind != Goal::Kind::Point) continue;
        const Vec3 d = horizontal(goal_[side].point - home_.origin);
        const double distance = glm::length(d);
        if (distance < 1e-6) continue;
        const double facing = std::atan2(-d.x, -d.z);  // the yaw that faces the point (yaw 0 faces -Z)
        const double off = std::remainder(facing - home_.yaw, 2 * kPi);
        turnTo = off > 0 ? std::max(0.0, off - kNoTurnWithin) : std::min(0.0, off + kNoTurnWithin);
        stepTo = std::max(0.0, distance - kNoStepWithin) * (d / distance);
        break;
    }
    double bendTo = 0;
    for (int side = 0; side < 2; ++side)
        if (goal_[side].kind != Goal::Kind::None) bendTo = std::max(bendTo, bendFor(side, t, stepTo, turnTo));
    bend_ = approach(bend_, bendTo, kBendRate * dt);
    turn_ = approach(turn_, turnTo, kTurnRate * dt);
    const Vec3 towardStep = stepTo - step_;
    const double stepLeft = glm::length(towardStep);
    if (stepLeft > 1e-9) step_ += towardStep * (std::min(stepLeft, kStepRate * dt) / stepLeft);

    SimBodyState s = posture(t, bend_, step_, turn_);
    SimJoints j;
    SimDevices devices;
    solveSimulatedBody(body_, s, j, devices);
    for (int side = 0; side < 2; ++side) {
        // The palm travels from where it is toward its goal (or back to where the arm hangs),
        // quick over the distance and slowing as it arrives.
        const bool going = goal_[side].kind != Goal::Kind::None;
        const Vec3 hanging = simPalm(j, side);
        if (!going && !palm_[side]) continue;
        if (!palm_[side]) palm_[side] = hanging;
        const Vec3 to = going ? goalPoint(side, j) : hanging;
        const Vec3 left = to - *palm_[side];
        const double distance = glm::length(left);
        const double move = std::min(distance, dt * std::min(kPalmSpeed, 5.0 * distance + 0.05));
        if (distance > 1e-9) *palm_[side] += left * (move / distance);
        if (!going && glm::distance(*palm_[side], hanging) < 0.015) {
            palm_[side].reset();  // back down: the arm hangs as the posture has it
            continue;
        }
        s.arms[side].reach = true;
        s.arms[side].target = toBody(s, *palm_[side] - kPalmAhead * forearm_[side]);
        s.trigger[side] = goal_[side].kind == Goal::Kind::Point && goal_[side].trigger;
    }
    solveSimulatedBody(body_, s, j, devices);
    for (int side = 0; side < 2; ++side) {
        const Vec3 forearm = j.hand[side] - j.lowerArm[side];
        if (glm::length(forearm) > 1e-9) forearm_[side] = glm::normalize(forearm);
    }
    return s;
}

}  // namespace fa
