// The pose solver driving a fitted preset from a simulated user's devices, against the truth.
#include <gtest/gtest.h>

#include <cmath>

#include "avatar_coupling.h"
#include "pose_solver.h"
#include "procedural_avatar.h"
#include "simulation.h"

namespace fa {
namespace {

// Mean distance between the avatar's joint and the true joint over a whole exercise.
struct Errors {
    double hands = 0, shoulders = 0, hips = 0, knees = 0, ankles = 0;
    bool finite = true;
};

Errors animateAgainstTruth(SimScript script, std::uint64_t seed, const char* preset) {
    const Simulation calibration = simulate(SimScript::Calibration, SimulatedBody{}, seed);
    Profile profile = calibrateRecording(calibration.recording, {});
    const FittedSkeleton fitted = coupleAvatar(profile, makeProceduralSkeleton(*presetProportions(preset), preset),
                                               preset, ScalingMethod::Fitted, WalkinMode::Measured);
    const PoseSolver solver(fitted, *profile.offsets, profile, calibration.recording.wristOffset);

    const Simulation exercise = simulate(script, SimulatedBody{}, seed);
    PerBodyPart<int> deviceOf{};
    for (int part = 0; part < kBodyPartCount; ++part)
        for (size_t d = 0; d < exercise.recording.devices.size(); ++d)
            if (exercise.recording.devices[d].id == profile.roles[part]) deviceOf[part] = static_cast<int>(d);
    Errors e;
    size_t n = 0;
    std::vector<glm::dmat4> world;
    const Skeleton& s = fitted.skeleton;
    auto at = [&](HumanBone b) { return Vec3(world[s.bone[index(b)]][3]); };
    for (size_t k = 0; k < exercise.recording.frames.size(); ++k) {
        const Frame& f = exercise.recording.frames[k];
        if (f.samples.size() < 6) continue;  // compare only where every device reported
        PerBodyPart<Pose> devices;
        for (const DeviceSample& d : f.samples)
            for (int part = 0; part < kBodyPartCount; ++part)
                if (deviceOf[part] == d.device) devices[part] = d.pose;
        solver.solve(devices, world);
        const SimJoints* truth = nullptr;
        for (const SimTruthFrame& t : exercise.truth)
            if (t.time == f.time) truth = &t.joints;
        if (!truth) continue;
        for (int side = 0; side < 2; ++side) {
            const bool left = side == 0;
            e.hands += glm::distance(at(left ? HumanBone::LeftHand : HumanBone::RightHand), truth->hand[side]);
            e.shoulders += glm::distance(at(left ? HumanBone::LeftUpperArm : HumanBone::RightUpperArm), truth->upperArm[side]);
            e.hips += glm::distance(at(left ? HumanBone::LeftUpperLeg : HumanBone::RightUpperLeg), truth->upperLeg[side]);
            e.knees += glm::distance(at(left ? HumanBone::LeftLowerLeg : HumanBone::RightLowerLeg), truth->lowerLeg[side]);
            e.ankles += glm::distance(at(left ? HumanBone::LeftFoot : HumanBone::RightFoot), truth->foot[side]);
        }
        for (const glm::dmat4& m : world)
            if (!isFinite(Vec3(m[3]))) e.finite = false;
        n += 2;
    }
    for (double* v : {&e.hands, &e.shoulders, &e.hips, &e.knees, &e.ankles}) *v /= double(n);
    return e;
}

TEST(PoseSolver, ArmsExerciseKeepsTheJointsOnTheTruth) {
    for (const char* preset : {"SA_male", "N_SA_female"}) {
        const Errors e = animateAgainstTruth(SimScript::Arms, 3, preset);
        EXPECT_TRUE(e.finite) << preset;
        EXPECT_LT(e.hands, 0.01) << preset;      // Hand_Dist-like: the wrist on the controller's wrist point
        EXPECT_LT(e.shoulders, 0.015) << preset;
        EXPECT_LT(e.hips, 0.015) << preset;
        EXPECT_LT(e.ankles, 0.015) << preset;
        EXPECT_LT(e.knees, 0.025) << preset;
    }
}

TEST(PoseSolver, SquatsBendTheAvatarsKneesWithTheUsers) {
    const Errors e = animateAgainstTruth(SimScript::Legs, 4, "L_LA_male");
    EXPECT_TRUE(e.finite);
    EXPECT_LT(e.hips, 0.02);
    EXPECT_LT(e.knees, 0.03);
    EXPECT_LT(e.ankles, 0.015);
    EXPECT_LT(e.hands, 0.015);
}

}  // namespace
}  // namespace fa
