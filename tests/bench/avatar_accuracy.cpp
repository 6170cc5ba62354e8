// Steps 3 and 4 against the truth (README, "Fitted avatars"): simulated users of varied
// proportions are calibrated, each of the ten presets is fitted to them (or only scaled
// uniformly) and coupled at the walk-in (from the measured joints, or the paper's way), and
// the avatar's joints in its walk-in T-pose are compared with the user's true joints then.
//
// usage: avatar-accuracy [--users N] [--first-seed S] [--off CM]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "calibration_flow.h"
#include "figures.h"
#include "procedural_avatar.h"
#include "simulation.h"
#include "walkin_offsets.h"

namespace {

using namespace fa;

SimulatedBody variedBody(std::uint64_t seed) {
    std::mt19937_64 rng(seed * 104729 + 3);
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    SimulatedBody b = scaledStandardBody(uniform(1.45, 1.85));
    b.shoulderWidth *= uniform(0.85, 1.15);
    b.armLengthLeft *= uniform(0.93, 1.07);
    b.armLengthRight = b.armLengthLeft + uniform(-0.015, 0.015);
    const double legs = uniform(0.94, 1.06);
    b.hipHeight *= legs;
    b.kneeHeight *= legs;
    return b;
}

struct Errors {
    std::vector<double> shoulder, wrist, hip, knee, ankle;
};

using bench::median;
using bench::worst;

}  // namespace

int main(int argc, char** argv) {
    bench::Population population{12};
    double offCm = 1.0;
    for (int i = 1; i < argc; ++i) {
        if (population.read(argc, argv, i)) continue;
        if (!std::strcmp(argv[i], "--off") && i + 1 < argc) offCm = std::atof(argv[++i]);
        else { std::fprintf(stderr, "usage: avatar-accuracy [--users N] [--first-seed S] [--off CM]\n"); return 2; }
    }
    const auto [users, first] = population;
    struct Condition { ScalingMethod method; WalkinMode walkin; bool paperLegs; const char* label; };
    const Condition conditions[] = {{ScalingMethod::Fitted, WalkinMode::Measured, false, "fitted, measured walk-in"},
                                    {ScalingMethod::Fitted, WalkinMode::Paper, false, "fitted, paper walk-in"},
                                    {ScalingMethod::Fitted, WalkinMode::Paper, true, "fitted, paper legs and walk-in"},
                                    {ScalingMethod::Uniform, WalkinMode::Measured, false, "uniform, measured walk-in"},
                                    {ScalingMethod::Uniform, WalkinMode::Paper, false, "uniform, paper walk-in"}};
    std::map<std::string, Errors> byCondition;
    std::map<std::string, Errors> uniformByPreset;
    for (int u = 0; u < users; ++u) {
        const std::uint64_t seed = first + u;
        SimulationOptions options;
        // Each user stands offCm off inside the avatar, in a direction of their own.
        const double a = 2.399963 * u;
        options.walkinMisalignment = Vec3(std::cos(a), 0, std::sin(a)) * (offCm / 100.0);
        const Simulation sim = simulate(SimScript::Calibration, variedBody(seed), seed, options);
        const Profile profile = calibrateRecording(sim.recording, {});
        const SimJoints* truth = nullptr;
        for (const SimTruthFrame& f : sim.truth)
            if (f.time == profile.walkin->time) truth = &f.joints;
        for (const std::string& preset : presetNames()) {
            const Skeleton avatar = makeProceduralSkeleton(*presetProportions(preset), preset);
            for (const Condition& c : conditions) {
                // The paper's legs: no step 2c, the leg chains fitted to L_leg.
                Profile used = profile;
                if (c.paperLegs) {
                    used.hips.reset();
                    used.joints.leftHip.reset();
                    used.joints.rightHip.reset();
                }
                const FittedSkeleton fitted = fitSkeleton(avatar, used, c.method);
                const WalkinResult w = computeWalkinOffsets(used, fitted, preset, c.method, c.walkin);
                const auto& model = w.model;  // as step 4 posed it
                auto placed = [&](HumanBone b) { return transformPoint(w.placement, Vec3(model[fitted.skeleton.bone[index(b)]][3])); };
                Errors& e = byCondition[c.label];
                for (int s = 0; s < 2; ++s) {
                    const bool left = s == 0;
                    e.shoulder.push_back(100 * glm::distance(placed(left ? HumanBone::LeftUpperArm : HumanBone::RightUpperArm), truth->upperArm[s]));
                    e.wrist.push_back(100 * glm::distance(placed(left ? HumanBone::LeftHand : HumanBone::RightHand), truth->hand[s]));
                    e.hip.push_back(100 * glm::distance(placed(left ? HumanBone::LeftUpperLeg : HumanBone::RightUpperLeg), truth->upperLeg[s]));
                    e.knee.push_back(100 * glm::distance(placed(left ? HumanBone::LeftLowerLeg : HumanBone::RightLowerLeg), truth->lowerLeg[s]));
                    e.ankle.push_back(100 * glm::distance(placed(left ? HumanBone::LeftFoot : HumanBone::RightFoot), truth->foot[s]));
                }
                if (c.method == ScalingMethod::Uniform && c.walkin == WalkinMode::Measured) {
                    Errors& p = uniformByPreset[preset];
                    const Errors& all = e;
                    p.shoulder.push_back(all.shoulder.end()[-1]); p.shoulder.push_back(all.shoulder.end()[-2]);
                    p.wrist.push_back(all.wrist.end()[-1]); p.wrist.push_back(all.wrist.end()[-2]);
                    p.hip.push_back(all.hip.end()[-1]); p.hip.push_back(all.hip.end()[-2]);
                    p.knee.push_back(all.knee.end()[-1]); p.knee.push_back(all.knee.end()[-2]);
                    p.ankle.push_back(all.ankle.end()[-1]); p.ankle.push_back(all.ankle.end()[-2]);
                }
            }
        }
    }
    std::printf("%d simulated users (statures 1.55-1.99 m, shoulders +-15%%, arms +-7%%, legs +-6%%), each standing %.1f cm off\n"
                "inside the avatar; the ten presets; the avatar's joints in its walk-in T-pose against the true joints,\n"
                "median / worst in cm\n\n",
                users, offCm);
    std::printf("%-31s %13s %13s %13s %13s %13s\n", "", "shoulders", "wrists", "hips", "knees", "ankles");
    auto row = [](const char* label, const Errors& e) {
        std::printf("%-31s %5.2f / %5.2f %5.2f / %5.2f %5.2f / %5.2f %5.2f / %5.2f %5.2f / %5.2f\n", label,
                    median(e.shoulder), worst(e.shoulder), median(e.wrist), worst(e.wrist), median(e.hip), worst(e.hip),
                    median(e.knee), worst(e.knee), median(e.ankle), worst(e.ankle));
    };
    for (const Condition& c : conditions) row(c.label, byCondition[c.label]);
    std::printf("\nuniform (measured walk-in), by preset:\n");
    for (const std::string& preset : presetNames()) row(preset.c_str(), uniformByPreset[preset]);
    return 0;
}
