// The pose solver driving a fitted preset from a simulated user's devices: against the truth;
// against the solver as it was before it was rewritten for speed (kept, test-only, in
// tests/reference_pose_solver.cpp), over whole exercises; and on device poses no exercise
// makes (devices at the hips, hands behind the back, arms straight up), under moved and turned
// users, with the elbows and knees followed across sweeps of 1 mm steps.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <span>
#include <string>

#include "avatar_coupling.h"
#include "cpu_dispatch.h"
#include "pose_solver.h"
#include "procedural_avatar.h"
#include "reference_pose_solver.h"
#include "simulation.h"
#include "solver_fixture.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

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
    // The goal of issue 4; with the avatar's feet straight (the user's toes turned out) the
    // knees bent straight ahead and missed by about 2.5 cm.
    EXPECT_LT(e.knees, 0.02);
    EXPECT_LT(e.ankles, 0.015);
    EXPECT_LT(e.hands, 0.015);
}

// --- The rewrite against the reference. -------------------------------------------------------

constexpr double kSameJoint = 1e-5;  // metres: "the same results" is within 0.01 mm

// Every joint of every frame of the exercise, by both solvers: positions within 0.01 mm, and
// the joints' axes within 1e-6 (about 0.2 arc seconds), for the double call and the float one.
void expectSameAsReference(SimScript script, std::uint64_t seed, const std::string& preset) {
    SCOPED_TRACE(preset);
    const SolverFixture f = makeSolverFixture(script, seed, preset);
    const reference::ReferencePoseSolver reference(f.fitted, *f.profile.offsets, f.profile, f.wristOffset);
    ASSERT_GT(f.frames.size(), 100u);
    std::vector<glm::dmat4> expected, world;
    std::vector<glm::mat4> model(f.solver->jointCount());
    double worstDouble = 0, worstFloat = 0, worstAxis = 0;
    for (const PerBodyPart<Pose>& devices : f.frames) {
        reference.solve(devices, expected);
        f.solver->solve(devices, world);
        f.solver->solve(devices, std::span<glm::mat4>(model));
        ASSERT_EQ(world.size(), expected.size());
        for (size_t j = 0; j < expected.size(); ++j) {
            worstDouble = std::max(worstDouble, glm::distance(Vec3(world[j][3]), Vec3(expected[j][3])));
            worstFloat = std::max(worstFloat, glm::distance(Vec3(glm::dvec4(model[j][3])), Vec3(expected[j][3])));
            for (int axis = 0; axis < 3; ++axis)
                worstAxis = std::max(worstAxis, glm::distance(Vec3(world[j][axis]), Vec3(expected[j][axis])));
        }
    }
    EXPECT_LT(worstDouble, kSameJoint) << "metres, double call";
    EXPECT_LT(worstFloat, kSameJoint) << "metres, float call";
    EXPECT_LT(worstAxis, 1e-6) << "joint axes, double call";
}

TEST(PoseSolver, MatchesTheReferenceSolverOverWholeExercises) {
    expectSameAsReference(SimScript::Arms, 3, "SA_male");  // the 67-joint preset, fingers and all
    expectSameAsReference(SimScript::Legs, 4, "L_LA_male");
    expectSameAsReference(SimScript::Arms, 5, "N_SA_female");
}

// The portable copy of the solve (what a processor without AVX2 runs; engine/anim/cpu_dispatch.h)
// against the reference too, and against the AVX2 copy: the same joints to rounding.
TEST(PoseSolver, PortableCopyMatchesTheReferenceSolver) {
    cpu::use(cpu::Path::Portable);
    expectSameAsReference(SimScript::Arms, 3, "SA_male");
    expectSameAsReference(SimScript::Legs, 4, "L_LA_male");
    cpu::use(cpu::best());
}

TEST(PoseSolver, PortableAndAvx2CopiesGiveTheSameJoints) {
    if (cpu::best() == cpu::Path::Portable) GTEST_SKIP() << "this processor has no AVX2 + FMA";
    const SolverFixture f = makeSolverFixture(SimScript::Arms, 3, "SA_male");
    std::vector<glm::dmat4> portable, wide;
    std::vector<glm::mat4> portableF(f.solver->jointCount()), wideF(f.solver->jointCount());
    double worst = 0, worstF = 0;
    for (const PerBodyPart<Pose>& devices : f.frames) {
        cpu::use(cpu::Path::Portable);
        f.solver->solve(devices, portable);
        f.solver->solve(devices, std::span<glm::mat4>(portableF));
        cpu::use(cpu::best());
        f.solver->solve(devices, wide);
        f.solver->solve(devices, std::span<glm::mat4>(wideF));
        for (size_t j = 0; j < wide.size(); ++j)
            for (int c = 0; c < 4; ++c) {
                worst = std::max(worst, glm::distance(Vec3(portable[j][c]), Vec3(wide[j][c])));
                worstF = std::max(worstF, double(glm::distance(glm::vec3(portableF[j][c]), glm::vec3(wideF[j][c]))));
            }
    }
    EXPECT_LT(worst, 1e-11) << "metres (and unit axes), double call";
    EXPECT_LT(worstF, 1e-6) << "metres (and unit axes), float call";
}

// --- Device poses no exercise makes, under moved and turned users. ----------------------------

// A rigid transform of the whole stage: the user stands elsewhere, facing elsewhere.
struct Placement {
    std::string name;
    Vec3 offset{0.0};
    Quat rotation{1, 0, 0, 0};
    Pose apply(const Pose& p) const { return {offset + rotation * p.position, rotation * p.rotation}; }
    Vec3 point(const Vec3& p) const { return offset + rotation * p; }
};
void PrintTo(const Placement& p, std::ostream* os) { *os << p.name; }

class PoseSolverUnder : public ::testing::TestWithParam<Placement> {
protected:
    static const SolverFixture& fixture() {
        static const SolverFixture f = makeSolverFixture(SimScript::Arms, 3, "SA_male");
        return f;
    }
    // The solve of `devices` moved by the placement; each joint checked finite and each bone
    // (joint to parent) checked at its fitted length, to 1 micrometre.
    std::vector<glm::dmat4> solved(PerBodyPart<Pose> devices) const {
        for (Pose& p : devices) p = GetParam().apply(p);
        std::vector<glm::dmat4> world;
        fixture().solver->solve(devices, world);
        const Skeleton& s = fixture().solver->skeleton();
        for (size_t j = 0; j < world.size(); ++j) {
            EXPECT_TRUE(isFinite(Vec3(world[j][3])) && isFinite(Vec3(world[j][0])) && isFinite(Vec3(world[j][1])))
                << s.joints[j].name;
            if (s.joints[j].parent >= 0) {
                EXPECT_NEAR(glm::distance(Vec3(world[j][3]), Vec3(world[s.joints[j].parent][3])),
                            glm::length(s.joints[j].translation), 1e-6)
                    << s.joints[j].name << ": bone length, metres";
            }
        }
        return world;
    }
    Vec3 at(const std::vector<glm::dmat4>& world, HumanBone b) const {
        return Vec3(world[fixture().solver->skeleton().bone[index(b)]][3]);
    }
    // A frame from the middle of the arms exercise: the sweeps and extremes start from it.
    static PerBodyPart<Pose> standing() { return fixture().frames[fixture().frames.size() / 2]; }
};

TEST_P(PoseSolverUnder, ExtremeDevicePosesGiveNoNaN) {
    const PerBodyPart<Pose> base = standing();
    const Vec3 hips = base[index(BodyPart::Root)].position;
    const Vec3 up(0, 1, 0), back = -forwardOf(base[index(BodyPart::Head)]);
    const BodyPart hands[2] = {BodyPart::LeftHand, BodyPart::RightHand};
    {
        SCOPED_TRACE("every device exactly at the root tracker");
        PerBodyPart<Pose> d = base;
        for (Pose& p : d) p.position = hips;
        solved(d);
    }
    {
        SCOPED_TRACE("each controller's wrist point exactly at its shoulder");
        PerBodyPart<Pose> d = base;
        std::vector<glm::dmat4> unmoved;
        fixture().solver->solve(base, unmoved);
        const HumanBone shoulders[2] = {HumanBone::LeftUpperArm, HumanBone::RightUpperArm};
        for (int s = 0; s < 2; ++s) {
            Pose& grip = d[index(hands[s])];
            grip.position = at(unmoved, shoulders[s]) - grip.rotation * fixture().wristOffset;
        }
        solved(d);
    }
    {
        SCOPED_TRACE("hands behind the back");
        PerBodyPart<Pose> d = base;
        for (BodyPart h : hands) d[index(h)].position = hips + 0.25 * back + 0.1 * up;
        solved(d);
    }
    {
        SCOPED_TRACE("arms straight up, out of reach");
        PerBodyPart<Pose> d = base;
        for (BodyPart h : hands) d[index(h)].position = base[index(h)].position + Vec3(0, 1.5, 0);
        solved(d);
    }
    {
        SCOPED_TRACE("foot trackers at the hips, the HMD at the floor");
        PerBodyPart<Pose> d = base;
        d[index(BodyPart::LeftFoot)].position = d[index(BodyPart::RightFoot)].position = hips;
        d[index(BodyPart::Head)].position = Vec3(hips.x, 0.0, hips.z);
        solved(d);
    }
}

// Moving and turning the user moves and turns the avatar with them: the solve has no
// preferred place or direction on the stage.
TEST_P(PoseSolverUnder, FollowsTheUserAroundTheStage) {
    const PerBodyPart<Pose> base = standing();
    std::vector<glm::dmat4> here;
    fixture().solver->solve(base, here);
    const std::vector<glm::dmat4> there = solved(base);
    for (size_t j = 0; j < here.size(); ++j)
        EXPECT_LT(glm::distance(Vec3(there[j][3]), GetParam().point(Vec3(here[j][3]))), 1e-9) << "metres";
}

// Middle joints follow their targets without flipping: each step moves the target 1 mm, and the
// elbow or knee must move less than 3 cm (a flip across the limb moves it tens of centimetres).
void expectContinuous(const std::vector<Vec3>& middles, const char* what) {
    double worst = 0;
    for (size_t k = 1; k < middles.size(); ++k) worst = std::max(worst, glm::distance(middles[k], middles[k - 1]));
    EXPECT_LT(worst, 0.03) << what << ": largest step of the middle joint, metres";
}

TEST_P(PoseSolverUnder, ElbowsAndKneesNeverFlipAcrossSweeps) {
    const PerBodyPart<Pose> base = standing();
    const Vec3 forward = forwardOf(base[index(BodyPart::Head)]);
    const Vec3 up(0, 1, 0);
    const Vec3 side = glm::normalize(glm::cross(forward, up));  // the user's right
    std::vector<glm::dmat4> unmoved;
    fixture().solver->solve(base, unmoved);
    const Vec3 shoulder = at(unmoved, HumanBone::RightUpperArm);
    std::vector<Vec3> elbows, knees;
    // The right wrist point on a circle of 0.5 m about a point 0.15 m outside the shoulder, in
    // a sagittal plane: in front, overhead, behind, below: 3.1 m in 1 mm steps.
    const Vec3 centre = shoulder + 0.15 * side;
    for (int k = 0; k < 3100; ++k) {
        const double angle = k * 0.001 / 0.5;
        PerBodyPart<Pose> d = base;
        Pose& grip = d[index(BodyPart::RightHand)];
        grip.position = centre + 0.5 * (std::cos(angle) * forward + std::sin(angle) * up) -
                        grip.rotation * fixture().wristOffset;
        elbows.push_back(at(solved(d), HumanBone::RightLowerArm));
    }
    expectContinuous(elbows, "right elbow");
    // The left foot tracker from 0.4 m behind to 0.6 m in front and raised to knee height.
    for (int k = 0; k <= 1000; ++k) {
        const double t = k / 1000.0;
        PerBodyPart<Pose> d = base;
        d[index(BodyPart::LeftFoot)].position += (-0.4 + 1.0 * t) * forward + 0.4 * t * up;
        knees.push_back(at(solved(d), HumanBone::LeftLowerLeg));
    }
    expectContinuous(knees, "left knee");
}

INSTANTIATE_TEST_SUITE_P(Users, PoseSolverUnder,
                         ::testing::Values(Placement{"identity"}, Placement{"translated", Vec3(2.5, 0.0, -4.0)},
                                           Placement{"turned", Vec3(0.0), glm::angleAxis(2.2, Vec3(0, 1, 0))},
                                           Placement{"movedAndTilted", Vec3(-1, 0.3, 2),
                                                     glm::normalize(Quat(0.9, 0.1, -0.4, 0.05))}),
                         [](const ::testing::TestParamInfo<Placement>& info) { return info.param.name; });

}  // namespace
}  // namespace fa
