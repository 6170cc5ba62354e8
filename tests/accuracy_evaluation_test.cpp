// The accuracy evaluation (§4.2.1, §5.1): its statistics, its knee angle and, on simulated
// users whose true joints are known, the paper's findings: fitted avatars keep the hands on
// the controllers whatever their proportions, uniform ones do not, and fitted legs bend their
// knees as the user's do whatever the avatar.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "accuracy_evaluation.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "procedural_avatar.h"
#include "simulation.h"
#include "test_support.h"

namespace fa {
namespace {

using testing_support::Rng;

TEST(Describe, KnownValuesAndTukeyWhiskers) {
    const Statistics s = describe({5, 1, 4, 2, 3});
    EXPECT_EQ(s.count, 5u);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
    EXPECT_DOUBLE_EQ(s.sd, std::sqrt(2.5));  // sample sd, n - 1
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    EXPECT_DOUBLE_EQ(s.q1, 2.0);
    EXPECT_DOUBLE_EQ(s.q3, 4.0);
    EXPECT_TRUE(s.outliers.empty());
    EXPECT_DOUBLE_EQ(s.whiskerLow, 1.0);
    EXPECT_DOUBLE_EQ(s.whiskerHigh, 5.0);

    const Statistics t = describe({1, 2, 3, 4, 100});
    ASSERT_EQ(t.outliers.size(), 1u);  // IQR 2: anything above 4 + 3 is an outlier
    EXPECT_DOUBLE_EQ(t.outliers[0], 100.0);
    EXPECT_DOUBLE_EQ(t.whiskerHigh, 4.0);
    EXPECT_DOUBLE_EQ(t.max, 100.0);

    const Statistics even = describe({1, 2, 3, 4});  // interpolated between order statistics
    EXPECT_DOUBLE_EQ(even.median, 2.5);
    EXPECT_DOUBLE_EQ(even.q1, 1.75);
    EXPECT_DOUBLE_EQ(describe({7}).sd, 0.0);
    EXPECT_THROW(describe({}), std::invalid_argument);
}

TEST(KneeAngle, StraightRightAndFoldedUnderAnyPlacement) {
    Rng rng(11);
    for (int trial = 0; trial < 50; ++trial) {
        const Quat r = rng.rotation();
        const Vec3 t = rng.gaussian3(2.0);
        const double scale = rng.uniform(0.3, 3.0);
        auto place = [&](const Vec3& p) { return t + r * (scale * p); };
        const Vec3 hip = place({0, 0.9, 0}), knee = place({0, 0.5, 0});
        EXPECT_NEAR(kneeAngleDegrees(hip, knee, place({0, 0.1, 0})), 180.0, 1e-6);
        EXPECT_NEAR(kneeAngleDegrees(hip, knee, place({0, 0.5, 0.4})), 90.0, 1e-6);
        EXPECT_NEAR(kneeAngleDegrees(hip, knee, place({0, 0.5 + 0.4 * std::cos(0.3), 0.4 * std::sin(0.3)})),
                    glm::degrees(0.3), 1e-6);
        // Straight to within a micrometre still reads 180, not NaN (acos would lose it).
        EXPECT_NEAR(kneeAngleDegrees(hip, knee, place({1e-9, 0.1, 0})), 180.0, 1e-3);
    }
}

// One simulated user through the ten presets by both methods.
struct Evaluated {
    std::vector<EvaluationCondition> conditions;
    const EvaluationCondition& get(const std::string& avatar, ScalingMethod m) const {
        for (const EvaluationCondition& c : conditions)
            if (c.avatar == avatar && c.method == m) return c;
        throw std::logic_error("no condition " + avatar);
    }
};

Evaluated evaluateUser(const SimulatedBody& body, std::uint64_t seed, std::vector<SimTruthFrame>* legsTruth = nullptr,
                       JointsTable* armsTable = nullptr, JointsTable* legsTable = nullptr) {
    const Simulation calibration = simulate(SimScript::Calibration, body, seed);
    const Profile profile = calibrateRecording(calibration.recording, {});
    const Simulation arms = simulate(SimScript::Arms, body, seed), legs = simulate(SimScript::Legs, body, seed);
    if (legsTruth) *legsTruth = legs.truth;
    RecordedExercise a{samplesByRole(arms.recording, profile, "profile", "arms"), arms.recording.wristOffset};
    RecordedExercise l{samplesByRole(legs.recording, profile, "profile", "legs"), legs.recording.wristOffset};
    if (armsTable) {
        *armsTable = parseJointsCsv(formatTruthJoints(arms.truth), "arms truth");
        a.truth = armsTable;
    }
    if (legsTable) {
        *legsTable = parseJointsCsv(formatTruthJoints(legs.truth), "legs truth");
        l.truth = legsTable;
    }
    Evaluated e;
    for (const std::string& preset : presetNames())
        for (ScalingMethod m : {ScalingMethod::Uniform, ScalingMethod::Fitted})
            e.conditions.push_back(evaluateCondition(profile, resolveAvatarSkeleton(preset), preset, m, a, l));
    return e;
}

double mean(const std::vector<double>& v) { return describe(v).mean; }

TEST(AccuracyEvaluation, FittedHandsStayOnTheControllersForEveryAvatar) {
    // The standard user and one with long arms and narrow shoulders, who differs from every preset.
    SimulatedBody longArms;
    longArms.armLengthLeft = longArms.armLengthRight = 0.66;
    longArms.shoulderWidth = 0.33;
    for (const SimulatedBody& body : {SimulatedBody{}, longArms}) {
        const Evaluated e = evaluateUser(body, 5);
        for (const std::string& preset : presetNames()) {
            const EvaluationCondition& fitted = e.get(preset, ScalingMethod::Fitted);
            const EvaluationCondition& uniform = e.get(preset, ScalingMethod::Uniform);
            for (int side = 0; side < 2; ++side) {
                // The goal: Hand_Dist mean under 0.5 cm (the paper's fitted avatars: 0.2 to 1.3 cm).
                EXPECT_LT(mean(fitted.arms.handDist[side]), 0.005) << preset << " side " << side;
                EXPECT_GT(mean(uniform.arms.handDist[side]), mean(fitted.arms.handDist[side])) << preset;
            }
            EXPECT_EQ(fitted.arms.times.size(), fitted.arms.handDist[0].size());
        }
        // The long-armed user's hands fly off every uniformly scaled avatar by centimetres (the
        // paper: 3 to 14 cm); the narrow-armed N_SA is the worst, as in the paper's Table 1.
        if (body.armLengthLeft > 0.6) {
            for (const std::string& preset : presetNames())
                EXPECT_GT(mean(e.get(preset, ScalingMethod::Uniform).arms.handDist[0]), 0.04) << preset;
            EXPECT_GT(mean(e.get("N_SA_male", ScalingMethod::Uniform).arms.handDist[0]),
                      mean(e.get("SA_male", ScalingMethod::Uniform).arms.handDist[0]) + 0.01);
        }
    }
}

TEST(AccuracyEvaluation, FittedKneesBendAsTheUsersWhateverTheAvatar) {
    // The paper's Fig. 13: the knee angle varies with the avatar's leg length when scaled
    // uniformly and hardly at all when fitted.
    std::vector<SimTruthFrame> truth;
    const Evaluated e = evaluateUser(SimulatedBody{}, 7, &truth);
    auto spread = [&](ScalingMethod m) {
        double low = 1e9, high = -1e9;
        for (const std::string& preset : presetNames()) {
            const std::vector<double>& k = e.get(preset, m).legs.kneeAngleDeg[0];
            const double deepest = *std::min_element(k.begin(), k.end());
            low = std::min(low, deepest);
            high = std::max(high, deepest);
        }
        return high - low;
    };
    EXPECT_LT(spread(ScalingMethod::Fitted), 1.0);    // degrees, at the bottom of the squat
    EXPECT_GT(spread(ScalingMethod::Uniform), 4.0);
    // And the fitted avatar's deepest knee angle is the user's own.
    double userDeepest = 180;
    for (const SimTruthFrame& f : truth)
        userDeepest = std::min(userDeepest, kneeAngleDegrees(f.joints.upperLeg[0], f.joints.lowerLeg[0], f.joints.foot[0]));
    const std::vector<double>& fitted = e.get("SA_male", ScalingMethod::Fitted).legs.kneeAngleDeg[0];
    EXPECT_NEAR(*std::min_element(fitted.begin(), fitted.end()), userDeepest, 2.0);
}

TEST(AccuracyEvaluation, FittedJointsStayNearTheTruth) {
    JointsTable armsTruth, legsTruth;
    const Evaluated e = evaluateUser(SimulatedBody{}, 9, nullptr, &armsTruth, &legsTruth);
    for (const std::string& preset : presetNames()) {
        const EvaluationCondition& c = e.get(preset, ScalingMethod::Fitted);
        for (const ExerciseSeries* ex : {&c.arms, &c.legs}) {
            ASSERT_FALSE(ex->truthJoints.empty());
            for (size_t j = 0; j < ex->truthJoints.size(); ++j) {
                const std::string& name = ex->truthJoints[j];
                ASSERT_EQ(ex->truthError[j].size(), ex->times.size()) << name;  // every sample has its truth
                const double m = mean(ex->truthError[j]);
                // The goals: shoulders within 1 cm, hips and ankles within 2 cm.
                const std::string what = preset + " " + name;
                if (name == "leftUpperArm" || name == "rightUpperArm") {
                    EXPECT_LT(m, 0.010) << what;
                }
                if (name.find("UpperLeg") != std::string::npos || name.find("Foot") != std::string::npos) {
                    EXPECT_LT(m, 0.020) << what;
                }
                // Knees: the avatar's thigh-to-shank split is its own (nothing the six devices
                // see measures it), which shows in deep squats (README, "Accuracy in motion").
                if (name.find("LowerLeg") != std::string::npos) {
                    EXPECT_LT(m, 0.035) << what;
                }
                if (name.find("Hand") != std::string::npos) {
                    EXPECT_LT(m, 0.010) << what;
                }
            }
        }
    }
}

TEST(AccuracyEvaluation, TruthAtOtherTimesIsLeftOutNotMisMatched) {
    const Simulation calibration = simulate(SimScript::Calibration, SimulatedBody{}, 3);
    const Profile profile = calibrateRecording(calibration.recording, {});
    const Simulation arms = simulate(SimScript::Arms, SimulatedBody{}, 3);
    std::vector<SimTruthFrame> half;
    for (size_t k = 0; k < arms.truth.size(); k += 2) half.push_back(arms.truth[k]);
    const JointsTable table = parseJointsCsv(formatTruthJoints(half), "half");
    RecordedExercise a{samplesByRole(arms.recording, profile, "p", "arms"), arms.recording.wristOffset, &table};
    const EvaluationCondition c =
        evaluateCondition(profile, resolveAvatarSkeleton("SA_male"), "SA_male", ScalingMethod::Fitted, a, a);
    ASSERT_FALSE(c.arms.truthError.empty());
    EXPECT_LT(c.arms.truthError[0].size(), c.arms.times.size() * 6 / 10);
    EXPECT_GT(c.arms.truthError[0].size(), c.arms.times.size() * 4 / 10);
}

}  // namespace
}  // namespace fa
