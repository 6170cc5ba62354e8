// Step 3: a humanoid resized to a user's measurements, chain by chain (§3.3).
#include <gtest/gtest.h>

#include <cmath>

#include "error.h"
#include "skeleton_fit.h"
#include "skinning.h"
#include "test_humanoid.h"

namespace fa {
namespace {

Profile testProfile(bool withHips) {
    Profile p;
    Measurements& m = p.measurements;
    m.eyeHeight = 1.72;
    m.rootHeight = 1.05;
    m.leftFootHeight = m.rightFootHeight = 0.07;
    m.armLengthLeft = 0.60;
    m.armLengthRight = 0.62;
    m.legLength = 0.98;
    m.shoulderWidth = 0.40;
    p.joints.leftShoulder = Vec3(-0.2, 1.50, 0.3);
    p.joints.rightShoulder = Vec3(0.2, 1.50, 0.3);
    p.joints.neck = Vec3(0, 1.60, 0.32);
    if (withHips) {
        p.joints.leftHip = Vec3(-0.09, 0.93, 0.3);
        p.joints.rightHip = Vec3(0.09, 0.93, 0.3);
    }
    m.torsoLength = 1.50 - m.rootHeight;
    m.neckLength = 0.10;
    m.eyesLength = 0.12;
    return p;
}

double dist(const Skeleton& s, HumanBone a, HumanBone b) { return glm::distance(restPosition(s, a), restPosition(s, b)); }

TEST(FitSkeleton, UniformScalesEverythingByEyeHeight) {
    const Skeleton avatar = testHumanoid(false);
    const FittedSkeleton f = fitSkeleton(avatar, testProfile(false), ScalingMethod::Uniform);
    const double s = 1.72 / 1.66;
    EXPECT_NEAR(f.uniformScale, s, 1e-12);
    for (int b = 0; b < kHumanBoneCount; ++b) {
        const HumanBone bone = static_cast<HumanBone>(b);
        EXPECT_LT(glm::distance(restPosition(f.skeleton, bone), s * restPosition(avatar, bone)), 1e-9) << humanBoneName(bone);
    }
    EXPECT_NEAR(f.skeleton.eyeHeight, 1.72, 1e-12);
}

void expectFitted(const FittedSkeleton& f, const Skeleton& avatar, const Profile& p, const std::string& name) {
    const Skeleton& s = f.skeleton;
    constexpr double mm = 0.001;
    // Arms: each chain to its own L_arm, thigh/shin and upper/forearm ratios kept.
    EXPECT_NEAR(dist(s, HumanBone::LeftUpperArm, HumanBone::LeftLowerArm) + dist(s, HumanBone::LeftLowerArm, HumanBone::LeftHand),
                p.measurements.armLengthLeft, mm) << name;
    EXPECT_NEAR(dist(s, HumanBone::RightUpperArm, HumanBone::RightLowerArm) + dist(s, HumanBone::RightLowerArm, HumanBone::RightHand),
                p.measurements.armLengthRight, mm) << name;
    const double ratio = dist(avatar, HumanBone::LeftUpperArm, HumanBone::LeftLowerArm) / dist(avatar, HumanBone::LeftLowerArm, HumanBone::LeftHand);
    EXPECT_NEAR(dist(s, HumanBone::LeftUpperArm, HumanBone::LeftLowerArm) / dist(s, HumanBone::LeftLowerArm, HumanBone::LeftHand), ratio, 1e-6) << name;
    const double legRatio = dist(avatar, HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg) / dist(avatar, HumanBone::LeftLowerLeg, HumanBone::LeftFoot);
    EXPECT_NEAR(dist(s, HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg) / dist(s, HumanBone::LeftLowerLeg, HumanBone::LeftFoot), legRatio, 1e-6) << name;
    // Shoulder width d, shoulders at h(C_shoulder), eyes at h(T_HMD).
    EXPECT_NEAR(dist(s, HumanBone::LeftUpperArm, HumanBone::RightUpperArm), p.measurements.shoulderWidth, mm) << name;
    EXPECT_NEAR(restPosition(s, HumanBone::LeftUpperArm).y, 1.50, mm) << name;
    EXPECT_NEAR(0.5 * (restPosition(s, HumanBone::LeftEye).y + restPosition(s, HumanBone::RightEye).y), 1.72, mm) << name;
    EXPECT_NEAR(s.eyeHeight, 1.72, mm) << name;
    // The feet stay on the floor.
    EXPECT_NEAR(restPosition(s, HumanBone::LeftFoot).y, restPosition(avatar, HumanBone::LeftFoot).y * f.uniformScale, mm) << name;
}

TEST(FitSkeleton, FittedChainsMatchTheMeasurementsWithThePapersLegs) {
    for (bool rotated : {false, true}) {
        const Skeleton avatar = testHumanoid(rotated);
        const Profile p = testProfile(false);
        const FittedSkeleton f = fitSkeleton(avatar, p, ScalingMethod::Fitted);
        const std::string name = rotated ? "rotated frames" : "identity frames";
        expectFitted(f, avatar, p, name);
        EXPECT_FALSE(f.legsFromHipJoints);
        EXPECT_NEAR(dist(f.skeleton, HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg) +
                        dist(f.skeleton, HumanBone::LeftLowerLeg, HumanBone::LeftFoot),
                    p.measurements.legLength, 0.001) << name;
    }
}

TEST(FitSkeleton, HipJointsFromLegSwingsPlaceTheHips) {
    for (bool rotated : {false, true}) {
        const Skeleton avatar = testHumanoid(rotated);
        const Profile p = testProfile(true);
        const FittedSkeleton f = fitSkeleton(avatar, p, ScalingMethod::Fitted);
        expectFitted(f, avatar, p, rotated ? "rotated frames" : "identity frames");
        EXPECT_TRUE(f.legsFromHipJoints);
        EXPECT_NEAR(restPosition(f.skeleton, HumanBone::LeftUpperLeg).y, 0.93, 0.001);
        EXPECT_NEAR(restPosition(f.skeleton, HumanBone::RightUpperLeg).y, 0.93, 0.001);
    }
}

// Step 2c's hip joints 18 cm apart: the avatar's hip joints end as far apart, each knee moved by
// its share of the leg, the ankles where they were (to the legs' stretch); without hip joints
// the avatar's own width stays.
TEST(FitSkeleton, HipJointsStandAsFarApartAsTheUsersWithTheAnklesWhereTheyWere) {
    for (double apart : {0.14, 0.18, 0.24}) {
        const Skeleton avatar = testHumanoid(false);
        Profile p = testProfile(true);
        p.joints.leftHip->x = -0.5 * apart;
        p.joints.rightHip->x = 0.5 * apart;
        const FittedSkeleton f = fitSkeleton(avatar, p, ScalingMethod::Fitted);
        const FittedSkeleton u = fitSkeleton(avatar, p, ScalingMethod::Uniform);
        EXPECT_NEAR(dist(f.skeleton, HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg), apart, 1e-9) << apart;
        const double was = dist(u.skeleton, HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg);
        for (HumanBone foot : {HumanBone::LeftFoot, HumanBone::RightFoot})
            EXPECT_NEAR(restPosition(f.skeleton, foot).x, restPosition(u.skeleton, foot).x, 0.002) << apart;
        // The knee moved outward (or inward) by less than the hip did, in the same direction.
        const double hipMoved = restPosition(f.skeleton, HumanBone::RightUpperLeg).x - restPosition(u.skeleton, HumanBone::RightUpperLeg).x;
        const double kneeMoved = restPosition(f.skeleton, HumanBone::RightLowerLeg).x - restPosition(u.skeleton, HumanBone::RightLowerLeg).x;
        EXPECT_NEAR(hipMoved, 0.5 * (apart - was), 1e-6) << apart;
        EXPECT_GT(kneeMoved * hipMoved, 0) << apart;
        EXPECT_LT(std::abs(kneeMoved), std::abs(hipMoved)) << apart;
        EXPECT_EQ(f.chains.front().chain, "hip width");
    }
    const Skeleton avatar = testHumanoid(false);
    const FittedSkeleton noHips = fitSkeleton(avatar, testProfile(false), ScalingMethod::Fitted);
    const FittedSkeleton uniform = fitSkeleton(avatar, testProfile(false), ScalingMethod::Uniform);
    EXPECT_NEAR(dist(noHips.skeleton, HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg),
                dist(uniform.skeleton, HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg), 1e-9);
    EXPECT_NE(noHips.chains.front().chain, "hip width");
}

TEST(FitSkeleton, SameModelSpaceResultWhateverTheJointFrames) {
    const Profile p = testProfile(true);
    const FittedSkeleton a = fitSkeleton(testHumanoid(false), p, ScalingMethod::Fitted);
    const FittedSkeleton b = fitSkeleton(testHumanoid(true), p, ScalingMethod::Fitted);
    for (int k = 0; k < kHumanBoneCount; ++k) {
        const HumanBone bone = static_cast<HumanBone>(k);
        EXPECT_LT(glm::distance(restPosition(a.skeleton, bone), restPosition(b.skeleton, bone)), 1e-9) << humanBoneName(bone);
    }
}

// A vertex at the wrist, bound to the forearm or to the hand, follows the fitted wrist.
TEST(FitSkeleton, SkinnedVerticesFollowTheFittedJoints) {
    for (bool rotated : {false, true}) {
        const Skeleton avatar = testHumanoid(rotated);
        const FittedSkeleton f = fitSkeleton(avatar, testProfile(true), ScalingMethod::Fitted);
        std::vector<glm::dmat4> inverseBind;
        for (const glm::dmat4& m : modelTransforms(avatar)) inverseBind.push_back(glm::inverse(m));
        const auto palette = skinningPalette(modelTransforms(f.skeleton), f, inverseBind);
        const HumanBone wrists[2] = {HumanBone::LeftHand, HumanBone::RightHand};
        const HumanBone forearms[2] = {HumanBone::LeftLowerArm, HumanBone::RightLowerArm};
        for (int side = 0; side < 2; ++side) {
            AvatarVertex v;
            v.position = glm::vec3(restPosition(avatar, wrists[side]));
            v.joints = glm::u16vec4(avatar.bone[index(forearms[side])], avatar.bone[index(wrists[side])], 0, 0);
            for (const glm::vec4 w : {glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0.5, 0.5, 0, 0)}) {
                v.weights = w;
                EXPECT_LT(glm::distance(skinPoint(palette, v), restPosition(f.skeleton, wrists[side])), 1e-5)
                    << "side " << side << " weights " << w.x << "," << w.y;
            }
        }
    }
}

// Step 3's result satisfies step 3: fitted again with the same profile (an exported avatar is
// loaded so) no chain moves, even where the user's hips differ in height.
void expectFitAgainChangesNothing(const FittedSkeleton& first, const Profile& p, const std::string& name) {
    const FittedSkeleton again = fitSkeleton(first.skeleton, p, ScalingMethod::Fitted);
    EXPECT_NEAR(again.uniformScale, 1.0, 1e-12) << name;
    ASSERT_EQ(again.chains.size(), first.chains.size()) << name;
    for (size_t k = 0; k < first.chains.size(); ++k) {
        EXPECT_NEAR(again.chains[k].original, first.chains[k].fitted, 1e-9) << name << ": " << first.chains[k].chain;
        EXPECT_NEAR(again.chains[k].fitted, first.chains[k].fitted, 1e-9) << name << ": " << first.chains[k].chain;
    }
    for (int b = 0; b < kHumanBoneCount; ++b) {
        const HumanBone bone = static_cast<HumanBone>(b);
        if (first.skeleton.has(bone)) {
            EXPECT_LT(glm::distance(restPosition(again.skeleton, bone), restPosition(first.skeleton, bone)), 1e-9)
                << name << ": " << humanBoneName(bone);
        }
    }
}

TEST(FitSkeleton, FittingItsOwnResultAgainChangesNothing) {
    Profile p = testProfile(true);
    p.joints.rightHip->y = 0.915;  // the user's hips 1.5 cm apart in height
    for (bool rotated : {false, true}) {
        const Skeleton avatar = testHumanoid(rotated);
        const FittedSkeleton f = fitSkeleton(avatar, p, ScalingMethod::Fitted);
        const std::string name = rotated ? "rotated frames" : "identity frames";
        // The rigid pelvis stands at the mean of the two hips, and both feet stay on the floor.
        EXPECT_NEAR(restPosition(f.skeleton, HumanBone::LeftUpperLeg).y, 0.9225, 1e-9) << name;
        EXPECT_NEAR(restPosition(f.skeleton, HumanBone::RightUpperLeg).y, 0.9225, 1e-9) << name;
        for (HumanBone foot : {HumanBone::LeftFoot, HumanBone::RightFoot})
            EXPECT_NEAR(restPosition(f.skeleton, foot).y, restPosition(avatar, foot).y * f.uniformScale, 1e-9) << name;
        expectFitAgainChangesNothing(f, p, name);
        expectFitAgainChangesNothing(fitSkeleton(avatar, testProfile(false), ScalingMethod::Fitted), testProfile(false),
                                     name + ", the paper's L_leg");
    }
}

// A head too large for the neck to bring the eyes down to the headset (shoulders high under
// the eyes): the neck keeps a quarter of itself and the whole avatar is scaled down, below the
// paper's eye-height ratio, until the eyes reach h(T_HMD); the chains still meet their targets.
TEST(FitSkeleton, AHeadLargeForItsNeckScalesTheAvatarDownUntilTheEyesReachTheHeadset) {
    Profile p = testProfile(true);
    p.joints.leftShoulder.y = p.joints.rightShoulder.y = 1.57;
    for (bool rotated : {false, true}) {
        const Skeleton avatar = testHumanoid(rotated);
        const FittedSkeleton f = fitSkeleton(avatar, p, ScalingMethod::Fitted);
        const std::string name = rotated ? "rotated frames" : "identity frames";
        EXPECT_LT(f.uniformScale, 0.98 * 1.72 / 1.66) << name;
        EXPECT_NEAR(f.skeleton.eyeHeight, 1.72, 1e-9) << name;
        EXPECT_NEAR(0.5 * (restPosition(f.skeleton, HumanBone::LeftEye).y + restPosition(f.skeleton, HumanBone::RightEye).y), 1.72,
                    1e-9) << name;
        EXPECT_NEAR(f.boneStretch[f.skeleton.bone[index(HumanBone::Neck)]], 0.25, 1e-9) << name;
        EXPECT_NEAR(restPosition(f.skeleton, HumanBone::LeftUpperArm).y, 1.57, 1e-9) << name;
        EXPECT_NEAR(dist(f.skeleton, HumanBone::LeftUpperArm, HumanBone::RightUpperArm), 0.40, 1e-9) << name;
        ASSERT_EQ(f.chains.back().chain, "neck");
        EXPECT_NE(f.chains.back().target.find("the head is large for the body: the whole avatar scaled"), std::string::npos)
            << f.chains.back().target;
        expectFitAgainChangesNothing(f, p, name);
    }
}

TEST(FitSkeleton, MissingBonesAndAbsurdMeasurementsAreRefused) {
    Skeleton noElbow = testHumanoid(false);
    noElbow.bone[index(HumanBone::LeftLowerArm)] = -1;
    EXPECT_THROW(fitSkeleton(noElbow, testProfile(false), ScalingMethod::Fitted), InputError);
    Profile bad = testProfile(false);
    bad.measurements.armLengthLeft = 0.0;
    EXPECT_THROW(fitSkeleton(testHumanoid(false), bad, ScalingMethod::Fitted), InputError);
    bad = testProfile(false);
    bad.measurements.eyeHeight = 0.0;
    EXPECT_THROW(fitSkeleton(testHumanoid(false), bad, ScalingMethod::Uniform), InputError);
}

}  // namespace
}  // namespace fa
