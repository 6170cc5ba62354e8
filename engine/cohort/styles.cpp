// The styles in two halves that cover the same kinds of movement with different values:
// interleaved frequency bands (tuning circles at 0.35/0.6/0.85 Hz, testing at 0.45/0.5/0.72/
// 0.75/0.95 Hz), growing and constant circles of other sizes, the three girdle motions with
// other rises, small and large head rotations of other amplitudes, leg swings of other
// lengths, angles and paces, and other artefact levels. And the "report" style.
#include <cstdio>

#include "cohort_internal.h"

namespace fa::cohort {

namespace {

using G = GirdleMotion;
using H = HeadMove;

struct Arms {
    double hz;
    bool forward;
    double startDeg, endDeg, elbowDeg;
    G girdle;
    double rise, ahead;
};
struct Head {
    double deg, hz;
    std::vector<H> moves;
};
struct Legs {
    double seconds, forwardDeg, backDeg, sideDeg;
    bool circles;
    double hz;
};
struct Noise {
    double jitterMm, driftMm, jumpsPerMinute, dropoutsPerMinute;
};

Style make(const char* name, Arms a, Head h, Legs l, Noise n) {
    Style s;
    s.name = name;
    s.circleHz = a.hz;
    s.circleForward = a.forward;
    s.circleStartDeg = a.startDeg;
    s.circleEndDeg = a.endDeg;
    s.elbowBendDeg = a.elbowDeg;
    s.girdle = a.girdle;
    s.girdleRise = a.rise;
    s.girdleForward = a.ahead;
    s.headAmplitudeDeg = h.deg;
    s.headHz = h.hz;
    s.headMoves = h.moves;
    s.legSeconds = l.seconds;
    s.legForwardDeg = l.forwardDeg;
    s.legBackDeg = l.backDeg;
    s.legSideDeg = l.sideDeg;
    s.legCircles = l.circles;
    s.legHz = l.hz;
    s.jitterMm = n.jitterMm;
    s.orientationJitterDeg = 0.03 + 0.1 * n.jitterMm;
    s.driftMm = n.driftMm;
    s.jumpsPerMinute = n.jumpsPerMinute;
    s.dropoutsPerMinute = n.dropoutsPerMinute;
    return s;
}

Artefact jump(BodyPart part, ArtefactAnchor anchor, double time, int samples, double metres) {
    return {ArtefactKind::Jump, part, anchor, time, samples, metres, Vec3(0.0)};
}
Artefact dropout(BodyPart part, double time, int samples) {
    return {ArtefactKind::Dropout, part, ArtefactAnchor::Time, time, samples, 0.0, Vec3(0.0)};
}

const std::vector<H> kAll{H::Nod, H::Shake, H::Tilt, H::Circle};

std::vector<Style> tuning() {
    std::vector<Style> v;
    v.push_back(make("tune-slow-rise", {0.35, true, 25, 25, 0, G::Rises, 0.006, 0},
                     {12, 0.3, kAll}, {4.5, 22, 22, 12, false, 0.6}, {0.2, 1, 0, 0}));
    v.push_back(make("tune-mid-grow-back", {0.6, false, 15, 40, 6, G::RisesAndForward, 0.010, 0.006},
                     {35, 0.3, {H::Nod, H::Shake, H::Circle}}, {6, 30, 24, 25, true, 0.8},
                     {0.6, 3, 0, 0}));
    v.push_back(make("tune-fast-still", {0.85, true, 45, 45, 12, G::Still, 0.001, 0},
                     {18, 0.5, {H::Tilt, H::Circle, H::Nod}}, {3, 30, 30, 12, true, 0.8},
                     {0.2, 1, 0, 0}));
    v.push_back(make("tune-grow-big", {0.35, true, 30, 55, 0, G::Rises, 0.014, 0},
                     {45, 0.5, kAll}, {4.5, 22, 22, 25, false, 0.6}, {0.6, 3, 0, 0}));
    v.push_back(make("tune-noisy", {0.6, true, 45, 45, 6, G::RisesAndForward, 0.018, 0.012},
                     {12, 0.5, kAll}, {6, 22, 22, 12, true, 0.6}, {0.6, 3, 3, 3}));
    Style scheduled = make("tune-scheduled", {0.85, false, 15, 40, 12, G::Rises, 0.006, 0},
                           {35, 0.3, kAll}, {3, 30, 30, 25, false, 0.8}, {0.2, 1, 0, 0});
    scheduled.artefacts = {jump(BodyPart::RightHand, ArtefactAnchor::Time, 11.3, 2, 0.27),
                           dropout(BodyPart::LeftFoot, 30.0, 8),
                           jump(BodyPart::LeftHand, ArtefactAnchor::WalkinPress, 0.0, 1, 0.12)};
    v.push_back(scheduled);
    v.push_back(make("tune-unhurried", {0.35, false, 25, 25, 6, G::Still, 0.0015, 0.0005},
                     {18, 0.3, {H::Shake, H::Tilt}}, {4.5, 30, 24, 12, true, 0.6},
                     {0.2, 3, 0, 0}));
    Style quick = make("tune-quick-short", {0.6, true, 30, 55, 0, G::RisesAndForward, 0.010, 0.006},
                       {45, 0.5, kAll}, {3, 22, 22, 25, false, 0.8}, {0.6, 1, 1, 0});
    quick.circleSeconds = 14;
    quick.headSeconds = 10;
    v.push_back(quick);
    return v;
}

std::vector<Style> testing() {
    std::vector<Style> v;
    v.push_back(make("test-slow-rise", {0.45, true, 20, 20, 3, G::Rises, 0.005, 0},
                     {10, 0.25, kAll}, {3.5, 20, 20, 10, false, 0.5}, {0.1, 2, 0, 0}));
    v.push_back(make("test-mid-grow-back", {0.72, false, 20, 50, 9, G::RisesAndForward, 0.008, 0.010},
                     {40, 0.4, {H::Nod, H::Shake, H::Circle}}, {5, 27, 25, 18, true, 0.7},
                     {0.4, 4, 0, 0}));
    v.push_back(make("test-fast-still", {0.95, true, 35, 35, 15, G::Still, 0.0008, 0},
                     {20, 0.6, {H::Tilt, H::Circle, H::Nod}}, {5, 35, 30, 30, true, 0.9},
                     {1.0, 2, 0, 0}));
    v.push_back(make("test-grow-big", {0.5, true, 25, 60, 0, G::Rises, 0.020, 0},
                     {50, 0.4, kAll}, {3.5, 27, 27, 30, false, 0.7}, {0.4, 4, 0, 0}));
    v.push_back(make("test-noisy", {0.75, true, 55, 55, 3, G::RisesAndForward, 0.015, 0.005},
                     {15, 0.6, kAll}, {5, 20, 20, 18, true, 0.5}, {1.0, 4, 4, 2}));
    Style scheduled = make("test-scheduled", {0.45, false, 20, 50, 9, G::Rises, 0.010, 0},
                           {30, 0.25, kAll}, {3.5, 35, 28, 10, false, 0.9}, {0.1, 2, 0, 0});
    scheduled.artefacts = {jump(BodyPart::LeftHand, ArtefactAnchor::Time, 8.7, 3, 0.19),
                           dropout(BodyPart::Root, 25.0, 5),
                           jump(BodyPart::RightFoot, ArtefactAnchor::WalkinPress, 0.0, 1, 0.15)};
    v.push_back(scheduled);
    v.push_back(make("test-unhurried", {0.45, false, 35, 35, 3, G::Still, 0.0012, 0.0003},
                     {15, 0.25, {H::Shake, H::Tilt}}, {5, 27, 22, 10, true, 0.5},
                     {0.4, 2, 0, 0}));
    Style quick = make("test-quick-short", {0.72, true, 25, 60, 15, G::RisesAndForward, 0.008, 0.010},
                       {30, 0.6, kAll}, {3.5, 20, 20, 30, false, 0.7}, {1.0, 2, 1.5, 0});
    quick.circleSeconds = 16;
    quick.headSeconds = 11;
    v.push_back(quick);
    return v;
}

const char* anchorName(ArtefactAnchor a) {
    switch (a) {
        case ArtefactAnchor::Time: return "at t =";
        case ArtefactAnchor::TPosePress: return "after the T-pose press by";
        case ArtefactAnchor::WalkinPress: return "after the walk-in press by";
    }
    return "?";
}

const char* partName(BodyPart p) {
    static constexpr const char* kNames[] = {"hmd", "left controller", "right controller",
                                             "root tracker", "left foot tracker",
                                             "right foot tracker"};
    return kNames[index(p)];
}

std::string vec(const Vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4f, %.4f, %.4f)", v.x, v.y, v.z);
    return text;
}

}  // namespace

const char* girdleMotionName(GirdleMotion m) {
    switch (m) {
        case GirdleMotion::Rises: return "rises";
        case GirdleMotion::RisesAndForward: return "rises_and_forward";
        case GirdleMotion::Still: return "still";
    }
    return "?";
}

const char* headMoveName(HeadMove m) {
    switch (m) {
        case HeadMove::Nod: return "nod";
        case HeadMove::Shake: return "shake";
        case HeadMove::Tilt: return "tilt";
        case HeadMove::Circle: return "circle";
    }
    return "?";
}

const std::vector<Style>& styles(Half half) {
    static const std::vector<Style> kTuning = tuning();
    static const std::vector<Style> kTesting = testing();
    return half == Half::Tuning ? kTuning : kTesting;
}

Style reportStyle() {
    Style s = make("report", {0.5, true, 15, 45, 0, G::Rises, 0.008, 0}, {25, 0.4, kAll},
                   {4, 28, 28, 20, false, 0.7}, {0.3, 2, 0, 0});
    s.orientationJitterDeg = 0.05;
    return s;
}

std::optional<Style> findStyle(std::string_view name) {
    if (name == "report") return reportStyle();
    for (Half half : {Half::Tuning, Half::Testing})
        for (const Style& s : styles(half))
            if (s.name == name) return s;
    return std::nullopt;
}

std::string Artefact::describe() const {
    char text[200];
    if (kind == ArtefactKind::Jump)
        std::snprintf(text, sizeof text, "%s jumps %.0f cm for %d sample(s) %s %.2f s",
                      partName(part), jumpMetres * 100.0, samples, anchorName(anchor), time);
    else
        std::snprintf(text, sizeof text, "%s drops out for %d sample(s) %s %.2f s",
                      partName(part), samples, anchorName(anchor), time);
    return text;
}

std::string Style::describe() const {
    char text[1024];
    std::string moves;
    for (HeadMove m : headMoves) moves += std::string(moves.empty() ? "" : ",") + headMoveName(m);
    std::snprintf(
        text, sizeof text,
        "style %s\n"
        "  arm circles %.0f s at %.2f Hz %s, cone %.0f -> %.0f deg, elbow %.0f deg; girdle %s "
        "(rise %.1f mm, forward %.1f mm)\n"
        "  head %.0f s, %.0f deg at %.2f Hz: %s\n"
        "  legs %.1f s a leg at %.2f Hz: forward %.0f, back %.0f, side 0-%.0f deg%s; sway %.1f mm\n"
        "  tracking %s Hz (+-%.0f%% timing), jitter %.2f mm / %.3f deg, drift %.1f mm, jumps %.1f/min, "
        "dropouts %.1f/min",
        name.c_str(), circleSeconds, circleHz, circleForward ? "forward" : "backward",
        circleStartDeg, circleEndDeg, elbowBendDeg, girdleMotionName(girdle), girdleRise * 1e3,
        girdleForward * 1e3, headSeconds, headAmplitudeDeg, headHz, moves.c_str(), legSeconds,
        legHz, legForwardDeg, legBackDeg, legSideDeg, legCircles ? ", circles" : "",
        standingSway * 1e3, sampleRateHz > 0 ? std::to_string(int(sampleRateHz)).c_str() : "72-120",
        timingJitter * 100.0, jitterMm, orientationJitterDeg, driftMm, jumpsPerMinute,
        dropoutsPerMinute);
    std::string out = text;
    for (const Artefact& a : artefacts) out += "\n  scheduled: " + a.describe();
    return out;
}

std::string Truth::describe() const {
    std::string s = "truth: T-pose press " + std::to_string(tposeTime) + " s, walk-in press " +
                    std::to_string(walkinTime) + " s\n";
    s += "  shoulders L " + vec(shoulderCentre[kLeft]) + " R " + vec(shoulderCentre[kRight]) + "\n";
    s += "  arm lengths L " + std::to_string(armLength[kLeft]) + " R " +
         std::to_string(armLength[kRight]) + "\n";
    s += "  neck " + vec(neckCentre) + ", head centre in HMD " + vec(headCentreInHmd) +
         ", eye height " + std::to_string(eyeHeight) + "\n";
    s += "  hips in root L " + vec(hipInRoot[kLeft]) + " R " + vec(hipInRoot[kRight]) + "\n";
    s += "  walk-in spot " + std::to_string(walkinSpot.x) + ", " + std::to_string(walkinSpot.z) +
         ", " + std::to_string(walkinSpot.yawDeg) + " deg; hips at the press L " +
         vec(hips[kLeft]) + " R " + vec(hips[kRight]);
    for (int part = 0; part < kBodyPartCount; ++part)
        s += std::string(part == 0 ? "\n  roles: " : ", ") + partName(BodyPart(part)) + " " +
             roles[part];
    return s;
}

}  // namespace fa::cohort
