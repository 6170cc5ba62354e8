// The movements: standing with sway, the T-pose, arm circles (§3.2.1), head rotations
// (§3.2.2), straight-leg swings on one leg (2c) and a walk of a few steps (§3.4). Each gives
// the body's state some seconds after it began; LiveUser eases from one into the next.
#include "cohort_internal.h"

namespace fa::cohort::detail {

const double kTorsoFollowsHead = 0.01;

namespace {

constexpr double kStepSeconds = 0.55;   // one step of the walk
constexpr double kSwingSeconds = 0.42;  // the stepping foot in the air
constexpr double kStepLength = 0.38;    // at most, metres

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Postural sway: two slow sines per horizontal axis (facing frame, +Z behind).
Vec3 sway(const Person& p, double t) {
    const double a = p.swayMm * 1e-3;
    const double w0 = 2.0 * kPi * p.swayHz[0], w1 = 2.0 * kPi * p.swayHz[1];
    return {a * (0.6 * std::sin(w0 * t + p.swayPhase[0]) + 0.4 * std::sin(w1 * t + p.swayPhase[1])),
            0.0,
            a * (0.6 * std::sin(1.13 * w0 * t + p.swayPhase[2]) +
                 0.4 * std::sin(0.87 * w1 * t + p.swayPhase[3]))};
}

ArmState armDown(int side) {
    const double s = sideSign(side);
    const Vec3 d = glm::normalize(Vec3(s * 0.12, -1.0, -0.06));
    return {shortestArc(Vec3(s, 0, 0), d), radians(12.0), Quat(1, 0, 0, 0)};
}

Vec3 tposeDirection(const Person& p, int side) {
    const double e = radians(p.tposeElevationDeg), f = radians(p.tposeForwardDeg);
    return {sideSign(side) * std::cos(e) * std::cos(f), std::sin(e), -std::cos(e) * std::sin(f)};
}

ArmState armT(const Person& p, int side) {
    return {shortestArc(Vec3(sideSign(side), 0, 0), tposeDirection(p, side)),
            radians(p.tposeElbowDeg), Quat(1, 0, 0, 0)};
}

// Hands on the hips: the wrist on the iliac crest, the elbow out and back (two-bone IK).
ArmState armOnHip(const Person& p, int side) {
    const double s = sideSign(side);
    const double k = p.stature / 1.75;
    const double u = p.upperArm[side], f = p.forearm[side];
    const Vec3 out(s, 0, 0);
    const Vec3 shoulder(s * p.rightShoulderInChest.x, p.rightShoulderInChest.y,
                        p.rightShoulderInChest.z);
    const Vec3 target(s * (0.5 * p.hipWidth + 0.07 * k), 0.07 * k - p.spineBase, 0.01 * k);
    const double dist = std::clamp(glm::length(target - shoulder), std::abs(u - f) + 0.02,
                                   0.98 * (u + f));
    const double elbow =
        std::acos(std::clamp((dist * dist - u * u - f * f) / (2.0 * u * f), -1.0, 1.0));
    const Vec3 wristLocal = u * out + f * (std::cos(elbow) * out + std::sin(elbow) * Vec3(0, 0, -1));
    const Vec3 axis = glm::normalize(target - shoulder);
    const Quat base = shortestArc(wristLocal, axis);
    Vec3 e = base * out;
    const Vec3 prefer = glm::normalize(Vec3(s, 0, 0.7));
    e -= glm::dot(e, axis) * axis;
    const Vec3 q = prefer - glm::dot(prefer, axis) * axis;
    const double turn = std::atan2(glm::dot(glm::cross(e, q), axis), glm::dot(e, q));
    return {glm::normalize(axisAngle(axis, turn) * base), elbow,
            axisAngle(Vec3(0, 0, 1), s * radians(-20.0))};
}

// Standing on both feet: pelvis over the stance with sway, knees near straight.
BodyState standing(const Person& p, const Stance& stance, double t, double slack = 0.0015) {
    BodyState b;
    const Quat facing = yawRotation(stance.yaw);
    const Vec3 sw = sway(p, t);
    // The pelvis rolls and pitches a little with the sway (about half a degree at most).
    b.pelvisRotation = glm::normalize(facing * axisAngle(Vec3(0, 0, 1), 1.2 * sw.x) *
                                      axisAngle(Vec3(1, 0, 0), -1.0 * sw.z));
    b.spine = axisAngle(Vec3(1, 0, 0), 1.5 * sw.z);
    Vec3 pelvis = Vec3(stance.x, 0, stance.z) + facing * sw;
    for (int side : {kLeft, kRight}) b.legs[side] = stance.feet[side];
    pelvis.y = pelvisHeight(p, pelvis, b.pelvisRotation,
                            {stance.feet[0].ankle, stance.feet[1].ankle}, {true, true}, slack);
    b.pelvis = pelvis;
    b.head = axisAngle(Vec3(1, 0, 0), radians(p.headPitchDeg));
    for (int side : {kLeft, kRight}) b.arms[side] = armDown(side);
    return b;
}

void armCircles(const Person& p, const Style& st, double tau, BodyState& b) {
    const double growth = st.circleSeconds > 0 ? clamp01(tau / st.circleSeconds) : 1.0;
    const double ramp = smoothstep(tau / 1.5);
    // Nobody draws perfect circles: the size wanders by about a tenth, slowly, and the
    // circle is a little oval (wider one way than the other, by the person).
    const double wander = 1.0 + 0.07 * std::sin(2.0 * kPi * 0.07 * tau + p.swayPhase[1]) +
                          0.04 * std::sin(2.0 * kPi * 0.19 * tau + p.swayPhase[3]);
    const double cone = ramp * wander *
                        radians(st.circleStartDeg + (st.circleEndDeg - st.circleStartDeg) * growth);
    const double oval = 1.0 + 0.1 * std::sin(p.swayPhase[0]);
    const double dir = st.circleForward ? 1.0 : -1.0;
    const double psi =
        dir * (2.0 * kPi * st.circleHz * tau + 0.15 * std::sin(2.0 * kPi * 0.11 * tau + p.swayPhase[2]));
    for (int side : {kLeft, kRight}) {
        const Vec3 c = tposeDirection(p, side);
        const Vec3 up = glm::normalize(Vec3(0, 1, 0) - c.y * c);
        const Vec3 fwd = glm::normalize(glm::cross(up, c) * sideSign(side));
        const Vec3 d = glm::normalize(std::cos(cone) * c +
                                      std::sin(cone) * (oval * std::cos(psi) * up + std::sin(psi) * fwd / oval));
        b.arms[side] = {shortestArc(Vec3(sideSign(side), 0, 0), d),
                        radians(st.elbowBendDeg) * (1.0 + 0.08 * std::sin(2.0 * kPi * 0.2 * tau)),
                        Quat(1, 0, 0, 0)};
    }
}

void headRotations(const Person& p, const Style& st, double tau, BodyState& b) {
    if (st.headMoves.empty() || st.headSeconds <= 0) return;
    const double part = st.headSeconds / double(st.headMoves.size());
    const double cycle = std::fmod(tau, st.headSeconds);
    const auto index = std::min(st.headMoves.size() - 1, std::size_t(cycle / part));
    const double ts = cycle - double(index) * part;
    const double envelope = smoothstep(ts / 0.8) * smoothstep((part - ts) / 0.8);
    const double a = radians(st.headAmplitudeDeg) * envelope;
    const double phase = 2.0 * kPi * st.headHz * ts;
    double yaw = 0, pitch = 0, roll = 0;
    switch (st.headMoves[index]) {
        case HeadMove::Nod: pitch = a * std::sin(phase); break;
        case HeadMove::Shake: yaw = a * std::sin(phase); break;
        case HeadMove::Tilt: roll = a * std::sin(phase); break;
        case HeadMove::Circle:
            pitch = 0.8 * a * std::sin(phase);
            roll = 0.8 * a * std::cos(phase);
            break;
    }
    b.head = axisAngle(Vec3(1, 0, 0), radians(p.headPitchDeg)) * axisAngle(Vec3(0, 1, 0), yaw) *
             axisAngle(Vec3(1, 0, 0), pitch) * axisAngle(Vec3(0, 0, 1), roll);
    // The torso follows the head a little (a 40 degree nod moves the neck pivot ~3 mm).
    const double k = kTorsoFollowsHead;
    b.spine = b.spine * axisAngle(Vec3(0, 1, 0), k * yaw) * axisAngle(Vec3(1, 0, 0), k * pitch) *
              axisAngle(Vec3(0, 0, 1), k * roll);
}

// Hip flexion (+ forward) and abduction (>= 0, outward) of the swinging leg.
void legAngles(const Style& st, double tp, double& flexion, double& abduction) {
    flexion = abduction = 0;
    const double T = st.legSeconds;
    if (tp <= 0 || tp >= T) return;
    const double sideStart = st.legCircles ? 0.4 * T : 0.55 * T;
    const double circleStart = st.legCircles ? 0.7 * T : T;
    double start = 0, end = sideStart;
    if (tp >= circleStart) start = circleStart, end = T;
    else if (tp >= sideStart) start = sideStart, end = circleStart;
    const double ts = tp - start, len = end - start;
    const double envelope = smoothstep(ts / 0.5) * smoothstep((len - ts) / 0.5);
    const double phase = 2.0 * kPi * st.legHz * ts;
    const double fwd = radians(st.legForwardDeg), back = radians(st.legBackDeg);
    const double side = radians(st.legSideDeg);
    if (start == 0) {
        const double v = std::sin(phase);
        flexion = envelope * (v > 0 ? fwd : back) * v;
    } else if (start == sideStart) {
        abduction = envelope * side * 0.5 * (1.0 - std::cos(phase));
    } else {
        flexion = envelope * 0.6 * std::min(fwd, back) * std::sin(phase);
        abduction = envelope * side * 0.35 * (1.0 - std::cos(phase));
    }
}

BodyState legSwing(const Person& p, const Style& st, const Activity& a, double tau, double t) {
    BodyState b = standing(p, a.stance, t);
    const int sw = a.side, stand = 1 - a.side;
    const double s = sideSign(sw);
    const double tp = tau - p.easeSeconds;
    double flexion, abduction;
    legAngles(st, tp, flexion, abduction);
    const Quat facing = yawRotation(a.stance.yaw);
    // Weight over the standing foot, swaying a little, the pelvis going back as the leg goes
    // forward; the swing side hikes so the straight leg clears the floor.
    const double A = st.standingSway;
    const Vec3 ankle = a.stance.feet[stand].ankle;
    const Vec3 offset(-sideSign(stand) * 0.25 * p.hipWidth +
                          A * (0.7 * std::sin(2.0 * kPi * 0.35 * tau + p.swayPhase[0]) +
                               0.3 * std::sin(2.0 * kPi * 1.1 * tau)),
                      0.0,
                      -p.ankleBehindHip + 0.6 * A * std::sin(2.0 * kPi * 0.27 * tau + p.swayPhase[3]) +
                          0.015 * std::sin(flexion));
    Vec3 pelvis = Vec3(ankle.x, 0, ankle.z) + facing * offset;
    const Quat tilt = axisAngle(Vec3(0, 0, 1), s * radians(5.0)) *
                      axisAngle(Vec3(1, 0, 0), -0.12 * flexion);
    b.pelvisRotation = glm::normalize(facing * tilt);
    b.spine = slerp(Quat(1, 0, 0, 0), glm::conjugate(tilt), 0.7);
    std::array<Vec3, 2> ankles{ankle, ankle};
    std::array<bool, 2> planted{false, false};
    planted[stand] = true;
    pelvis.y = pelvisHeight(p, pelvis, b.pelvisRotation, ankles, planted, 0.0005);
    b.pelvis = pelvis;
    // The swinging leg, straight, the foot rigid on it.
    const Quat leg = axisAngle(Vec3(0, 0, 1), s * abduction) * axisAngle(Vec3(1, 0, 0), flexion);
    const Quat footRest = yawRotation(-s * radians(p.toeOutDeg)) * axisAngle(Vec3(1, 0, 0), radians(-10.0));
    const Vec3 hip = pelvis + b.pelvisRotation * Vec3(0.5 * s * p.hipWidth, 0, 0);
    b.legs[sw].ankle = hip + b.pelvisRotation * (leg * Vec3(0, -p.legLength(), 0));
    b.legs[sw].foot = glm::normalize(b.pelvisRotation * leg * footRest);
    for (int side : {kLeft, kRight}) b.arms[side] = armOnHip(p, side);
    return b;
}

struct StepPlan {
    int steps = 2;
    int lead = kLeft;
};

StepPlan planSteps(const Stance& from, const Stance& to) {
    const Vec3 delta(to.x - from.x, 0, to.z - from.z);
    const double dist = glm::length(delta);
    StepPlan plan;
    plan.steps = std::max(2, int(std::ceil(dist / kStepLength)) + 1);
    const double lateral = glm::dot(delta, yawRotation(from.yaw) * Vec3(1, 0, 0));
    plan.lead = (std::abs(lateral) > 0.5 * dist && lateral > 0) ? kRight : kLeft;
    return plan;
}

BodyState walk(const Person& p, const Activity& a, double tau, double t) {
    const StepPlan plan = planSteps(a.stance, a.to);
    const double t0 = p.easeSeconds;
    const double prog = smoothstep((tau - t0) / (plan.steps * kStepSeconds));
    const double turn = wrapAngle(a.to.yaw - a.stance.yaw);
    std::array<Vec3, 2> floor{a.stance.feet[0].ankle, a.stance.feet[1].ankle};
    std::array<Vec3, 2> ankle = floor;
    std::array<Quat, 2> foot{a.stance.feet[0].foot, a.stance.feet[1].foot};
    for (int j = 0; j < plan.steps; ++j) {
        const int f = (plan.lead + j) % 2;
        const double start = t0 + j * kStepSeconds;
        if (tau <= start) break;
        const double lambda = std::min(1.0, double(j + 1) / double(plan.steps - 1));
        const Stance dest = stanceAt(p, a.stance.x + (a.to.x - a.stance.x) * lambda,
                                     a.stance.z + (a.to.z - a.stance.z) * lambda,
                                     a.stance.yaw + turn * lambda);
        const double u = smoothstep((tau - start) / kSwingSeconds);
        floor[f] = glm::mix(floor[f], dest.feet[f].ankle, u);
        ankle[f] = floor[f] + Vec3(0, 0.07 * std::sin(kPi * u), 0);
        foot[f] = slerp(foot[f], dest.feet[f].foot, u);
    }
    const Vec3 fromMid = 0.5 * (a.stance.feet[0].ankle + a.stance.feet[1].ankle);
    const Vec3 toMid = 0.5 * (a.to.feet[0].ankle + a.to.feet[1].ankle);
    const Vec3 offset = glm::mix(Vec3(a.stance.x, 0, a.stance.z) - fromMid,
                                 Vec3(a.to.x, 0, a.to.z) - toMid, prog);
    Vec3 pelvis = 0.5 * (floor[0] + floor[1]) + offset;
    BodyState b;
    b.pelvisRotation = yawRotation(a.stance.yaw + turn * prog);
    pelvis.y = pelvisHeight(p, pelvis, b.pelvisRotation, floor, {true, true},
                            0.0015 + 0.012 * std::sin(kPi * prog));
    b.pelvis = pelvis;
    b.head = axisAngle(Vec3(1, 0, 0), radians(p.headPitchDeg));
    const double armSwing = radians(8.0) * std::sin(kPi * prog) *
                            std::sin(kPi * std::max(0.0, tau - t0) / kStepSeconds);
    for (int side : {kLeft, kRight}) {
        b.arms[side] = armDown(side);
        b.arms[side].upper = axisAngle(Vec3(1, 0, 0), sideSign(side) * armSwing) * b.arms[side].upper;
        b.legs[side] = {ankle[side], foot[side]};
    }
    (void)t;
    return b;
}

}  // namespace

double walkDuration(const Stance& from, const Stance& to) {
    // The ease in, the steps, and a moment to settle (the person's ease is at most 1.2 s).
    return 1.2 + planSteps(from, to).steps * kStepSeconds + 0.5;
}

BodyState perform(const Person& p, const Style& st, const Activity& a, double tau, double t) {
    switch (a.kind) {
        case ActivityKind::Stand:
        case ActivityKind::Done:
            return standing(p, a.stance, t);
        case ActivityKind::TPose: {
            BodyState b = standing(p, a.stance, t);
            for (int side : {kLeft, kRight}) b.arms[side] = armT(p, side);
            return b;
        }
        case ActivityKind::ArmCircles: {
            BodyState b = standing(p, a.stance, t);
            armCircles(p, st, tau, b);
            return b;
        }
        case ActivityKind::HeadRotations: {
            BodyState b = standing(p, a.stance, t);
            headRotations(p, st, tau, b);
            return b;
        }
        case ActivityKind::LegSwing:
            return legSwing(p, st, a, tau, t);
        case ActivityKind::Walk: {
            // After the last step the person settles into standing (with sway) at the spot.
            const double stepsEnd = p.easeSeconds + planSteps(a.stance, a.to).steps * kStepSeconds;
            if (tau <= stepsEnd) return walk(p, a, tau, t);
            return blend(walk(p, a, tau, t), standing(p, a.to, t), smoothstep((tau - stepsEnd) / 0.5));
        }
    }
    return standing(p, a.stance, t);
}

}  // namespace fa::cohort::detail
