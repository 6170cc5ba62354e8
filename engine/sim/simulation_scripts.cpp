#include "simulation_scripts.h"

#include <algorithm>
#include <cmath>

#include "simulation_motions.h"

namespace fa {
namespace sim {

double smooth(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

Vec3 blend(const Vec3& a, const Vec3& b, double w) { return glm::normalize(a * (1 - w) + b * w); }

Quat pitchYaw(double pitch, double yaw) {
    return glm::angleAxis(yaw, Vec3(0, 1, 0)) * glm::angleAxis(pitch, Vec3(1, 0, 0));
}

Vec3 mirrored(const Vec3& v) { return Vec3(-v.x, v.y, v.z); }

// The right arm circling around a slightly forward, lateral axis; the left mirrors it (the
// paper's synchronous arm circles).
// How far round the circles have gone, in seconds of circling: forward, and every
// `reverseEvery` seconds back the way it came, like a triangle wave. A person slows and turns:
// within `turn` seconds of a reversal the speed goes from +1 to -1 smoothly (its integral,
// 2a (u - 2u^3 + u^4), ends where the triangle's next side begins), so the hands never leap.
double retracing(double t, double reverseEvery, double turn = 0.3) {
    const double R = reverseEvery;
    auto triangle = [&](double x) {
        const double k = std::floor(x / R);
        return static_cast<long>(k) % 2 == 0 ? x - k * R : (k + 1) * R - x;
    };
    const double n = std::round(t / R);
    if (n < 1 || std::abs(t - n * R) >= turn) return triangle(t);
    const double u = (t - (n * R - turn)) / (2 * turn);
    const double before = static_cast<long>(n - 1) % 2 == 0 ? 1.0 : -1.0;  // the side's direction
    return triangle(n * R - turn) + before * 2 * turn * (u - 2 * u * u * u + u * u * u * u);
}

Vec3 circlingArm(const SimStyle& st, double t, double sizeDeg) {
    const double tilt = st.circleTiltDeg * kDeg, elev = st.circleElevationDeg * kDeg;
    const Vec3 axis = glm::normalize(Vec3(std::cos(tilt) * std::cos(elev), std::sin(elev), -std::sin(tilt)));
    Vec3 e1 = Vec3(0, 1, 0) - axis.y * axis;
    e1 = glm::normalize(e1);
    const Vec3 e2 = glm::cross(axis, e1);
    const double phase = 2 * kPi * st.circleHz * t;
    const double theta = sizeDeg * kDeg;
    return glm::normalize(std::cos(theta) * axis + std::sin(theta) * (std::cos(phase) * e1 + std::sin(phase) * e2));
}

void setArms(SimBodyState& s, const Vec3& right, double flex) {
    s.arms[1].direction = right;
    s.arms[0].direction = mirrored(right);
    s.arms[0].elbowFlex = s.arms[1].elbowFlex = flex;
}

// Quiet standing: the body sways a few millimetres and the torso a fraction of a degree.
SimBodyState standing(const SimulatedBody& body, const SimStyle& st, double t) {
    SimBodyState s;
    const double p = st.swayPhase;
    // Knees locked: near full extension a pelvis only half a millimetre low already bends the
    // knee two centimetres forward, so the sway stays horizontal.
    s.pelvisOffset = Vec3(0.004 * std::sin(0.31 * t + p), 0.0, 0.004 * std::sin(0.23 * t + 2 * p));
    s.torsoRotation = glm::angleAxis(0.004 * std::sin(0.41 * t + p), Vec3(1, 0, 0)) *
                      glm::angleAxis(0.003 * std::sin(0.53 * t + 3 * p), Vec3(0, 0, 1));
    s.headRotation = pitchYaw(0.01 * std::sin(0.7 * t + p), 0.015 * std::sin(0.37 * t));
    for (int side = 0; side < 2; ++side) {
        const double sign = side ? 1.0 : -1.0;
        s.legs[side].planted = true;
        s.legs[side].ankle = Vec3(sign * 0.5 * body.hipWidth, body.ankleHeight, 0);
        s.legs[side].footYaw = -sign * 0.12;  // toes out a little
    }
    setArms(s, kArmDown, 0.12);
    return s;
}

void place(SimBodyState& s, const SimPlacement& place) {
    s.origin = place.origin;
    s.yaw = place.yaw;
}

// The arms from hanging to a T-pose between t0 and t1.
double raise(double t, double t0, double t1) { return smooth(t0, t1, t); }

void trigger(SimBodyState& s, const SimStyle& st, double t, double pressAt) {
    if (t >= pressAt && t < pressAt + 0.3) s.trigger[st.pressHand] = true;
}

void armCircles(SimBodyState& s, const SimStyle& st, double t, double start, double end, double reverseEvery) {
    const double local = t - start;
    if (reverseEvery <= 0) reverseEvery = (end - start) / 2;
    double size = st.circleStartDeg + (st.circleEndDeg - st.circleStartDeg) * smooth(0, st.circleGrowSeconds, local);
    size += 3.0 * std::sin(0.9 * local);                         // people do not circle evenly
    size *= smooth(0, 0.8, local) * (1 - smooth(end - start - 0.8, end - start, local));
    // Reverse halfway (a prompted user: every `reverseEvery` seconds).
    Vec3 right = circlingArm(st, retracing(local, reverseEvery), size);
    // Into and out of the circles from a T-pose (the circles' axis is not the T-pose's).
    right = blend(kArmT, right, smooth(0, 0.4, local) * (1 - smooth(end - start - 0.4, end - start, local)));
    setArms(s, right, (4.0 + 2.5 * std::sin(1.3 * local)) * kDeg);
}

void headExercise(SimBodyState& s, const SimStyle& st, double t, double start, double end, double third) {
    const bool overAgain = third > 0;  // a prompted user goes on until told
    if (!overAgain) third = (end - start) / 3;
    const double fade = smooth(0, 0.8, t - start) * (1 - smooth(end - start - 0.8, end - start, t - start));
    const double local = overAgain ? std::fmod(t - start, 3 * third) : t - start;
    double pitch = 0, yaw = 0;
    const double w = 2 * kPi / 2.0;  // one movement every two seconds
    // No one repeats a movement exactly: each nod drifts sideways, each turn up or down, and
    // the circles start small and grow.
    if (local < third) {
        pitch = st.headPitchDeg * std::sin(w * local) * (0.75 + 0.25 * std::cos(0.7 * local));
        yaw = 0.3 * st.headYawDeg * std::sin(0.45 * w * local);
    } else if (local < 2 * third) {
        const double l = local - third;
        yaw = st.headYawDeg * std::sin(w * l) * (0.8 + 0.2 * std::cos(0.6 * l));
        pitch = 0.35 * st.headPitchDeg * std::sin(0.4 * w * l + 1.0);
    } else {
        const double l = local - 2 * third;
        const double size = 0.35 + 0.65 * smooth(0, third * 0.8, l);
        pitch = size * st.headPitchDeg * std::sin(w * l);
        yaw = size * st.headYawDeg * std::cos(w * l);
    }
    // Each movement eases in and out over half a second, so one ends with the head level and
    // facing ahead where the next begins: a head does not snap 20 degrees in a frame.
    const double inThird = std::fmod(local, third);
    const double ends = smooth(0, 0.5, inThird) * (1 - smooth(third - 0.5, third, inThird));
    s.headRotation = s.headRotation * pitchYaw(fade * ends * pitch * kDeg, fade * ends * yaw * kDeg);
}

// Standing on one leg, the other swings straight: forward and back, out to the side, circles.
void legSwing(SimBodyState& s, const SimulatedBody& body, const SimStyle& st, double t, double start,
              double end, int side, double third) {
    const double sign = side ? 1.0 : -1.0;
    const double local = t - start, span = end - start;
    const double onOneLeg = smooth(0, 0.8, local) * (1 - smooth(span - 0.8, span, local));
    // Weight over the stance foot, the swing hip hiked a little.
    s.pelvisOffset.x += -sign * 0.45 * body.hipWidth * onOneLeg;
    s.pelvisRotation = glm::angleAxis(sign * 0.03 * onOneLeg, Vec3(0, 0, 1)) * s.pelvisRotation;
    // The script's swings fit its span; a prompted user goes on with them, over again, until told.
    const bool overAgain = third > 0;
    if (!overAgain) third = (span - 1.6) / 3;
    double l = local - 0.8;
    if (overAgain && l > 0) l = std::fmod(l, 3 * third);
    // Whole swings in each third (about 1.6 s each, circles 1.8 s), so each movement ends where
    // the next begins, the leg hanging: a leg does not leap from one to the next.
    auto period = [&](double about) { return third / std::max(1.0, std::round(third / about)); };
    double forward = 0, out = 0, cone = 0, phase = 0;
    if (l < third) forward = st.legSwingDeg * std::sin(2 * kPi * l / period(1.6));
    else if (l < 2 * third) out = 0.5 * st.legAbductDeg * (1 - std::cos(2 * kPi * (l - third) / period(1.6)));
    else { cone = 20; phase = 2 * kPi * (l - 2 * third) / period(1.8); }
    forward += cone * std::sin(phase);
    out += cone * (1 - std::cos(phase)) * 0.5;
    const double fade = smooth(0.3, 1.0, local) * (1 - smooth(span - 1.0, span - 0.3, local));
    Vec3 dir = glm::angleAxis(fade * forward * kDeg, Vec3(1, 0, 0)) * Vec3(0, -1, 0);
    dir = glm::angleAxis(sign * fade * out * kDeg, Vec3(0, 0, 1)) * dir;
    if (local > 0.3 && local < span - 0.3) {
        SimLeg& leg = s.legs[side];
        leg.planted = false;
        leg.swing = dir;
        leg.kneeFlex = 0.04;  // "straight", as straight as a person holds it
    }
    s.arms[0].direction = mirrored(kArmDown);
    s.arms[1].direction = kArmDown;
}

// Walks from the calibration place to the walk-in spot: alternating steps, the body turning to
// the spot's facing, knees bending through the feet's two-bone chains.
void walk(SimBodyState& s, const SimulatedBody& body, const SimPlacement& p, double t, double start, double end) {
    const double u = smooth(start, end, t);
    const Vec3 from = p.origin, to = p.walkinSpot + p.walkinMisalignment;
    s.origin = from + (to - from) * u;
    s.yaw = p.yaw + (p.walkinYaw - p.yaw) * u;
    const int steps = 6;
    const double stepTime = (end - start) / steps;
    const Quat bodyInverse = glm::conjugate(yawRotation(s.yaw));
    for (int side = 0; side < 2; ++side) {
        const double sign = side ? 1.0 : -1.0;
        // Foot `side` moves during steps j = side, side + 2, ...: from where its last step put
        // it to where the body will be at the end of the next step (the last steps: the spot),
        // so each step starts where the one before ended.
        const double local = (t - start) / stepTime;
        const int k = static_cast<int>(std::floor((local - side) / 2.0));
        const int j = 2 * k + side;
        const double stepBegin = start + j * stepTime;
        const double phase = std::clamp((t - stepBegin) / stepTime, 0.0, 1.0);
        auto plantAt = [&](double when) {
            const double w = smooth(start, end, std::clamp(when, start, end));
            const Vec3 origin = from + (to - from) * w;
            const double yaw = p.yaw + (p.walkinYaw - p.yaw) * w;
            return origin + yawRotation(yaw) * Vec3(sign * 0.5 * body.hipWidth, body.ankleHeight, 0);
        };
        auto plantAfter = [&](int step) { return plantAt(step < 0 ? start : start + (step + 2) * stepTime); };
        const Vec3 a = plantAfter(j - 2), b = plantAfter(j);
        Vec3 foot = a + (b - a) * smooth(0, 1, phase);
        foot.y += 0.06 * std::sin(kPi * phase) * (t < end ? 1.0 : 0.0);
        s.legs[side].planted = true;
        s.legs[side].ankle = bodyInverse * (foot - s.origin);
        s.legs[side].footYaw = -sign * 0.12;
    }
    s.pelvisOffset.y -= 0.025 * std::sin(kPi * smooth(start, start + 0.5, t)) * (1 - smooth(end - 0.5, end, t)) +
                        0.01 * std::abs(std::sin(kPi * (t - start) / stepTime));
    const double swingArms = 0.15 * std::sin(kPi * (t - start) / stepTime);
    s.arms[1].direction = glm::normalize(kArmDown + Vec3(0, 0, swingArms));
    s.arms[0].direction = mirrored(glm::normalize(kArmDown + Vec3(0, 0, -swingArms)));
}

}  // namespace sim

namespace {

using namespace sim;
const CalibrationTimeline kCal;

SimBodyState calibrationScript(const SimulatedBody& body, const SimStyle& st, const SimPlacement& p, double t) {
    SimBodyState s = standing(body, st, t);
    place(s, p);
    if (t < kCal.armCirclesStart) {
        setArms(s, blend(kArmDown, kArmT, raise(t, 1.0, 2.0)), 0.05);
        trigger(s, st, t, kCal.tposePress);
    } else if (t < kCal.armCirclesEnd) {
        armCircles(s, st, t, kCal.armCirclesStart, kCal.armCirclesEnd);
    } else if (t < kCal.leftLegStart) {
        setArms(s, blend(kArmT, kArmDown, raise(t, kCal.armCirclesEnd, kCal.headStart)), 0.1);
        if (t >= kCal.headStart) headExercise(s, st, t, kCal.headStart, kCal.headEnd);
    } else if (t < kCal.walkStart) {
        if (t < kCal.leftLegEnd) legSwing(s, body, st, t, kCal.leftLegStart, kCal.leftLegEnd, 0);
        else if (t >= kCal.rightLegStart && t < kCal.rightLegEnd)
            legSwing(s, body, st, t, kCal.rightLegStart, kCal.rightLegEnd, 1);
    } else if (t < kCal.walkEnd) {
        walk(s, body, p, t, kCal.walkStart, kCal.walkEnd);
    } else {
        s.origin = p.walkinSpot + p.walkinMisalignment;
        s.yaw = p.walkinYaw;
        // From the walk's hanging arms (standing's elbows) into the T-pose: a hanging forearm
        // nearly along the torso turns the grip a lot for a little bend, so the bend eases too.
        const double up = raise(t, kCal.walkEnd, kCal.walkEnd + 1.0);
        setArms(s, blend(kArmDown, kArmT, up), 0.12 + (0.05 - 0.12) * up);
        trigger(s, st, t, kCal.walkinPress);
    }
    return s;
}

// ArmsMovExercise (§4.2.1): circles with stretched arms in a T-pose, then up to the sky and
// forward, where a wrong shoulder shows most.
SimBodyState armsScript(const SimulatedBody& body, const SimStyle& st, const SimPlacement& p, double t) {
    SimBodyState s = standing(body, st, t);
    place(s, p);
    if (t < 2.0) {
        setArms(s, blend(kArmDown, kArmT, raise(t, 0.5, 1.5)), 0.05);
    } else if (t < 14.0) {
        armCircles(s, st, t, 2.0, 14.0);
    } else {
        const double local = t - 14.0;
        const Vec3 up = glm::normalize(Vec3(0.25, 1, -0.1)), forward = glm::normalize(Vec3(0.15, 0, -1));
        const double a = 0.5 * (1 - std::cos(2 * kPi * local / 4.0));
        const Vec3 target = local < 4.0 ? up : forward;
        setArms(s, blend(kArmT, target, a), 0.06);
    }
    return s;
}

// LegsMovExercise (§4.2.1): hands on the top of the legs, squats.
SimBodyState legsScript(const SimulatedBody& body, const SimStyle& st, const SimPlacement& p, double t) {
    SimBodyState s = standing(body, st, t);
    place(s, p);
    const double squat = t < 1.0 ? 0.0 : 0.5 * (1 - std::cos(2 * kPi * (t - 1.0) / 3.0));
    const double drop = st.squatDepth * squat * (t < scriptDuration(SimScript::Legs) - 1 ? 1.0 : 0.0);
    s.pelvisOffset += Vec3(0, -drop, 0.35 * drop);
    const double lean = -0.9 * drop;  // radians per metre of drop: the torso comes forward
    s.pelvisRotation = glm::angleAxis(0.6 * lean, Vec3(1, 0, 0));
    s.torsoRotation = glm::angleAxis(0.4 * lean, Vec3(1, 0, 0)) * s.torsoRotation;
    s.headRotation = glm::angleAxis(-lean * 0.8, Vec3(1, 0, 0)) * s.headRotation;  // eyes on the mirror
    for (SimArm& arm : s.arms) arm.onThigh = true;
    return s;
}

// Free movement in front of the mirror: stepping about, reaching, looking around.
SimBodyState freeScript(const SimulatedBody& body, const SimStyle& st, const SimPlacement& p, double t) {
    SimBodyState s = standing(body, st, t);
    place(s, p);
    s.yaw += 0.5 * std::sin(0.21 * t);
    const Vec3 reachR = glm::normalize(Vec3(0.6 + 0.4 * std::sin(0.7 * t), 0.6 * std::sin(0.43 * t + 1), -0.8));
    const Vec3 reachL = glm::normalize(Vec3(0.6 + 0.4 * std::sin(0.5 * t + 2), 0.6 * std::sin(0.61 * t), -0.7));
    s.arms[1].direction = blend(kArmDown, reachR, 0.5 + 0.5 * std::sin(0.9 * t));
    s.arms[0].direction = mirrored(blend(kArmDown, reachL, 0.5 + 0.5 * std::sin(0.8 * t + 1)));
    s.arms[0].elbowFlex = s.arms[1].elbowFlex = 0.3 + 0.25 * std::sin(0.6 * t);
    s.headRotation = pitchYaw(0.3 * std::sin(0.5 * t), 0.6 * std::sin(0.33 * t + st.swayPhase));
    s.pelvisOffset.y -= 0.08 * std::max(0.0, std::sin(0.4 * t));
    return s;
}

}  // namespace

std::optional<SimScript> parseSimScript(const std::string& name) {
    if (name == "calibration") return SimScript::Calibration;
    if (name == "arms") return SimScript::Arms;
    if (name == "legs") return SimScript::Legs;
    if (name == "free") return SimScript::Free;
    return std::nullopt;
}

const char* simScriptName(SimScript script) {
    switch (script) {
        case SimScript::Calibration: return "calibration";
        case SimScript::Arms: return "arms";
        case SimScript::Legs: return "legs";
        case SimScript::Free: return "free";
    }
    return "?";
}

SimStyle randomStyle(std::mt19937_64& rng) {
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    SimStyle st;
    st.circleHz = uniform(0.45, 0.7);
    st.circleStartDeg = uniform(8, 14);
    st.circleEndDeg = uniform(33, 45);
    st.circleGrowSeconds = uniform(5, 9);
    st.circleTiltDeg = uniform(0, 15);
    st.circleElevationDeg = uniform(-5, 5);
    st.headPitchDeg = uniform(40, 50);
    st.headYawDeg = uniform(60, 75);
    st.legSwingDeg = uniform(25, 35);
    st.legAbductDeg = uniform(28, 40);
    st.squatDepth = uniform(0.22, 0.35);
    st.swayPhase = uniform(0, 6.28);
    st.pressHand = static_cast<int>(rng() % 2);
    return st;
}

double scriptDuration(SimScript script) {
    switch (script) {
        case SimScript::Calibration: return kCal.end;
        case SimScript::Arms: return 22.0;
        case SimScript::Legs: return 17.0;
        case SimScript::Free: return 30.0;
    }
    return 0;
}

SimBodyState scriptState(SimScript script, const SimulatedBody& body, const SimStyle& style,
                         const SimPlacement& place, double t) {
    switch (script) {
        case SimScript::Calibration: return calibrationScript(body, style, place, t);
        case SimScript::Arms: return armsScript(body, style, place, t);
        case SimScript::Legs: return legsScript(body, style, place, t);
        case SimScript::Free: return freeScript(body, style, place, t);
    }
    return {};
}

}  // namespace fa
