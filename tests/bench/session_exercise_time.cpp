// How long the simulated first-time user exercises in the guided session (README, "The guided
// session"): seeds FIRST..FIRST+N-1 of the standard body, each through runGuidedSession, the
// exercise time (2a + 2b + 2c, prompt to convergence) and the whole calibration (T-pose prompt
// to walk-in press), with the errors against the truth. A command, not a test.
//   session-exercise-time [N] [FIRST]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "calibration_truth.h"
#include "guided_session.h"

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 24;
    const int first = argc > 2 ? std::atoi(argv[2]) : 1;
    std::vector<double> exercise, whole, shoulder, arm, neck;
    std::printf("seed  2a s  2b s  2c s  exercise s  calibration s  shoulder mm  arm mm  neck mm\n");
    for (int seed = first; seed < first + n; ++seed) {
        fa::GuidedSessionOptions o;
        o.seed = static_cast<std::uint64_t>(seed);
        const fa::GuidedSessionResult r = fa::runGuidedSession(o, {});
        const fa::CalibrationErrors e = fa::compareWithTruth(r.profile, *r.truth);
        const double s = std::max(e.shoulderCentre[0], e.shoulderCentre[1]);
        const double a = std::max(std::abs(e.armLength[0]), std::abs(e.armLength[1]));
        std::printf("%4d %5.1f %5.1f %5.1f %10.1f %14.1f %12.1f %7.1f %8.1f\n", seed, r.exercises[0].seconds,
                    r.exercises[1].seconds, r.exercises[2].seconds, r.exerciseSeconds, r.calibrationSeconds, s * 1000,
                    a * 1000, e.neckCentre * 1000);
        exercise.push_back(r.exerciseSeconds);
        whole.push_back(r.calibrationSeconds);
        shoulder.push_back(s);
        arm.push_back(a);
        neck.push_back(e.neckCentre);
    }
    auto medianMax = [](std::vector<double> v, double scale) {
        std::sort(v.begin(), v.end());
        const double median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
        std::printf(" median %.1f, worst %.1f;", median * scale, v.back() * scale);
    };
    std::printf("exercise time s:");
    medianMax(exercise, 1);
    std::printf(" whole calibration s:");
    medianMax(whole, 1);
    std::printf("\nshoulder centre mm:");
    medianMax(shoulder, 1000);
    std::printf(" arm length mm:");
    medianMax(arm, 1000);
    std::printf(" neck centre mm:");
    medianMax(neck, 1000);
    std::printf("\n");
    return 0;
}
