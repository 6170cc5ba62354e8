// Calibration on the second, independent family of simulated people (engine/cohort/, README
// "Accuracy on people the tuning never saw"): every style of one half of the cohort's styles,
// each performed by its own people, recorded as a fixed script that does not wait for
// prompts, calibrated with both stopping rules and compared with the truth; then the avatar
// fitted to each (the ten presets) and placed at the walk-in, its joints against the person's.
// The stop rules' constants are chosen on --half tuning; the README reports --half testing.
//
// usage: cohort-accuracy [--half tuning|testing] [--people N] [--style NAME] [--verbose] [--no-walkin]
//                        [--only 2a|2b|2c] [--fitted-only] [--glitch]
//                        [--set shoulders|neck|hips.FIELD=VALUE]...
// --set overrides a capture parameter of the fitted rule for tuning (fields: fittedMinPoints,
// minCapDeg, maxCentreStdError, stableOver, stableWithin, minTurns, d, fittedD,
// maxRms, minSweepDeg, outliers.k, outliers.floor).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "figures.h"
#include "recording_edits.h"
#include "capture_overrides.h"
#include "cohort.h"
#include "cohort_compare.h"
#include "error.h"
#include "procedural_avatar.h"
#include "skeleton_fit.h"
#include "walkin_offsets.h"

namespace {

using namespace fa;

using bench::median;
using bench::worst;

struct Figures {
    int people = 0, calibrated = 0, rolesRight = 0, withHips = 0;
    int unfinishedShoulders = 0;  // taken as they stood when the arms hung still (2a unfinished)
    std::vector<double> unfinishedHips;  // cm, hips taken from a fit 2c ended with
    std::vector<double> mirroredHips;    // cm, hips mirrored from the other
    std::vector<double> shoulder, arm, neck, hip, head, eye, width, seconds2a, seconds2b, seconds2c;
    std::vector<double> walkHip, walkKnee, walkShoulder, walkWrist, walkAnkle;
    std::vector<double> walkHipLLeg, walkKneeLLeg;  // people without hips (L_leg)
    std::vector<std::string> failures;
};

void addWalkin(Figures& f, const Profile& profile, const cohort::Truth& truth) {
    for (const std::string& preset : presetNames()) {
        const Skeleton avatar = makeProceduralSkeleton(*presetProportions(preset), preset);
        const FittedSkeleton fitted = fitSkeleton(avatar, profile, ScalingMethod::Fitted);
        const WalkinResult w = computeWalkinOffsets(profile, fitted, preset, ScalingMethod::Fitted, WalkinMode::Measured);
        const auto& model = w.model;  // as step 4 posed it
        auto placed = [&](HumanBone b) { return transformPoint(w.placement, Vec3(model[fitted.skeleton.bone[index(b)]][3])); };
        for (int s = 0; s < 2; ++s) {
            const bool left = s == cohort::kLeft;
            f.walkShoulder.push_back(100 * glm::distance(placed(left ? HumanBone::LeftUpperArm : HumanBone::RightUpperArm), truth.shoulders[s]));
            f.walkWrist.push_back(100 * glm::distance(placed(left ? HumanBone::LeftHand : HumanBone::RightHand), truth.wrists[s]));
            f.walkHip.push_back(100 * glm::distance(placed(left ? HumanBone::LeftUpperLeg : HumanBone::RightUpperLeg), truth.hips[s]));
            f.walkKnee.push_back(100 * glm::distance(placed(left ? HumanBone::LeftLowerLeg : HumanBone::RightLowerLeg), truth.knees[s]));
            f.walkAnkle.push_back(100 * glm::distance(placed(left ? HumanBone::LeftFoot : HumanBone::RightFoot), truth.ankles[s]));
            if (!profile.hips) {  // the paper's L_leg: what the hips' fallback costs
                f.walkHipLLeg.push_back(f.walkHip.back());
                f.walkKneeLLeg.push_back(f.walkKnee.back());
            }
        }
    }
}

// --only 2a|2b|2c: the other exercises skipped from the start (`skip` events at 0 s), so that
// one exercise's rule is measured without another's failures hiding it (2a always runs: the
// flow needs the shoulders before anything else).
std::string gOnly;
bool gFittedOnly = false;

Recording onlyUpTo(Recording r) {
    if (gOnly.empty()) return r;
    std::vector<RecordingEvent> skips;
    if (gOnly == "2a" || gOnly == "2c") skips.push_back({0.0, "skip", "2b"});
    if (gOnly == "2a" || gOnly == "2b") skips.push_back({0.0, "skip", "2c"});
    r.events.insert(r.events.begin(), skips.begin(), skips.end());
    return r;
}

void run(Figures& f, const cohort::Take& take, const CalibrationOptions& options, bool walkin, const std::string& who,
         bool verbose) {
    ++f.people;
    Profile p;
    try {
        p = calibrateRecording(onlyUpTo(take.recording), options);
    } catch (const InputError& e) {
        f.failures.push_back(who + ": " + e.what());
        return;
    }
    ++f.calibrated;
    const CalibrationErrors e = cohort::compare(p, take.truth);
    f.rolesRight += e.rolesRight;
    for (int s = 0; s < 2; ++s) {
        f.shoulder.push_back(100 * e.shoulderCentre[s]);
        f.arm.push_back(100 * std::abs(e.armLength[s]));
        if (e.hipCentre[s]) f.hip.push_back(100 * *e.hipCentre[s]);
    }
    f.withHips += p.hips.has_value();
    for (FitName s : {FitName::LeftShoulder, FitName::RightShoulder})
        f.unfinishedShoulders += p.fit[static_cast<int>(s)] && p.fit[static_cast<int>(s)]->unfinished.has_value();
    f.neck.push_back(100 * e.neckCentre);
    f.head.push_back(100 * e.headCentre);
    f.eye.push_back(100 * std::abs(e.eyeHeight));
    f.width.push_back(100 * std::abs(e.shoulderWidth));
    auto seconds = [&](FitName a, std::optional<FitName> b) {
        double s = p.fit[static_cast<int>(a)] ? p.fit[static_cast<int>(a)]->seconds : NAN;
        if (b && p.fit[static_cast<int>(*b)]) s = std::fmax(s, p.fit[static_cast<int>(*b)]->seconds);  // one hip may be mirrored, with no fit
        return s;
    };
    f.seconds2a.push_back(seconds(FitName::LeftShoulder, FitName::RightShoulder));
    if (p.fit[static_cast<int>(FitName::Neck)]) f.seconds2b.push_back(seconds(FitName::Neck, std::nullopt));
    if (p.hips) f.seconds2c.push_back(seconds(FitName::LeftHip, FitName::RightHip));
    if (walkin && p.walkin) addWalkin(f, p, take.truth);
    for (int s = 0; s < 2; ++s) {  // hips taken from a fit 2c ended with (unfinished): error against uncertainty
        const auto& fit = p.fit[static_cast<int>(s ? FitName::RightHip : FitName::LeftHip)];
        if (!fit && e.hipCentre[s]) f.mirroredHips.push_back(100 * *e.hipCentre[s]);  // no fit of its own: the other mirrored
        if (!fit || !fit->unfinished || !e.hipCentre[s]) continue;
        f.unfinishedHips.push_back(100 * *e.hipCentre[s]);
        if (verbose)
            std::printf("    %-28s %s hip unfinished: %.2f cm off, uncertainty %.1f mm (%s)\n", who.c_str(),
                        s ? "right" : "left", 100 * *e.hipCentre[s], 1000 * fit->centreUncertainty.value_or(NAN),
                        fit->unfinished->c_str());
    }
    if (verbose)
        std::printf("    %-28s shoulders %.2f %.2f cm, arms %+.2f %+.2f cm, width %+.2f cm, neck %.2f cm, hips %s, 2a %.1f s\n",
                    who.c_str(), 100 * e.shoulderCentre[0], 100 * e.shoulderCentre[1], 100 * e.armLength[0],
                    100 * e.armLength[1], 100 * e.shoulderWidth, 100 * e.neckCentre,
                    e.hipCentre[0] ? (std::to_string(100 * *e.hipCentre[0]).substr(0, 4) + " " +
                                      std::to_string(100 * *e.hipCentre[1]).substr(0, 4) + " cm")
                                         .c_str()
                                   : "none",
                    f.seconds2a.back());
}

// --glitch: every take again with one more tracking jump, 30 cm for 2 samples, on the right
// controller halfway through the arm circles (a reflection), against the take without it:
// whether it still calibrates, and how far each joint moved.
struct GlitchFigures {
    int takes = 0, calibrated = 0;
    std::vector<double> moved;  // millimetres, the largest joint movement of each take
};

void runGlitch(GlitchFigures& g, const cohort::Take& take, const CalibrationOptions& options) {
    double start = 0, end = 0;
    for (const cohort::Phase& p : take.phases)
        if (p.name == "arm_circles") { start = p.settled; end = p.end; }
    const int hand = bench::deviceWithId(take.recording, take.truth.roles[index(BodyPart::RightHand)]);
    const Recording glitched = bench::withJump(take.recording, hand, 0.5 * (start + end), 2, Vec3(0.18, 0.2, -0.1));
    ++g.takes;
    Profile clean, p;
    try {
        clean = calibrateRecording(take.recording, options);
    } catch (const InputError&) {
        --g.takes;  // not calibrated without the jump either: nothing to compare
        return;
    }
    try {
        p = calibrateRecording(glitched, options);
    } catch (const InputError&) {
        return;
    }
    ++g.calibrated;
    double worst = std::max({glm::distance(p.joints.leftShoulder, clean.joints.leftShoulder),
                             glm::distance(p.joints.rightShoulder, clean.joints.rightShoulder),
                             glm::distance(p.joints.neck, clean.joints.neck)});
    if (p.hips && clean.hips)
        worst = std::max({worst, glm::distance(p.hips->leftInRoot, clean.hips->leftInRoot),
                          glm::distance(p.hips->rightInRoot, clean.hips->rightInRoot)});
    g.moved.push_back(1000 * worst);
}

void printRow(const char* label, const Figures& f) {
    std::printf("%-22s %3d/%-3d %3d %5.2f/%5.2f %5.2f/%5.2f %5.2f/%5.2f %3d %5.2f/%5.2f %5.2f %5.2f %5.2f %5.1f/%5.1f %5.1f %5.1f\n",
                label, f.calibrated, f.people, f.rolesRight, median(f.shoulder), worst(f.shoulder), median(f.arm),
                worst(f.arm), median(f.neck), worst(f.neck), f.withHips, median(f.hip), worst(f.hip), worst(f.eye),
                worst(f.width), worst(f.head), median(f.seconds2a), worst(f.seconds2a), median(f.seconds2b),
                median(f.seconds2c));
}

void merge(Figures& into, const Figures& f) {
    into.people += f.people;
    into.calibrated += f.calibrated;
    into.rolesRight += f.rolesRight;
    into.withHips += f.withHips;
    into.unfinishedShoulders += f.unfinishedShoulders;
    auto add = [](std::vector<double>& a, const std::vector<double>& b) { a.insert(a.end(), b.begin(), b.end()); };
    add(into.shoulder, f.shoulder); add(into.arm, f.arm); add(into.neck, f.neck); add(into.hip, f.hip);
    add(into.head, f.head); add(into.eye, f.eye); add(into.width, f.width); add(into.seconds2a, f.seconds2a);
    add(into.seconds2b, f.seconds2b); add(into.seconds2c, f.seconds2c); add(into.walkHip, f.walkHip);
    add(into.walkKnee, f.walkKnee); add(into.walkShoulder, f.walkShoulder); add(into.walkWrist, f.walkWrist);
    add(into.walkAnkle, f.walkAnkle); add(into.unfinishedHips, f.unfinishedHips); add(into.mirroredHips, f.mirroredHips);
    add(into.walkHipLLeg, f.walkHipLLeg); add(into.walkKneeLLeg, f.walkKneeLLeg);
    into.failures.insert(into.failures.end(), f.failures.begin(), f.failures.end());
}

}  // namespace

int main(int argc, char** argv) {
    cohort::Half half = cohort::Half::Testing;
    int people = 6;
    bool verbose = false, walkin = true, glitch = false;
    std::string only;
    CalibrationOptions fitted{StoppingRule::Fitted};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--half" && i + 1 < argc) {
            const std::string h = argv[++i];
            if (h != "tuning" && h != "testing") { std::fprintf(stderr, "--half: tuning or testing\n"); return 2; }
            half = h == "tuning" ? cohort::Half::Tuning : cohort::Half::Testing;
        } else if (a == "--people" && i + 1 < argc) people = std::atoi(argv[++i]);
        else if (a == "--style" && i + 1 < argc) only = argv[++i];
        else if (a == "--verbose") verbose = true;
        else if (a == "--no-walkin") walkin = false;
        else if (a == "--only" && i + 1 < argc) gOnly = argv[++i];
        else if (a == "--fitted-only") gFittedOnly = true;
        else if (a == "--glitch") glitch = true;
        else if (a == "--set" && i + 1 < argc) {
            if (!bench::setCaptureParam(fitted, argv[++i])) { std::fprintf(stderr, "--set: cannot set '%s'\n", argv[i]); return 2; }
        } else {
            std::fprintf(stderr, "usage: cohort-accuracy [--half tuning|testing] [--people N] [--style NAME] [--verbose] "
                                 "[--no-walkin] [--only 2a|2b|2c] [--fitted-only] [--glitch] [--set shoulders|neck|hips.FIELD=VALUE]...\n");
            return 2;
        }
    }
    const std::uint64_t firstSeed = cohort::firstSeedOf(half);
    std::vector<cohort::Style> styles = cohort::styles(half);
    // Each style's people: the seeds its row has in a run of its whole half, so that --style NAME
    // shows the same people as that row (the report style, in no half, the half's first row's).
    std::vector<std::uint64_t> seedsFrom;
    for (size_t k = 0; k < styles.size(); ++k) seedsFrom.push_back(cohort::personSeed(half, k, 0));
    if (!only.empty()) {
        const std::optional<cohort::Style> s = cohort::findStyle(only);
        if (!s) { std::fprintf(stderr, "no style '%s'\n", only.c_str()); return 2; }
        std::uint64_t from = firstSeed;
        for (cohort::Half h : {cohort::Half::Tuning, cohort::Half::Testing})
            for (size_t k = 0; k < cohort::styles(h).size(); ++k)
                if (cohort::styles(h)[k].name == only) from = cohort::personSeed(h, k, 0);
        styles = {*s};
        seedsFrom = {from};
    }
    std::printf("the cohort's %s half: %zu styles, %d people each (seeds from %llu); errors against the truth, cm\n\n",
                half == cohort::Half::Tuning ? "tuning" : "testing", styles.size(), people,
                static_cast<unsigned long long>(seedsFrom.front()));
    const StoppingRule rules[2] = {StoppingRule::Fitted, StoppingRule::Paper};
    std::map<int, Figures> total;
    for (StoppingRule rule : rules) {
        if (gFittedOnly && rule == StoppingRule::Paper) continue;
        CalibrationOptions options = rule == StoppingRule::Fitted ? fitted : CalibrationOptions{StoppingRule::Paper};
        std::printf("rule %s\n%-22s %7s %3s %11s %11s %11s %3s %11s %5s %5s %5s %11s %5s %5s\n", stoppingRuleName(rule),
                    "style", "calib", "ids", "shoulder", "arm", "neck", "hip", "hip", "eye", "width", "head", "2a s",
                    "2b s", "2c s");
        std::printf("%-22s %7s %3s %11s %11s %11s %3s %11s %5s %5s %5s %11s %5s %5s\n", "", "", "", "med/max", "med/max",
                    "med/max", "n", "med/max", "max", "max", "max", "med/max", "med", "med");
        Figures all;
        for (size_t k = 0; k < styles.size(); ++k) {
            Figures f;
            for (int n = 0; n < people; ++n) {
                const std::uint64_t seed = seedsFrom[k] + static_cast<std::uint64_t>(n);
                const cohort::Person person = cohort::drawPerson(seed);
                const cohort::Take take = cohort::record(person, styles[k], seed);
                run(f, take, options, walkin && rule == StoppingRule::Fitted,
                    styles[k].name + " #" + std::to_string(seed), verbose);
            }
            printRow(styles[k].name.c_str(), f);
            merge(all, f);
        }
        printRow("all", all);
        if (rule == StoppingRule::Fitted)
            std::printf("shoulders taken unfinished (2a ended by the arms hanging still): %d of %d\n", all.unfinishedShoulders,
                        2 * all.calibrated);
        std::printf("head centre (C_head, in the HMD's frame) median / worst: %.2f / %.2f cm\n", median(all.head),
                    worst(all.head));
        for (const std::string& failure : all.failures) std::printf("  not calibrated: %s\n", failure.c_str());
        if (rule == StoppingRule::Fitted && !all.walkHip.empty())
            std::printf("walk-in T-pose, the ten presets fitted, avatar joints vs truth (median / worst cm): shoulders "
                        "%.2f / %.2f, wrists %.2f / %.2f, hips %.2f / %.2f, knees %.2f / %.2f, ankles %.2f / %.2f\n",
                        median(all.walkShoulder), worst(all.walkShoulder), median(all.walkWrist), worst(all.walkWrist),
                        median(all.walkHip), worst(all.walkHip), median(all.walkKnee), worst(all.walkKnee),
                        median(all.walkAnkle), worst(all.walkAnkle));
        if (rule == StoppingRule::Fitted && !all.walkHipLLeg.empty())
            std::printf("  of them the %d people with L_leg (no hips): hips %.2f / %.2f (best %.2f), knees %.2f / %.2f\n",
                        static_cast<int>(all.walkHipLLeg.size() / (2 * presetNames().size())), median(all.walkHipLLeg),
                        worst(all.walkHipLLeg), *std::min_element(all.walkHipLLeg.begin(), all.walkHipLLeg.end()),
                        median(all.walkKneeLLeg), worst(all.walkKneeLLeg));
        if (rule == StoppingRule::Fitted && !all.unfinishedHips.empty())
            std::printf("hips taken from a fit 2c ended with (unfinished): %d, %.2f / %.2f cm\n",
                        static_cast<int>(all.unfinishedHips.size()), median(all.unfinishedHips), worst(all.unfinishedHips));
        if (rule == StoppingRule::Fitted && !all.mirroredHips.empty())
            std::printf("hips mirrored from the other: %d, %.2f / %.2f cm\n", static_cast<int>(all.mirroredHips.size()),
                        median(all.mirroredHips), worst(all.mirroredHips));
        std::printf("\n");
        total[static_cast<int>(rule)] = all;
    }
    if (glitch) {
        GlitchFigures g;
        for (size_t k = 0; k < styles.size(); ++k)
            for (int n = 0; n < people; ++n) {
                const std::uint64_t seed = seedsFrom[k] + static_cast<std::uint64_t>(n);
                runGlitch(g, cohort::record(cohort::drawPerson(seed), styles[k], seed), fitted);
            }
        std::printf("a 30 cm jump of 2 samples on the right controller in the arm circles (fitted rule): %d of %d takes "
                    "that calibrate without it still calibrate; the largest joint movement median %.2f mm, worst %.2f mm\n\n",
                    g.calibrated, g.takes, median(g.moved), worst(g.moved));
    }
    std::printf("styles:\n");
    for (const cohort::Style& s : styles) std::printf("  %s\n", s.describe().c_str());
    if (verbose) {
        std::printf("people:\n");
        for (size_t k = 0; k < styles.size(); ++k)
            for (int n = 0; n < people; ++n)
                std::printf("  %s\n", cohort::drawPerson(seedsFrom[k] + static_cast<std::uint64_t>(n)).describe().c_str());
    }
    return 0;
}
