// Why the neck centre is off, on the second family's people (engine/cohort/): the fitted rule's
// error split, with the simulator's truth. Over the samples the flow used for the neck (2b's
// start to its stop), a plain sphere fit (calibration/sphere_fit.h) of
//   pivot:  the true HMD, the true neck pivot's motion since the T-pose press taken out (the
//           head rigid on its pivot: only the geometry of the cap is left);
//   root:   the true HMD, the true root tracker's motion taken out, as the flow does (+ what
//           the trunk does above the root tracker: sway, the lumbar lean, the arms lowered);
//   noise:  the recorded HMD less the recorded root tracker's motion (+ jitter, drift, jumps);
// each centre against the truth (the head's centre of rotation at the T-pose press; `pivot`
// against the neck pivot itself), beside the flow's own error, and `whole`: as `root` on all
// of the take's head rotations, settled to their end (what the stop costs).
// `moved`: how far the true pivot is, on 2b's samples' mean, from where it was at the press,
// after the root's motion is taken out (what the truth's instant costs a perfect fit).
//
// usage: cohort-neck-split [--half tuning|testing] [--people N] [--worst K]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "cohort.h"
#include "cohort_compare.h"
#include "cohort_truth_samples.h"
#include "error.h"
#include "sphere_fit.h"

namespace {

using namespace fa;

using Sample = bench::TruthSample;

struct Split {
    std::string who;
    bool fitted = true;  // the neck converged; otherwise from the default or with it as a prior
    double flow = 0, pivot = 0, root = 0, noise = 0, whole = 0, moved = 0;  // cm
    Vec3 flowError{0.0}, movedBy{0.0};  // cm, stage axes
    int points = 0;
};

double fitError(const std::vector<Vec3>& points, const Vec3& truth) {
    try {
        return 100 * glm::distance(fitSphere(points).centre, truth);
    } catch (const InputError&) {
        return NAN;
    }
}

void splitPerson(const cohort::Style& style, std::uint64_t seed, std::vector<Split>& out) {
    std::vector<Sample> samples;
    const cohort::Take take = bench::recordWithTruth(style, seed, samples);
    double tposeEnd = -1, armsEnd = -1, headEnd = -1;
    Profile p;
    try {
        p = calibrateRecording(take.recording, {}, {}, [&](CalibrationStep s, double t) {
            if (s == CalibrationStep::TPose) tposeEnd = t;
            if (s == CalibrationStep::ArmCircles) armsEnd = t;
            if (s == CalibrationStep::HeadRotations) headEnd = t;
        });
    } catch (const InputError&) {
        return;
    }
    const auto& fit = p.fit[static_cast<int>(FitName::Neck)];
    if (tposeEnd < 0 || armsEnd < 0 || headEnd < 0) return;
    const cohort::Truth& truth = take.truth;
    const CalibrationErrors e = cohort::compare(p, truth);
    const PerBodyPart<int> device = bench::devicesByRole(take);
    auto at = [&](double t) {
        return std::min_element(samples.begin(), samples.end(), [&](const Sample& a, const Sample& b) {
            return std::abs(a.t - t) < std::abs(b.t - t);
        });
    };
    const Sample& s0 = *at(tposeEnd);
    // A neck that never converged (2b ended by the leg swings or skipped: the default, or the
    // points with it as a prior) is split over all of 2b's samples.
    const double end = fit ? armsEnd + fit->seconds : headEnd;
    const int root = index(BodyPart::Root), head = index(BodyPart::Head);
    // The take's own head rotations, settled to their end, for `whole`.
    double headFrom = 0, headTo = -1;
    for (const cohort::Phase& ph : take.phases)
        if (ph.name == "head_rotations") headFrom = ph.settled, headTo = ph.end;
    std::vector<Vec3> pivot, byRoot, whole;
    Vec3 moved(0.0);
    for (const Sample& s : samples) {
        const Vec3 rootMoved = s.clean[root].position - s0.clean[root].position;
        if (s.t >= headFrom && s.t <= headTo) whole.push_back(s.clean[head].position - rootMoved);
        if (s.t <= armsEnd || s.t > end) continue;
        pivot.push_back(s.clean[head].position - (s.joints.neck - s0.joints.neck));
        byRoot.push_back(s.clean[head].position - rootMoved);
        moved += s.joints.neck - rootMoved - s0.joints.neck;
    }
    if (!byRoot.empty()) moved /= double(byRoot.size());
    // The recorded HMD less the recorded root's motion since the flow's T-pose frame.
    std::vector<Vec3> noisy;
    auto poseIn = [&](const Frame& f, BodyPart part) -> const Pose* {
        for (const DeviceSample& d : f.samples)
            if (d.device == device[index(part)]) return &d.pose;
        return nullptr;
    };
    const Pose* r0 = nullptr;
    for (const Frame& f : take.recording.frames)
        if (f.time <= tposeEnd)
            if (const Pose* r = poseIn(f, BodyPart::Root)) r0 = r;
    for (const Frame& f : take.recording.frames) {
        if (!r0 || f.time <= armsEnd || f.time > end) continue;
        const Pose *r = poseIn(f, BodyPart::Root), *h = poseIn(f, BodyPart::Head);
        if (r && h) noisy.push_back(h->position - (r->position - r0->position));
    }
    const Vec3 t0 = truth.neckCentre;
    out.push_back({style.name + " #" + std::to_string(seed), fit.has_value(), 100 * e.neckCentre,
                   fitError(pivot, s0.joints.neck),
                   fitError(byRoot, t0), fitError(noisy, t0), fitError(whole, t0), 100 * glm::length(moved),
                   100.0 * (p.joints.neck - t0), 100.0 * moved, static_cast<int>(byRoot.size())});
}

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    bench::SplitFlags flags{.worst = 10};
    for (int i = 1; i < argc; ++i)
        if (!flags.read(argc, argv, i)) {
            std::fprintf(stderr, "usage: cohort-neck-split [--half tuning|testing] [--people N] [--worst K]\n");
            return 2;
        }
    const std::vector<cohort::Style>& styles = cohort::styles(flags.half);
    std::vector<Split> all;
    for (size_t k = 0; k < styles.size(); ++k)
        for (int n = 0; n < flags.people; ++n) splitPerson(styles[k], cohort::personSeed(flags.half, k, n), all);
    std::sort(all.begin(), all.end(), [](const Split& a, const Split& b) { return a.flow > b.flow; });
    std::printf("neck centre error (cm) of the fitted rule, and of a plain sphere fit on the flow's 2b samples:\n"
                "  pivot: true HMD, the true pivot's motion out, against the neck pivot (the cap's geometry alone)\n"
                "  root:  true HMD, the true root tracker's motion out, as the flow does (+ the trunk above the root)\n"
                "  noise: recorded HMD and root (+ jitter, drift, jumps)\n"
                "  whole: as root, on all of the take's head rotations (without the stop)\n"
                "  moved: the true pivot, root motion out, on the samples' mean, from where it was at the press\n"
                "  *: the neck never converged (the flow's own error is then the default's or the prior's)\n\n");
    std::printf("%-28s %5s %6s %6s %6s %6s %6s %6s   %-22s %-22s\n", "person", "n", "flow", "pivot", "root", "noise", "whole",
                "moved", "flow error x y z", "moved by x y z");
    std::vector<double> cols[2][6];
    for (const Split& s : all) {
        const double v[6] = {s.flow, s.pivot, s.root, s.noise, s.whole, s.moved};
        for (int c = 0; c < 6; ++c) cols[s.fitted ? 0 : 1][c].push_back(v[c]);
    }
    for (int i = 0; i < std::min<int>(flags.worst, static_cast<int>(all.size())); ++i) {
        const Split& s = all[i];
        std::printf("%-27s%s %5d %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f   %+6.2f %+6.2f %+6.2f   %+6.2f %+6.2f %+6.2f\n",
                    s.who.c_str(), s.fitted ? " " : "*", s.points, s.flow, s.pivot, s.root, s.noise, s.whole, s.moved, s.flowError.x,
                    s.flowError.y, s.flowError.z, s.movedBy.x, s.movedBy.y, s.movedBy.z);
    }
    for (int k = 0; k < 2; ++k)
        std::printf("%-28s %5s %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f   (median of %zu %s)\n", k ? "median, *" : "median, fitted",
                    "", median(cols[k][0]), median(cols[k][1]), median(cols[k][2]), median(cols[k][3]),
                    median(cols[k][4]), median(cols[k][5]), cols[k][0].size(),
                    k ? "necks that never converged: the default, or the points with it as a prior" : "fitted necks");
    return 0;
}
