// How long the second family's people exercise in a live session (README, "Accuracy on people
// the tuning never saw"): each person follows the prompts of the calibration flow as it runs
// (engine/cohort's LiveUser), sample by sample, so an exercise lasts until the flow's rule is
// satisfied, as it would with a person in the headset; told that the movement is too small
// (`circle wider`, `swing the leg further`), the person widens it; told which head movement is
// missing (`nod the head more`), they add it; and after 45 s of head
// rotations or leg swings that have not converged they skip them, as the session offers. The exercise time is 2a + 2b + 2c, each
// from the moment the session shows its prompt to the moment the flow moves past it.
//
// usage: cohort-exercise-time [--half tuning|testing] [--people N] [--set shoulders|neck|hips.FIELD=VALUE]...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "capture_overrides.h"
#include "figures.h"
#include "cohort.h"
#include "cohort_compare.h"
#include "error.h"

namespace {

fa::CalibrationOptions gOptions;  // --set: the fitted rule with a capture parameter overridden

using namespace fa;

cohort::Prompt promptFor(CalibrationStep step) {
    switch (step) {
        case CalibrationStep::TPose: return cohort::Prompt::TPose;
        case CalibrationStep::ArmCircles: return cohort::Prompt::ArmCircles;
        case CalibrationStep::HeadRotations: return cohort::Prompt::HeadRotations;
        case CalibrationStep::LegSwings: return cohort::Prompt::LegSwings;
        case CalibrationStep::WalkIn: return cohort::Prompt::WalkIn;
        case CalibrationStep::Done: return cohort::Prompt::Done;
    }
    return cohort::Prompt::None;
}

// How long a person goes on with an exercise that can be skipped before skipping it.
constexpr double kGiveUpSeconds = 45.0;

struct Session {
    int skipped = 0;  // exercises skipped (2b, 2c)
    bool done = false;
    std::string failure;
    double exercise[3] = {0, 0, 0};  // 2a, 2b, 2c seconds
    std::optional<CalibrationErrors> errors;
};

Session runLive(const cohort::Person& person, const cohort::Style& style, std::uint64_t seed, double maxSeconds) {
    Session out;
    cohort::LiveUser user(person, style, seed);
    CalibrationFlow flow(user.devices(), user.wristOffset(), gOptions);
    CalibrationStep shown = CalibrationStep::TPose;
    double shownAt = 0, toldAt = -1e9;
    user.prompt(cohort::Prompt::TPose, 0.0);
    while (user.nextTime() < maxSeconds) {
        const double t = user.nextTime();
        flow.addFrame(user.next());
        // What the session's panel says while the step waits; a person told to move wider
        // does, once they have had a moment to see that it was not enough (every 3 s).
        // Told which head movement is missing (`nod the head more`), they add it or widen it.
        const std::string status = flow.status();
        const auto says = [&](const char* words) { return status.find(words) != std::string::npos; };
        if ((says("wider") || says("further") || says("more")) && t - toldAt > 3.0 && t - shownAt > 3.0) {
            if (says("nod the head")) user.addHeadMove(cohort::HeadMove::Nod, t);
            else if (says("from side to side")) user.addHeadMove(cohort::HeadMove::Shake, t);
            else user.encourage(t);
            toldAt = t;
        }
        // The session offers to skip 2b and 2c; a person whose head rotations or leg swings
        // have not converged after kGiveUpSeconds takes it.
        if ((shown == CalibrationStep::HeadRotations || shown == CalibrationStep::LegSwings) &&
            t - shownAt > kGiveUpSeconds) {
            flow.addEvent({t, "skip", shown == CalibrationStep::HeadRotations ? "2b" : "2c"});
            ++out.skipped;
        }
        if (flow.step() == shown) continue;
        // The flow moved on: the exercise that was shown took this long.
        const int k = shown == CalibrationStep::ArmCircles ? 0 : shown == CalibrationStep::HeadRotations ? 1
                      : shown == CalibrationStep::LegSwings ? 2 : -1;
        if (k >= 0) out.exercise[k] = t - shownAt;
        if (flow.step() == CalibrationStep::LegSwings && shown == CalibrationStep::ArmCircles) out.exercise[1] = 0;
        shown = flow.step();
        shownAt = t;
        user.prompt(promptFor(shown), t);
        if (flow.done()) break;
    }
    if (!flow.done()) {
        out.failure = "not done after " + std::to_string(static_cast<int>(maxSeconds)) + " s: " + flow.status();
        return out;
    }
    out.done = true;
    if (const std::optional<cohort::Truth> truth = user.truth()) out.errors = cohort::compare(flow.profile(), *truth);
    return out;
}

using bench::median;
using bench::worst;

}  // namespace

int main(int argc, char** argv) {
    cohort::Half half = cohort::Half::Testing;
    int people = 3;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--half" && i + 1 < argc) half = std::string(argv[++i]) == "tuning" ? cohort::Half::Tuning : cohort::Half::Testing;
        else if (a == "--people" && i + 1 < argc) people = std::atoi(argv[++i]);
        else if (a == "--set" && i + 1 < argc) {
            if (!bench::setCaptureParam(gOptions, argv[++i])) { std::fprintf(stderr, "--set: cannot set '%s'\n", argv[i]); return 2; }
        }
        else { std::fprintf(stderr, "usage: cohort-exercise-time [--half tuning|testing] [--people N] [--set shoulders|neck|hips.FIELD=VALUE]...\n"); return 2; }
    }
    std::printf("live sessions, the cohort's %s half, %d people a style: exercise seconds (2a + 2b + 2c)\n\n",
                half == cohort::Half::Tuning ? "tuning" : "testing", people);
    std::printf("%-22s %5s %13s %6s %6s %6s %13s %13s %6s\n", "style", "done", "exercise s", "2a s", "2b s", "2c s",
                "shoulder cm", "neck cm", "skips");
    std::printf("%-22s %5s %13s %6s %6s %6s %13s %13s\n", "", "", "med / max", "med", "med", "med", "med / max",
                "med / max");
    std::vector<double> all, allShoulder, allNeck;
    int done = 0, total = 0, totalSkips = 0;
    const std::vector<cohort::Style>& styles = cohort::styles(half);
    for (size_t k = 0; k < styles.size(); ++k) {
        std::vector<double> exercise, a, b, c, shoulder, neck;
        int ok = 0, skips = 0;
        for (int n = 0; n < people; ++n) {
            // Seeds of their own, apart from cohort-accuracy's recordings of the same half.
            const std::uint64_t seed = cohort::personSeed(half, k, n) + 500000;
            const Session s = runLive(cohort::drawPerson(seed), styles[k], seed, 300.0);
            ++total;
            if (!s.done) {
                std::printf("  %s #%llu: %s\n", styles[k].name.c_str(), static_cast<unsigned long long>(seed), s.failure.c_str());
                continue;
            }
            ++ok;
            skips += s.skipped;
            exercise.push_back(s.exercise[0] + s.exercise[1] + s.exercise[2]);
            a.push_back(s.exercise[0]);
            b.push_back(s.exercise[1]);
            c.push_back(s.exercise[2]);
            if (s.errors) {
                for (int side = 0; side < 2; ++side) shoulder.push_back(100 * s.errors->shoulderCentre[side]);
                neck.push_back(100 * s.errors->neckCentre);
            }
        }
        done += ok;
        totalSkips += skips;
        all.insert(all.end(), exercise.begin(), exercise.end());
        allShoulder.insert(allShoulder.end(), shoulder.begin(), shoulder.end());
        allNeck.insert(allNeck.end(), neck.begin(), neck.end());
        std::printf("%-22s %2d/%-2d %6.1f/%6.1f %6.1f %6.1f %6.1f %6.2f/%6.2f %6.2f/%6.2f %6d\n", styles[k].name.c_str(), ok,
                    people, median(exercise), worst(exercise), median(a), median(b), median(c), median(shoulder),
                    worst(shoulder), median(neck), worst(neck), skips);
    }
    std::printf("%-22s %2d/%-2d %6.1f/%6.1f %20s %6.2f/%6.2f %6.2f/%6.2f %6d\n", "all", done, total, median(all), worst(all),
                "", median(allShoulder), worst(allShoulder), median(allNeck), worst(allNeck), totalSkips);
    return 0;
}
