// The accuracy evaluation of steps 1 and 2 over simulated users (README, "Accuracy"): every
// user is a different body (1.2 m child to 2.1 m adult, asymmetric arms), in a different place
// and facing, with a different style of moving; each is calibrated with both stopping rules
// and compared with the truth.
//
// usage: calibration-accuracy [--users N] [--first-seed S] [--shrug SCALE] [--verbose]
// --shrug scales how far each user's shoulders rise with the arms (1: 0.8 to 2 cm at 90 degrees)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "figures.h"
#include "capture_overrides.h"
#include "calibration_truth.h"
#include "error.h"
#include "random_users.h"
#include "simulation.h"

namespace {

using namespace fa;

double gShrugScale = 1.0;
CalibrationOptions gFitted{StoppingRule::Fitted};

SimulatedBody randomBody(std::uint64_t seed, int i, int users) {
    return bench::randomBody(seed, i, users, gShrugScale);
}

struct Result {
    bool ok = false;
    std::string error;
    CalibrationErrors e;
    double shoulderSeconds = 0, neckSeconds = 0;
};

Result run(const Simulation& sim, StoppingRule rule) {
    Result r;
    try {
        const Profile p = calibrateRecording(sim.recording, rule == StoppingRule::Fitted ? gFitted : CalibrationOptions{rule});
        r.e = compareWithTruth(p, sim.calibration);
        r.shoulderSeconds = std::max(p.fit[0]->seconds, p.fit[1]->seconds);
        r.neckSeconds = p.fit[2] ? p.fit[2]->seconds : 0;
        r.ok = true;
    } catch (const InputError& e) {
        r.error = e.what();
    }
    return r;
}

using bench::median;
using bench::worst;

}  // namespace

int main(int argc, char** argv) {
    bench::Population population{24};
    bool verbose = false;
    for (int i = 1; i < argc; ++i) {
        if (population.read(argc, argv, i)) continue;
        if (!std::strcmp(argv[i], "--verbose")) verbose = true;
        else if (!std::strcmp(argv[i], "--shrug") && i + 1 < argc) gShrugScale = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--set") && i + 1 < argc && bench::setCaptureParam(gFitted, argv[i + 1])) ++i;
        else { std::fprintf(stderr, "usage: calibration-accuracy [--users N] [--first-seed S] [--shrug SCALE] [--verbose] [--set shoulders|neck|hips.FIELD=VALUE]\n"); return 2; }
    }
    const auto [users, first] = population;

    const StoppingRule rules[2] = {StoppingRule::Fitted, StoppingRule::Paper};
    std::printf("%d simulated users, statures 1.2 to 2.1 m, every facing; errors against the truth\n\n", users);
    std::printf("%-7s %6s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %8s %8s\n", "rule", "roles", "shoulder", "shoulder",
                "arm", "arm", "neck", "neck", "hip", "hip", "head", "eye", "arms", "head");
    std::printf("%-7s %6s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %8s %8s\n", "", "right", "med cm", "max cm", "med cm",
                "max cm", "med cm", "max cm", "med cm", "max cm", "max cm", "max cm", "med s", "med s");
    int failures = 0;
    for (StoppingRule rule : rules) {
        std::vector<double> shoulder, arm, neck, hip, head, eye, armSec, neckSec;
        int rolesRight = 0, done = 0;
        for (int i = 0; i < users; ++i) {
            const std::uint64_t seed = first + i;
            const Simulation sim = simulate(SimScript::Calibration, randomBody(seed, i, users), seed);
            const Result r = run(sim, rule);
            if (!r.ok) {
                std::printf("  user %d (%s): %s\n", i, stoppingRuleName(rule), r.error.c_str());
                ++failures;
                continue;
            }
            ++done;
            rolesRight += r.e.rolesRight;
            for (int s = 0; s < 2; ++s) {
                shoulder.push_back(r.e.shoulderCentre[s] * 100);
                arm.push_back(std::abs(r.e.armLength[s]) * 100);
            }
            neck.push_back(r.e.neckCentre * 100);
            for (int s = 0; s < 2; ++s)
                if (r.e.hipCentre[s]) hip.push_back(*r.e.hipCentre[s] * 100);
            head.push_back(r.e.headCentre * 100);
            eye.push_back(std::abs(r.e.eyeHeight) * 100);
            armSec.push_back(r.shoulderSeconds);
            neckSec.push_back(r.neckSeconds);
            if (verbose)
                std::printf("  user %2d %-6s shoulders %.2f %.2f cm, arms %+.2f %+.2f cm, neck %.2f cm, head %.2f cm, "
                            "eye %+.2f cm, %.1f s / %.1f s\n",
                            i, stoppingRuleName(rule), r.e.shoulderCentre[0] * 100, r.e.shoulderCentre[1] * 100,
                            r.e.armLength[0] * 100, r.e.armLength[1] * 100, r.e.neckCentre * 100,
                            r.e.headCentre * 100, r.e.eyeHeight * 100, r.shoulderSeconds, r.neckSeconds);
        }
        std::printf("%-7s %3d/%-2d %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %8.1f %8.1f\n",
                    stoppingRuleName(rule), rolesRight, done, median(shoulder), worst(shoulder), median(arm),
                    worst(arm), median(neck), worst(neck), median(hip), worst(hip), worst(head), worst(eye),
                    median(armSec), median(neckSec));
        std::printf("%-7s %6s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %8.1f %8.1f  (worst seconds)\n", "", "", "", "", "",
                    "", "", "", "", "", "", "", worst(armSec), worst(neckSec));
    }
    return failures ? 1 : 0;
}
