// The seed paper's accuracy evaluation (§4.2.1, §5.1) over a population of simulated users
// (README, "Accuracy in motion"): each user is calibrated, performs the arms and legs
// exercises, and every exercise is replayed through the ten presets by both methods, each with
// its own walk-in offsets; the avatar's joints are also compared with the user's true joints.
// A command, not a timed test.
//
// usage: motion-accuracy [--users N] [--first-seed S]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "accuracy_evaluation.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "error.h"
#include "figures.h"
#include "procedural_avatar.h"
#include "random_users.h"
#include "simulation.h"

namespace {

using namespace fa;

double meanOf(const std::vector<double>& v) { return describe(v).mean; }
double worst(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// Per condition, per user: the exercise means.
struct PerUser {
    std::vector<double> handLeft, handRight, legLeft, kneeSdLeft;
    std::vector<double> handSamples, legSamples;  // left, every sample of every user: Table 1's pooling
};

}  // namespace

int main(int argc, char** argv) {
    bench::Population population{12};
    for (int i = 1; i < argc; ++i) {
        if (population.read(argc, argv, i)) continue;
        std::fprintf(stderr, "usage: motion-accuracy [--users N] [--first-seed S]\n");
        return 2;
    }
    const auto [users, first] = population;
    std::map<std::string, PerUser> byCondition;  // "SA_male fitted"
    const char* jointGroups[][2] = {{"leftUpperArm", "rightUpperArm"}, {"leftHand", "rightHand"},
                                    {"leftUpperLeg", "rightUpperLeg"}, {"leftLowerLeg", "rightLowerLeg"},
                                    {"leftFoot", "rightFoot"}};
    const char* groupNames[] = {"shoulders", "wrists", "hips", "knees", "ankles"};
    // Fitted, all presets: per user and exercise, each group's mean error.
    std::map<std::string, std::vector<double>> truthArms, truthLegs;
    int failed = 0;
    for (int i = 0; i < users; ++i) {
        const std::uint64_t seed = first + std::uint64_t(i);
        // Adults, as the paper's participants and its avatars: 1.50 to 1.95 m.
        const SimulatedBody body = bench::randomBody(seed, i, users, 1.0, 1.50, 1.95);
        try {
            const Simulation cal = simulate(SimScript::Calibration, body, seed);
            const Profile profile = calibrateRecording(cal.recording, {});
            const Simulation arms = simulate(SimScript::Arms, body, seed), legs = simulate(SimScript::Legs, body, seed);
            const JointsTable armsTruth = parseJointsCsv(formatTruthJoints(arms.truth), "arms");
            const JointsTable legsTruth = parseJointsCsv(formatTruthJoints(legs.truth), "legs");
            const RecordedExercise a{samplesByRole(arms.recording, profile, "p", "arms"), arms.recording.wristOffset, &armsTruth};
            const RecordedExercise l{samplesByRole(legs.recording, profile, "p", "legs"), legs.recording.wristOffset, &legsTruth};
            for (const std::string& preset : presetNames())
                for (ScalingMethod m : {ScalingMethod::Uniform, ScalingMethod::Fitted}) {
                    const EvaluationCondition c = evaluateCondition(profile, resolveAvatarSkeleton(preset), preset, m, a, l);
                    PerUser& u = byCondition[preset + " " + scalingMethodName(m)];
                    u.handLeft.push_back(meanOf(c.arms.handDist[0]));
                    u.handRight.push_back(meanOf(c.arms.handDist[1]));
                    u.legLeft.push_back(meanOf(c.legs.legDist[0]));
                    u.kneeSdLeft.push_back(describe(c.legs.kneeAngleDeg[0]).sd);
                    u.handSamples.insert(u.handSamples.end(), c.arms.handDist[0].begin(), c.arms.handDist[0].end());
                    u.legSamples.insert(u.legSamples.end(), c.legs.legDist[0].begin(), c.legs.legDist[0].end());
                    if (m != ScalingMethod::Fitted) continue;
                    for (int g = 0; g < 5; ++g)
                        for (const auto& [ex, into] : {std::pair{&c.arms, &truthArms}, std::pair{&c.legs, &truthLegs}}) {
                            double sum = 0;
                            size_t n = 0;
                            for (size_t j = 0; j < ex->truthJoints.size(); ++j)
                                for (const char* name : jointGroups[g])
                                    if (ex->truthJoints[j] == name)
                                        for (double v : ex->truthError[j]) sum += v, ++n;
                            (*into)[groupNames[g]].push_back(sum / double(n));
                        }
                }
        } catch (const InputError& e) {
            ++failed;
            std::printf("user %d (seed %llu): %s\n", i, static_cast<unsigned long long>(seed), e.what());
        }
    }
    std::printf("%d simulated users (1.50 to 1.95 m, seeds %llu-%llu), %d failed calibration\n\n", users,
                static_cast<unsigned long long>(first), static_cast<unsigned long long>(first + users - 1), failed);
    std::printf("Hand_Dist and Leg_Dist (left): mean over users of each user's exercise mean / worst user, cm;\n"
                "Knee_Ang sd over the squats, mean over users, degrees\n");
    std::printf("%-13s %-8s %16s %16s %16s %10s\n", "avatar", "method", "Hand_Dist L", "Hand_Dist R", "Leg_Dist L", "Knee sd");
    for (const std::string& preset : presetNames())
        for (const char* m : {"uniform", "fitted"}) {
            const PerUser& u = byCondition[preset + " " + m];
            if (u.handLeft.empty()) continue;
            std::printf("%-13s %-8s %7.2f / %6.2f %7.2f / %6.2f %7.2f / %6.2f %10.1f\n", preset.c_str(), m,
                        100 * meanOf(u.handLeft), 100 * worst(u.handLeft), 100 * meanOf(u.handRight),
                        100 * worst(u.handRight), 100 * meanOf(u.legLeft), 100 * worst(u.legLeft), meanOf(u.kneeSdLeft));
        }
    std::printf("\nTable 1 form (left side, every sample of every user pooled): mean ± sd, cm\n");
    std::printf("%-8s %-10s %-7s", "Method", "Variable", "gender");
    const char* types[] = {"SA", "S_LA", "L_LA", "N_SA", "W_SA"};
    for (const char* t : types) std::printf(" %13s", t);
    std::printf("\n");
    for (const char* gender : {"female", "male"})
        for (int variable = 0; variable < 2; ++variable)
            for (const char* m : {"uniform", "fitted"}) {
                std::printf("%-8s %-10s %-7s", m, variable ? "Leg_Dist" : "Hand_Dist", gender);
                for (const char* t : types) {
                    const PerUser& u = byCondition[std::string(t) + "_" + gender + " " + m];
                    const std::vector<double>& v = variable ? u.legSamples : u.handSamples;
                    if (v.empty()) { std::printf(" %13s", "-"); continue; }
                    const Statistics st = describe(v);
                    std::printf(" %6.2f ± %4.2f", 100 * st.mean, 100 * st.sd);
                }
                std::printf("\n");
            }
    std::printf("\nFitted avatars (all ten) against the true joints: mean / worst (user x avatar) exercise mean, cm\n");
    std::printf("%-10s %18s %18s\n", "joints", "arms exercise", "legs exercise");
    for (const char* g : groupNames)
        if (!truthArms[g].empty())
            std::printf("%-10s %9.2f / %6.2f %9.2f / %6.2f\n", g, 100 * meanOf(truthArms[g]), 100 * worst(truthArms[g]),
                        100 * meanOf(truthLegs[g]), 100 * worst(truthLegs[g]));
    return failed ? 1 : 0;
}
