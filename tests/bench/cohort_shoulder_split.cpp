// Why a shoulder centre is off, on the second family's people (engine/cohort/): the fitted rule's
// error split, with the simulator's truth, into what the girdle law misses, what the sway
// removal leaves, and what the tracking's noise adds. Over the samples the flow used (step 1's
// press to the shoulder's stop), the shoulder-girdle fit (calibration/shoulder_fit.h) of
//   girdle: the true wrists, the trunk's true motion taken out (only the girdle's own left);
//   sway:   the true wrists, the flow's sway estimate (from the true devices) taken out;
//   wrist:  the recorded wrists, the sway estimate from the true devices taken out;
//   noise:  the recorded wrists, the sway estimate from the recorded devices taken out;
// each centre against the truth, beside the flow's own error. Prints the worst people.
//
// usage: cohort-shoulder-split [--half tuning|testing] [--people N] [--worst K] [--drift 0|1] [--jitter 0|1]
// --drift 0 / --jitter 0: the styles without their devices' drift or jitter, to tell which of the
// two the noise column is (the people and their movements stay the same).
#include <algorithm>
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
#include "shoulder_fit.h"

namespace {

using namespace fa;

using Sample = bench::TruthSample;

struct Split {
    std::string who;
    int side = 0;
    double flow = 0, girdle = 0, sway = 0, wristNoise = 0, noise = 0;  // centre errors, cm
    double trunkLeftMm = 0, girdleMm = 0;              // RMS: the trunk's motion the sway estimate leaves; the girdle's
};

double fitError(const std::vector<Vec3>& points, const Vec3& up, const Vec3& forward, const Vec3& truth) {
    try {
        return 100 * glm::distance(fitShoulderSphere(points, up, forward).sphere.centre, truth);
    } catch (const InputError&) {
        return NAN;
    }
}

// The recorded wrist points of `hand` in (tposeEnd, end], less the sway estimate from the true
// devices (out_wrist: the controller's noise alone) and from the recorded ones, posed at the
// flow's T-pose frame (out_all: every device's noise).
void recordedPoints(const cohort::Take& take, const PerBodyPart<int>& device, const Sample& s0,
                    const std::map<double, const Sample*>& byTime, BodyPart hand, double tposeEnd, double end,
                    double height, std::vector<Vec3>& out_wrist, std::vector<Vec3>& out_all) {
    const Vec3 wrist = take.recording.wristOffset;
    auto poseIn = [&](const Frame& f, BodyPart part) -> const Pose* {
        for (const DeviceSample& d : f.samples)
            if (d.device == device[index(part)]) return &d.pose;
        return nullptr;
    };
    const Frame* f0 = nullptr;
    for (const Frame& f : take.recording.frames)
        if (f.time <= tposeEnd) f0 = &f;
    const Pose* r0 = f0 ? poseIn(*f0, BodyPart::Root) : nullptr;
    const Pose* h0 = f0 ? poseIn(*f0, BodyPart::Head) : nullptr;
    for (const Frame& f : take.recording.frames) {
        if (!r0 || !h0 || f.time <= tposeEnd || f.time > end) continue;
        const Pose *r = poseIn(f, BodyPart::Root), *h = poseIn(f, BodyPart::Head), *c = poseIn(f, hand);
        if (r && h && c) out_all.push_back(transformPoint(*c, wrist) - swayAtHeight(*r0, *h0, *r, *h, height));
        const auto clean = byTime.find(f.time);
        if (c && clean != byTime.end()) {
            const Sample& s = *clean->second;
            out_wrist.push_back(transformPoint(*c, wrist) - swayAtHeight(s0.clean[index(BodyPart::Root)],
                                                                         s0.clean[index(BodyPart::Head)],
                                                                         s.clean[index(BodyPart::Root)],
                                                                         s.clean[index(BodyPart::Head)], height));
        }
    }
}

void splitPerson(const cohort::Style& style, std::uint64_t seed, std::vector<Split>& out) {
    std::vector<Sample> samples;
    const cohort::Take take = bench::recordWithTruth(style, seed, samples);
    double tposeEnd = -1;
    Profile p;
    try {
        p = calibrateRecording(take.recording, {}, {}, [&](CalibrationStep s, double t) {
            if (s == CalibrationStep::TPose) tposeEnd = t;
        });
    } catch (const InputError&) {
        return;
    }
    const cohort::Truth& truth = take.truth;
    const CalibrationErrors e = cohort::compare(p, truth);
    // The user's frame from the truth: up, and forward square to the line between the shoulders.
    const Vec3 up(0, 1, 0);
    const Vec3 across = truth.shoulderCentre[cohort::kRight] - truth.shoulderCentre[cohort::kLeft];
    const Vec3 forward = glm::normalize(glm::cross(up, Vec3(across.x, 0, across.z)));
    // The recorded devices by body part, frame by frame.
    const PerBodyPart<int> device = bench::devicesByRole(take);
    const Vec3 wrist = take.recording.wristOffset;
    auto at = [](const std::vector<Sample>& s, double t) {
        return std::min_element(s.begin(), s.end(), [&](const Sample& a, const Sample& b) {
            return std::abs(a.t - t) < std::abs(b.t - t);
        });
    };
    const Sample& s0 = *at(samples, tposeEnd);
    std::map<double, const Sample*> byTime;  // the frames are the samples' times
    for (const Sample& s : samples) byTime[s.t] = &s;
    const double height = 0.5 * (transformPoint(s0.clean[index(BodyPart::LeftHand)], wrist).y +
                                 transformPoint(s0.clean[index(BodyPart::RightHand)], wrist).y);
    for (int side = 0; side < 2; ++side) {
        const auto& fit = p.fit[static_cast<int>(side ? FitName::RightShoulder : FitName::LeftShoulder)];
        if (!fit) continue;
        const double end = tposeEnd + fit->seconds;
        const BodyPart hand = side ? BodyPart::RightHand : BodyPart::LeftHand;
        std::vector<Vec3> girdle, sway;
        double trunkLeft2 = 0, girdle2 = 0;
        int n = 0;
        for (const Sample& s : samples) {
            if (s.t <= tposeEnd || s.t > end) continue;
            const Vec3 trunk = s.joints.shouldersAtRest[side] - s0.joints.shouldersAtRest[side];
            const Vec3 own = (s.joints.shoulders[side] - s.joints.shouldersAtRest[side]) -
                             (s0.joints.shoulders[side] - s0.joints.shouldersAtRest[side]);
            const Vec3 est = swayAtHeight(s0.clean[index(BodyPart::Root)], s0.clean[index(BodyPart::Head)],
                                          s.clean[index(BodyPart::Root)], s.clean[index(BodyPart::Head)], height);
            const Vec3 w = s.joints.wrists[side];
            girdle.push_back(w - trunk);
            sway.push_back(w - est);
            trunkLeft2 += glm::dot(trunk - est, trunk - est);
            girdle2 += glm::dot(own, own);
            ++n;
        }
        std::vector<Vec3> noisyWrist, noisy;
        recordedPoints(take, device, s0, byTime, hand, tposeEnd, end, height, noisyWrist, noisy);
        const Vec3 t0 = truth.shoulderCentre[side];
        out.push_back({style.name + " #" + std::to_string(seed), side, 100 * e.shoulderCentre[side],
                       fitError(girdle, up, forward, t0), fitError(sway, up, forward, t0),
                       fitError(noisyWrist, up, forward, t0), fitError(noisy, up, forward, t0),
                       n ? 1000 * std::sqrt(trunkLeft2 / n) : NAN, n ? 1000 * std::sqrt(girdle2 / n) : NAN});
    }
}

}  // namespace

int main(int argc, char** argv) {
    bench::SplitFlags flags{.worst = 5};
    double driftScale = 1, jitterScale = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (flags.read(argc, argv, i)) continue;
        if (a == "--drift" && i + 1 < argc) driftScale = std::atof(argv[++i]);
        else if (a == "--jitter" && i + 1 < argc) jitterScale = std::atof(argv[++i]);
        else {
            std::fprintf(stderr, "usage: cohort-shoulder-split [--half tuning|testing] [--people N] [--worst K] [--drift S] [--jitter S]\n");
            return 2;
        }
    }
    std::vector<cohort::Style> styles = cohort::styles(flags.half);
    for (cohort::Style& s : styles) {
        s.driftMm *= driftScale;
        s.jitterMm *= jitterScale;
    }
    std::vector<Split> all;
    for (size_t k = 0; k < styles.size(); ++k)
        for (int n = 0; n < flags.people; ++n) splitPerson(styles[k], cohort::personSeed(flags.half, k, n), all);
    std::sort(all.begin(), all.end(), [](const Split& a, const Split& b) { return a.flow > b.flow; });
    std::printf("shoulder centre error (cm) of the fitted rule, and of the girdle fit on the same samples with the truth:\n"
                "  girdle: true wrists, true trunk motion out (what the girdle law misses)\n"
                "  sway:   true wrists, the flow's sway estimate out (+ what the sway removal leaves)\n"
                "  wrist:  recorded wrists, the sway estimate from the true devices (+ the controller's jitter, drift, jumps)\n"
                "  noise:  recorded wrists and devices (+ the root tracker's and HMD's too)\n"
                "  trunk left: RMS of the trunk's true motion minus the sway estimate; girdle: RMS of the girdle's own motion (mm)\n\n");
    std::printf("%-30s %-5s %6s %7s %6s %6s %6s %10s %7s\n", "person", "side", "flow", "girdle", "sway", "wrist", "noise",
                "trunk left", "girdle");
    for (int i = 0; i < std::min<int>(flags.worst, static_cast<int>(all.size())); ++i) {
        const Split& s = all[i];
        std::printf("%-30s %-5s %6.2f %7.2f %6.2f %6.2f %6.2f %10.1f %7.1f\n", s.who.c_str(), s.side ? "right" : "left",
                    s.flow, s.girdle, s.sway, s.wristNoise, s.noise, s.trunkLeftMm, s.girdleMm);
    }
    return 0;
}
