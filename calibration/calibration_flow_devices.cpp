// What the calibration flow reads from the devices beyond their poses: which samples are
// tracking jumps (jump_filter.h), what each step's lines and the profile say of them and of
// each fit, and whether a foot stands on the floor (the leg swings, and a recording that has
// gone on to them while 2b waits).
#include <algorithm>
#include <cmath>
#include <deque>

#include "calibration_flow.h"
#include "text.h"

namespace fa {
namespace {

// A foot stands on the floor (legSwings) when it stayed within kStandingMetres for
// kStandingSeconds: a planted foot does not move in the room while the pelvis shifts above it.
// Height is no test: a leg swung out to the side keeps its foot within a centimetre of the
// floor, slowly, and those few points are the ones that fix the hip's side position.
constexpr double kStandingSeconds = 0.3;
constexpr double kStandingMetres = 0.01;
// The person is walking (legSwings takes no foot then) while the root tracker has gone more
// than kWalkingMetres over the floor in the last kWalkingSeconds: a slow walk covers 25 cm in
// that time, a pelvis swaying over a standing leg a few centimetres.
constexpr double kWalkingSeconds = 0.5;
constexpr double kWalkingMetres = 0.1;
// Both arms hanging (the wrist points this far below their T-pose height) and still (within
// kArmsStillMetres for kArmsDownSeconds) during 2a: the person has stopped circling. A
// circling hand is never still: a 10 degree cone at 0.3 Hz moves it 10 cm in a second.
constexpr double kArmsDownMetres = 0.3;
constexpr double kArmsStillMetres = 0.05;
constexpr double kArmsDownSeconds = 1.0;
// A shoulder whose centre is known worse than this when the circles stop is no measurement.
constexpr double kUnfinishedShoulderStdError = 0.02;
// A foot off the floor this long during 2b: the person has gone on to the leg swings.
constexpr double kMovedOnSeconds = 0.5;
}  // namespace

// The frame without the samples that are tracking jumps, for the fitted rule's fits; the
// paper's rule takes every sample, as published. A press is read from the whole frame: the
// trigger is a button, not a tracked pose.
Frame CalibrationFlow::withoutJumps(const Frame& frame) {
    Frame kept{frame.time, {}};
    kept.samples.reserve(frame.samples.size());
    for (const DeviceSample& s : frame.samples)
        if (s.device < 0 || s.device >= static_cast<int>(jumps_.size()) || !jumps_[s.device].now ||
            options_.stopping == StoppingRule::Paper)
            kept.samples.push_back(s);
    return kept;
}

int CalibrationFlow::jumpCount(std::initializer_list<BodyPart> parts) const {
    int n = 0;
    for (BodyPart part : parts) n += jumps_[identification_->device[index(part)]].inStep;
    return n;
}

// "; 1 tracking jump left out (right_hand 1; up to 27 cm)", or nothing when the step saw none.
std::string CalibrationFlow::jumpsInStep(std::initializer_list<BodyPart> parts) const {
    std::string names;
    double largest = 0;
    for (BodyPart part : parts) {
        const DeviceJumps& j = jumps_[identification_->device[index(part)]];
        if (!j.inStep) continue;
        names += formatText("%s%s %d", names.empty() ? "" : ", ", bodyPartName(part), j.inStep);
        largest = std::max(largest, j.largestInStep);
    }
    const int n = jumpCount(parts);
    if (!n) return "";
    return formatText("; %d tracking jump%s %s (%s; up to %.0f cm)", n, n == 1 ? "" : "s",
                      options_.stopping == StoppingRule::Paper ? "taken in, as the paper's rule takes every sample"
                                                               : "left out",
                      names.c_str(), largest * 100);
}

// The devices whose sample at a press is a jump: their pose before it is used, and said.
std::string CalibrationFlow::pressJumps(double time) const {
    std::string text;
    for (size_t d = 0; d < devices_.size(); ++d) {
        const DeviceJumps& j = jumps_[d];
        if (!j.now) continue;
        std::string who = formatText("%s '%s'", deviceKindName(devices_[d].kind), devices_[d].id.c_str());
        if (identification_)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (identification_->device[part] == static_cast<int>(d))
                    who = formatText("%s (%s)", bodyPartName(static_cast<BodyPart>(part)), devices_[d].id.c_str());
        text += formatText("; the %s jumped %.0f cm at the press (a tracking glitch): its pose from %.3f s before is used",
                           who.c_str(), j.nowSize * 100, time - latest_[d].time);
    }
    return text;
}

FitSummary CalibrationFlow::summary(const SphereCapture& c, FitName name) const {
    // A hip taken unfinished is its best fit (hipFromUnfinished), the rest their latest.
    const bool hip = name == FitName::LeftHip || name == FitName::RightHip;
    const bool best = hip && !c.converged() && c.unfinishedFit();
    const SphereFit& f = best ? *c.unfinishedFit() : *c.fit();
    FitSummary out;
    out.points = best ? c.unfinishedPoints() : c.points();
    out.radius = f.radius;
    out.rms = f.rms;
    out.seconds = c.converged() ? c.secondsToConverge() : c.secondsOffered();  // unfinished: when its step ended
    out.outliers = best ? f.outliers : c.outliers();
    out.jumps = fitJumps_[static_cast<int>(name)];
    if (std::isfinite(f.centreStdError)) out.centreStdError = f.centreStdError;
    if (std::isfinite(f.centreUncertainty)) out.centreUncertainty = f.centreUncertainty;
    if (name == FitName::LeftShoulder && !shoulderUnfinished_[0].empty()) out.unfinished = shoulderUnfinished_[0];
    if (name == FitName::RightShoulder && !shoulderUnfinished_[1].empty()) out.unfinished = shoulderUnfinished_[1];
    if (name == FitName::LeftHip && !hipUnfinished_[0].empty()) out.unfinished = hipUnfinished_[0];
    if (name == FitName::RightHip && !hipUnfinished_[1].empty()) out.unfinished = hipUnfinished_[1];
    return out;
}

// ", 2 outliers, centre +-1.2 mm (+-4.1 mm with the residuals' correlation)": what each fit's line adds.
std::string CalibrationFlow::fitQuality(const SphereCapture& c) { return fitQuality(*c.fit(), c.outliers()); }

std::string CalibrationFlow::fitQuality(const SphereFit& f, int outliers) {
    std::string text = formatText(", %d outlier%s", outliers, outliers == 1 ? "" : "s");
    if (std::isfinite(f.centreStdError)) text += formatText(", centre +-%.1f mm", f.centreStdError * 1000);
    if (std::isfinite(f.centreUncertainty)) text += formatText(" (+-%.1f mm with the residuals' correlation)", f.centreUncertainty * 1000);
    return text;
}

// A recording made elsewhere does not wait for the neck to converge: when its head rotations
// were too small to tell the neck, the person goes on to the leg swings while the flow still
// waits in 2b, and the recording ends there. With the fitted rule a foot off the floor for
// kMovedOnSeconds during 2b (footStanding false all along: it swings, or walks) ends 2b as a
// `skip 2b` would, said, and the leg swings count from that frame. Live, the session asks for
// head rotations and nobody swings a leg then.
bool CalibrationFlow::movedOnToLegSwings(const Frame& frame) {
    const BodyPart feet[2] = {BodyPart::LeftFoot, BodyPart::RightFoot};
    for (int i = 0; i < 2; ++i) {
        const DeviceSample* s = sampleOf(frame, feet[i]);
        if (!s) continue;
        if (footStanding(feet[i], frame.time, s->pose.position)) {
            footOffSince_[i] = -1;
            continue;
        }
        if (footOffSince_[i] < 0) footOffSince_[i] = frame.time;
        if (frame.time - footOffSince_[i] < kMovedOnSeconds) continue;
        say(formatText("step 2b, head rotations: ended at %.2f s without the neck (%s): the %s has been off the floor "
                       "for %.1f s, the leg swings begun; %s",
                       frame.time, neck_.missing().empty() ? "not converged" : neck_.missing().c_str(),
                       i == 0 ? "left foot" : "right foot", frame.time - footOffSince_[i], neckLeftTo()));
        movedOn_ = true;
        enter(CalibrationStep::LegSwings, frame.time);
        return true;
    }
    return false;
}

// A recording whose person stopped circling before both shoulders converged (our choice where
// session-flow.md is silent; README "A recording whose person has moved on"): once the arms
// have hung still for kArmsDownSeconds, a shoulder not converged is taken as its fit stands,
// if it has the points the rule needs and its centre is known to kUnfinishedShoulderStdError,
// said, with what it lacked, in its line and in the profile's fit entry (`unfinished`), and
// 2b begins. Otherwise the flow waits as before, and a recording that ends there fails.
bool CalibrationFlow::movedOnFromArmCircles(const Frame& frame) {
    const BodyPart hands[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    bool down = true;
    for (int i = 0; i < 2; ++i) {
        const DeviceSample* s = sampleOf(frame, hands[i]);
        if (!s) return false;  // a hand not seen: nothing to tell
        const Vec3 wrist = transformPoint(s->pose, wristOffset_);
        const Vec3 atTPose = transformPoint(tpose_[index(hands[i])], wristOffset_);
        std::deque<std::pair<double, Vec3>>& recent = handRecent_[i];
        recent.emplace_back(frame.time, wrist);
        while (recent.size() > 1 && frame.time - recent[1].first >= kArmsDownSeconds) recent.pop_front();
        bool still = wrist.y < atTPose.y - kArmsDownMetres && frame.time - recent.front().first >= 0.9 * kArmsDownSeconds;
        for (const auto& [t, p] : recent) still &= glm::distance(p, wrist) < kArmsStillMetres;
        down &= still;
    }
    if (!down) return false;
    SphereCapture* captures[2] = {&leftShoulder_, &rightShoulder_};
    for (SphereCapture* c : captures)
        if (!c->converged() && !(c->fit() && c->points() >= c->requiredPoints() &&
                                 c->fit()->centreStdError <= kUnfinishedShoulderStdError))
            return false;  // no measurement yet: wait, as the rule does
    for (int i = 0; i < 2; ++i) {
        SphereCapture& c = *captures[i];
        if (c.converged()) continue;
        shoulderUnfinished_[i] = c.missing();
        const SphereFit& f = *c.fit();
        fitJumps_[static_cast<int>(i == 0 ? FitName::LeftShoulder : FitName::RightShoulder)] =
            jumpCount({hands[i], BodyPart::Root, BodyPart::Head});
        say(formatText("step 2a, arm circles: ended at %.2f s before the %s shoulder converged (%s): the arms have "
                       "hung still for %.1f s, the circles over; its fit as it stands: %d points, arm %.3f m, rms %.1f mm%s",
                       frame.time, i == 0 ? "left" : "right", shoulderUnfinished_[i].c_str(),
                       kArmsDownSeconds, c.points(), f.radius, f.rms * 1000, fitQuality(c).c_str()));
    }
    enter(CalibrationStep::HeadRotations, frame.time);
    return true;
}

// 2c ended (a recording's press, a skip) before this hip converged: its fit as it stands
// instead of the fallback where the fit's uncertainty with the residuals' correlation says it is
// expected to beat the fallback's error (sphere_capture.h: beside a converged hip the fallback
// is that one mirrored, else the paper's L_leg), said either way, with what it lacked, in 2c's
// line and, taken, in the profile's fit entry (`unfinished`).
bool CalibrationFlow::hipFromUnfinished(int side, bool otherConverged) {
    SphereCapture& c = side == 0 ? leftHip_ : rightHip_;
    if (options_.stopping != StoppingRule::Fitted || c.converged() || !c.fit()) return false;
    const char* name = side == 0 ? "left" : "right";
    // The bound scales with the fallback's error; c's own bound is L_leg's.
    const double bound = otherConverged ? c.params().unfinishedMaxUncertainty * (kMirroredHipError / kLLegHipError)
                                        : c.params().unfinishedMaxUncertainty;
    const bool use = c.usableUnfinished(bound);
    hipUnfinished_[side] = use ? c.missing() : std::string();
    if (use)
        fitJumps_[static_cast<int>(side == 0 ? FitName::LeftHip : FitName::RightHip)] =
            jumpCount({side == 0 ? BodyPart::LeftFoot : BodyPart::RightFoot, BodyPart::Root});
    if (!c.unfinishedFit()) {
        say(formatText("step 2c, leg swings: the %s hip did not converge (%s), and no fit of it had the points, the cap "
                       "and the RMS the rule needs: %s",
                       name, c.missing().c_str(), otherConverged ? "the other hip mirrored" : "legs use L_leg"));
        return false;
    }
    const SphereFit& f = *c.unfinishedFit();
    say(formatText("step 2c, leg swings: the %s hip did not converge (%s); its best fit (%d points, hip to foot %.3f m, "
                   "rms %.1f mm%s) is %s: centre %s %.1f mm with the residuals' correlation, the bound under which it "
                   "beats %s",
                   name, c.missing().c_str(), c.unfinishedPoints(), f.radius, f.rms * 1000, fitQuality(f, f.outliers).c_str(),
                   use ? "taken" : "not taken", use ? "within" : "not within", bound * 1000,
                   otherConverged ? "the other hip mirrored" : "L_leg"));
    return use;
}

bool CalibrationFlow::footStanding(BodyPart foot, double time, const Vec3& position) {
    std::deque<std::pair<double, Vec3>>& recent = footRecent_[foot == BodyPart::LeftFoot ? 0 : 1];
    recent.emplace_back(time, position);
    while (recent.size() > 1 && time - recent[1].first >= kStandingSeconds) recent.pop_front();
    if (time - recent.front().first < 0.5 * kStandingSeconds) return false;  // too little to tell
    bool still = time - recent.front().first >= kStandingSeconds;
    for (const auto& [t, p] : recent) still &= glm::distance(p, position) < kStandingMetres;
    return still;
}

bool CalibrationFlow::walking(double time, const Vec3& rootPosition) {
    rootRecent_.emplace_back(time, rootPosition);
    while (rootRecent_.size() > 1 && time - rootRecent_[1].first >= kWalkingSeconds) rootRecent_.pop_front();
    for (const auto& [t, p] : rootRecent_)
        if (std::hypot(p.x - rootPosition.x, p.z - rootPosition.z) > kWalkingMetres) return true;
    return false;
}

}  // namespace fa
