// The solved pose as VMC carries it (engine/vmc/vmc_pose.h): the mirror into Unity's left-handed
// frame, the rest pose as identity rotations, and the stream rebuilt into the solver's joints.
// The rebuild is the end-to-end check there can be without a VRM export: a receiver that sets
// each bone's local rotation on a normalised humanoid of the fitted proportions puts every joint
// where the solver put it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "error.h"
#include "solver_fixture.h"
#include "vmc_pose.h"

namespace fa {
namespace {

constexpr double kPi = 3.14159265358979323846;
const glm::dmat3 kMirrorZ(1, 0, 0, 0, 1, 0, 0, 0, -1);

Quat randomRotation(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return glm::normalize(Quat(n(rng), n(rng), n(rng), n(rng)));
}

// Unity's frame back into this project's (the mirror is its own inverse).
Vec3 fromUnity(const glm::vec3& p) { return toUnityFrame(Vec3(p)); }
Quat fromUnity(const glm::quat& q) { return toUnityFrame(Quat(q)); }

TEST(VmcFrame, MirrorIsTheReflectionConjugatedRotation) {
    std::mt19937 rng(7);
    for (int i = 0; i < 200; ++i) {
        const Quat q = randomRotation(rng);
        const glm::dmat3 expected = kMirrorZ * glm::mat3_cast(q) * kMirrorZ;
        const glm::dmat3 got = glm::mat3_cast(toUnityFrame(q));
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) ASSERT_NEAR(got[c][r], expected[c][r], 1e-12) << i;
        // A point turned then mirrored is the mirrored point turned by the mirrored rotation.
        const Vec3 p(0.3, -1.2, 0.7);
        const Vec3 a = toUnityFrame(q * p), b = toUnityFrame(q) * toUnityFrame(p);
        ASSERT_LT(glm::length(a - b), 1e-12) << i;
    }
}

TEST(VmcFrame, AvatarTurnedToItsLeftFacesMinusXInUnityToo) {
    // Here the avatar faces -Z; +90 degrees about +Y (counter-clockwise seen from above in a
    // right-handed frame) turns it to face -X, its left. In Unity it faces +Z, and facing -X is
    // -90 degrees about +Y (Unity's positive turns are clockwise seen from above).
    const Quat left = glm::angleAxis(kPi / 2, Vec3(0, 1, 0));
    EXPECT_LT(glm::length(left * Vec3(0, 0, -1) - Vec3(-1, 0, 0)), 1e-12);
    const Quat unity = toUnityFrame(left);
    const Quat expected = glm::angleAxis(-kPi / 2, Vec3(0, 1, 0));
    EXPECT_NEAR(std::abs(glm::dot(unity, expected)), 1.0, 1e-12);
    EXPECT_LT(glm::length(unity * Vec3(0, 0, 1) - Vec3(-1, 0, 0)), 1e-12);
    // The user's left hand (-X) stays at -X: the mirror swaps front and back, not the sides.
    EXPECT_EQ(toUnityFrame(Vec3(-0.8, 1.4, -0.1)), Vec3(-0.8, 1.4, 0.1));
}

TEST(VmcFrame, UnityNamesAreHumanBodyBones) {
    EXPECT_STREQ(unityBoneName(HumanBone::Hips), "Hips");
    EXPECT_STREQ(unityBoneName(HumanBone::UpperChest), "UpperChest");
    EXPECT_STREQ(unityBoneName(HumanBone::LeftUpperArm), "LeftUpperArm");
    EXPECT_STREQ(unityBoneName(HumanBone::RightToes), "RightToes");
    // Unity's names are VRM's with the first letter capitalised.
    for (int b = 0; b < kHumanBoneCount; ++b) {
        std::string vrm = humanBoneName(static_cast<HumanBone>(b));
        vrm[0] = static_cast<char>(std::toupper(vrm[0]));
        EXPECT_EQ(vrm, unityBoneName(static_cast<HumanBone>(b)));
    }
}

class VmcPoseOfSolver : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        fixture_ = new testing_support::SolverFixture(testing_support::makeSolverFixture(SimScript::Free, 3, "SA_male"));
    }
    static void TearDownTestSuite() { delete fixture_; }
    static testing_support::SolverFixture* fixture_;
};
testing_support::SolverFixture* VmcPoseOfSolver::fixture_ = nullptr;

TEST_F(VmcPoseOfSolver, RestPoseIsIdentityEverywhere) {
    const Skeleton& s = fixture_->fitted.skeleton;
    VmcPoseJob job(s);
    VmcPose pose;
    job.convert(modelTransforms(s), pose);
    size_t present = 0;
    for (int b = 0; b < kHumanBoneCount; ++b) present += s.has(static_cast<HumanBone>(b));
    ASSERT_EQ(pose.bones.size(), present);
    EXPECT_EQ(pose.bones.front().bone, HumanBone::Hips);
    for (const VmcBone& b : pose.bones) {
        EXPECT_NEAR(std::abs(b.rotation.w), 1.0, 1e-6) << unityBoneName(b.bone);
        if (b.bone == HumanBone::Hips) {  // the hips on the floor's origin, at their height
            EXPECT_NEAR(b.position.x, 0, 1e-6);
            EXPECT_NEAR(b.position.z, 0, 1e-6);
            EXPECT_GT(b.position.y, 0.7);
        }
    }
}

// Rebuilds every humanoid joint's stage position and rotation from the stream alone (Unity's
// numbers mirrored back, rotations chained from the hips, rest offsets turned by the parent's
// world turn) and compares them with the solver's, frame after frame. The receiver's avatar is
// the file as a VRM importer stands it: turned by half turns only, so where the loader squared
// the avatar by a few degrees more (Skeleton::facingTurn), its rest is the model's turned back
// by those degrees, and the stream must be in that frame.
TEST_F(VmcPoseOfSolver, StreamRebuildsTheSolversJointsWithinAMillimetre) {
    for (const double facingTurn : {0.0, 0.05, -0.03, kPi + 0.04}) {
        Skeleton s = fixture_->fitted.skeleton;
        s.facingTurn = facingTurn;
        const Quat receiver = glm::angleAxis(facingTurn - kPi * std::round(facingTurn / kPi), Vec3(0, 1, 0));
        VmcPoseJob job(s);
        const std::vector<glm::dmat4> rest = modelTransforms(s);
        std::vector<glm::dmat4> world;
        VmcPose pose;
        double worstMetres = 0, worstDegrees = 0;
        ASSERT_GT(fixture_->frames.size(), 100u);
        for (size_t f = 0; f < fixture_->frames.size(); f += 7) {
            fixture_->solver->solve(fixture_->frames[f], world);
            job.convert(world, pose);
            std::vector<Quat> turn(pose.bones.size());
            std::vector<Vec3> at(pose.bones.size());
            for (size_t i = 0; i < pose.bones.size(); ++i) {
                const VmcPoseJob::Rest& r = job.rests()[i];
                const Quat local = fromUnity(pose.bones[i].rotation);
                const Vec3 position = fromUnity(pose.bones[i].position);
                if (r.parent < 0) {
                    turn[i] = local;
                    at[i] = position;
                } else {
                    turn[i] = turn[r.parent] * local;
                    at[i] = at[r.parent] + turn[r.parent] * position;
                }
                const Vec3 solved(world[r.joint][3]);
                worstMetres = std::max(worstMetres, glm::length(at[i] - solved));
                // And the bone's world rotation: its turn applied to the receiver's rest rotation.
                const Quat rebuilt = turn[i] * glm::conjugate(receiver) * glm::quat_cast(glm::dmat3(rest[r.joint]));
                const Quat truth = glm::quat_cast(glm::dmat3(world[r.joint]));
                const double degrees = 2 * std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(rebuilt), glm::normalize(truth))))) * 180 / kPi;
                worstDegrees = std::max(worstDegrees, degrees);
            }
        }
        EXPECT_LT(worstMetres, 0.001) << "facing turn " << facingTurn;
        EXPECT_LT(worstDegrees, 0.05) << "facing turn " << facingTurn;
    }
}

TEST_F(VmcPoseOfSolver, PoseOfTheWrongSizeIsRefused) {
    VmcPoseJob job(fixture_->fitted.skeleton);
    VmcPose pose;
    EXPECT_THROW(job.convert(std::vector<glm::dmat4>(3, glm::dmat4(1.0)), pose), InputError);
}

}  // namespace
}  // namespace fa
