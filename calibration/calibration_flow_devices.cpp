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
    const SphereFit& f = *c.fit();
    FitSummary out;
    out.points = c.points();
    out.radius = f.radius;
    out.rms = f.rms;
    out.seconds = c.secondsToConverge();
    out.outliers = c.outliers();
    out.jumps = fitJumps_[static_cast<int>(name)];
    if (std::isfinite(f.centreStdError)) out.centreStdError = f.centreStdError;
    if (std::isfinite(f.centreUncertainty)) out.centreUncertainty = f.centreUncertainty;
    return out;
}

// ", 2 outliers, centre +-1.2 mm (+-4.1 mm with the residuals' correlation)": what each fit's line adds.
std::string CalibrationFlow::fitQuality(const SphereCapture& c) {
    const SphereFit& f = *c.fit();
    std::string text = formatText(", %d outlier%s", c.outliers(), c.outliers() == 1 ? "" : "s");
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
                       "for %.1f s, the leg swings begun; neck and head centre take their defaults",
                       frame.time, neck_.missing().empty() ? "not converged" : neck_.missing().c_str(),
                       i == 0 ? "left foot" : "right foot", frame.time - footOffSince_[i]));
        movedOn_ = true;
        enter(CalibrationStep::LegSwings, frame.time);
        return true;
    }
    return false;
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
