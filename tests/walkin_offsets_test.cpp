// Step 4: the walk-in offsets, against a simulated user whose true joints are known.
#include <gtest/gtest.h>

#include "calibration_flow.h"
#include "error.h"
#include "simulation.h"
#include "test_humanoid.h"
#include "walkin_offsets.h"

namespace fa {
namespace {

struct WalkinCase {
    Simulation sim;
    Profile profile;
    FittedSkeleton avatar;
    const SimJoints* truth = nullptr;  // at the walk-in press
};

WalkinCase makeCase(std::uint64_t seed, const Vec3& off) {
    SimulationOptions options;
    options.walkinMisalignment = off;
    WalkinCase c{simulate(SimScript::Calibration, SimulatedBody{}, seed, options), {}, {}, nullptr};
    c.profile = calibrateRecording(c.sim.recording, {});
    c.avatar = fitSkeleton(testHumanoid(false), c.profile, ScalingMethod::Fitted);
    for (const SimTruthFrame& f : c.sim.truth)
        if (f.time == c.profile.walkin->time) c.truth = &f.joints;
    return c;
}

Vec3 placed(const WalkinResult& r, const FittedSkeleton& a, HumanBone b) {
    return transformPoint(r.placement, restPosition(a.skeleton, b));
}

TEST(WalkinOffsets, CarriedJointsAreWhereTheUserIsAtThePress) {
    const WalkinCase c = makeCase(3, Vec3(0.02, 0, 0));
    ASSERT_NE(c.truth, nullptr);
    const JointsAtWalkin j = jointsAtWalkin(c.profile);
    EXPECT_LT(glm::distance(j.leftShoulder, c.truth->upperArm[0]), 0.015);
    EXPECT_LT(glm::distance(j.rightShoulder, c.truth->upperArm[1]), 0.015);
    EXPECT_LT(glm::distance(j.neck, c.truth->head), 0.015);
    ASSERT_TRUE(j.leftHip && j.rightHip);
    EXPECT_LT(glm::distance(*j.leftHip, c.truth->upperLeg[0]), 0.01);
    EXPECT_LT(glm::distance(*j.rightHip, c.truth->upperLeg[1]), 0.01);
}

// A user two centimetres off inside the avatar: the paper's offsets keep the avatar where it
// stood; the measured ones put it on the user's joints.
TEST(WalkinOffsets, MeasuredPlacementFollowsTheUserNotTheSpot) {
    for (const Vec3 off : {Vec3(0.02, 0, 0), Vec3(0, 0, -0.02), Vec3(-0.014, 0, 0.014)}) {
        const WalkinCase c = makeCase(5, off);
        ASSERT_NE(c.truth, nullptr);
        const WalkinResult paper = computeWalkinOffsets(c.profile, c.avatar, "test", ScalingMethod::Fitted, WalkinMode::Paper);
        const WalkinResult measured = computeWalkinOffsets(c.profile, c.avatar, "test", ScalingMethod::Fitted, WalkinMode::Measured);
        EXPECT_NEAR(paper.standingOff, 0.02, 0.012);
        for (int side = 0; side < 2; ++side) {
            const HumanBone hip = side ? HumanBone::RightUpperLeg : HumanBone::LeftUpperLeg;
            const HumanBone shoulder = side ? HumanBone::RightUpperArm : HumanBone::LeftUpperArm;
            EXPECT_LT(glm::distance(placed(measured, c.avatar, hip), c.truth->upperLeg[side]), 0.01) << "hip " << side;
            EXPECT_LT(glm::distance(placed(measured, c.avatar, shoulder), c.truth->upperArm[side]), 0.015) << "shoulder " << side;
            EXPECT_GT(glm::distance(placed(paper, c.avatar, hip), c.truth->upperLeg[side]), 0.012) << "paper hip " << side;
        }
    }
}

TEST(WalkinOffsets, OffsetsReproduceThePlacedJoints) {
    const WalkinCase c = makeCase(2, Vec3(0.01, 0, 0.01));
    const WalkinResult r = computeWalkinOffsets(c.profile, c.avatar, "test", ScalingMethod::Fitted, WalkinMode::Measured);
    // joint = tracker * offset^-1, at the press: the hips where the placement put them.
    const Pose& root = c.profile.walkin->devices[index(BodyPart::Root)];
    const Quat inv = glm::conjugate(r.offsets.root.rotation);
    const Vec3 hips = root.position + root.rotation * (inv * -r.offsets.root.position);
    EXPECT_LT(glm::distance(hips, placed(r, c.avatar, HumanBone::Hips)), 1e-9);
    EXPECT_EQ(r.offsets.method, "fitted");
    EXPECT_EQ(r.offsets.avatar, "test");
}

// The toe-out from the turn between the two foot trackers, whatever way both are strapped on.
TEST(WalkinOffsets, ToeOutIsHalfTheTurnBetweenTheFootTrackers) {
    WalkinCase c = makeCase(4, Vec3(0.0));
    const Quat up0 = glm::angleAxis(0.7, Vec3(0, 1, 0));  // the user's facing
    const Quat strap = glm::angleAxis(1.1, glm::normalize(Vec3(0.3, 0.8, -0.5)));  // the same on both feet
    auto& d = c.profile.walkin->devices;
    for (const double out : {0.0, 0.05, 0.12, 0.3}) {
        d[index(BodyPart::LeftFoot)].rotation = up0 * glm::angleAxis(out, Vec3(0, 1, 0)) * strap;
        d[index(BodyPart::RightFoot)].rotation = up0 * glm::angleAxis(-out, Vec3(0, 1, 0)) * strap;
        EXPECT_NEAR(toeOutAtWalkin(c.profile), out, 1e-9) << out;
    }
    // Toes turned in, or out past any stance, read as straps put on differently: feet straight.
    for (const double out : {-0.1, 0.6}) {
        d[index(BodyPart::LeftFoot)].rotation = up0 * glm::angleAxis(out, Vec3(0, 1, 0)) * strap;
        d[index(BodyPart::RightFoot)].rotation = up0 * glm::angleAxis(-out, Vec3(0, 1, 0)) * strap;
        EXPECT_EQ(toeOutAtWalkin(c.profile), 0.0) << out;
    }
}

// The simulated user stands with the toes out 0.12 rad a foot; the measured walk-in turns the
// avatar's feet out as far, the paper's keeps them as the avatar stands.
TEST(WalkinOffsets, MeasuredWalkinTurnsTheAvatarsFeetLikeTheUsers) {
    const WalkinCase c = makeCase(5, Vec3(0.0));
    const WalkinResult measured = computeWalkinOffsets(c.profile, c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Measured);
    const WalkinResult paper = computeWalkinOffsets(c.profile, c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Paper);
    EXPECT_NEAR(measured.toeOut, 0.12, 0.01);
    EXPECT_EQ(paper.toeOut, 0.0);
    // The ankle's rotation the offsets give at the press (tracker * offset^-1), against the
    // avatar's foot at the spot: turned out about up by toeOut, left foot to the left.
    const Pose& tracker = c.profile.walkin->devices[index(BodyPart::LeftFoot)];
    const Quat ankle = tracker.rotation * glm::conjugate(measured.offsets.leftFoot.rotation);
    const Vec3 toes = ankle * Vec3(0, 0, -1);
    const glm::dmat4 foot = modelTransforms(c.avatar.skeleton)[c.avatar.skeleton.bone[index(HumanBone::LeftFoot)]];
    const Vec3 straight = measured.placement.rotation * (glm::quat_cast(glm::dmat3(foot)) * Vec3(0, 0, -1));
    const double turned = std::atan2(glm::cross(straight, toes).y, glm::dot(straight, toes));
    EXPECT_NEAR(turned, measured.toeOut, 0.01);
}

// Feet wider than the hips: the measured walk-in turns each avatar leg out about its hip until
// its ankle is under the user's, the knee following by its share of the leg, the hip and the
// foot's orientation as they were; the foot tracker's offset to the ankle stays what it was.
// Feet much further out are a tracker off the instep: the turn stops at kMaxStanceTurn.
TEST(WalkinOffsets, MeasuredWalkinStandsTheAvatarsLegsOnTheUsersStance) {
    const WalkinCase c = makeCase(5, Vec3(0.0));
    const Skeleton& s = c.avatar.skeleton;
    const WalkinResult before = computeWalkinOffsets(c.profile, c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Measured);
    auto widened = [&](double metres) {
        Profile p = c.profile;
        for (int side : {0, 1}) {
            const Vec3 out = before.placement.rotation * Vec3(side == 0 ? -1.0 : 1.0, 0, 0);
            p.walkin->devices[index(side == 0 ? BodyPart::LeftFoot : BodyPart::RightFoot)].position += metres * out;
        }
        return computeWalkinOffsets(p, c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Measured);
    };
    const WalkinResult wide = widened(0.04);
    auto at = [&](const WalkinResult& w, HumanBone b) { return Vec3(w.model[s.bone[index(b)]][3]); };
    const HumanBone hips[2] = {HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg};
    const HumanBone knees[2] = {HumanBone::LeftLowerLeg, HumanBone::RightLowerLeg};
    const HumanBone feet[2] = {HumanBone::LeftFoot, HumanBone::RightFoot};
    for (int side : {0, 1}) {
        const double out = side == 0 ? -1.0 : 1.0;
        EXPECT_GT(wide.stanceTurn[side], before.stanceTurn[side] + 0.03) << side;
        EXPECT_LT(glm::distance(at(wide, hips[side]), at(before, hips[side])), 1e-9);
        EXPECT_NEAR(out * (at(wide, feet[side]).x - at(before, feet[side]).x), 0.04, 0.004) << side;
        const double share = glm::distance(at(before, hips[side]), at(before, knees[side])) /
                             glm::distance(at(before, hips[side]), at(before, feet[side]));
        EXPECT_NEAR(out * (at(wide, knees[side]).x - at(before, knees[side]).x), 0.04 * share, 0.004) << side;
        const Quat footBefore = glm::quat_cast(glm::dmat3(before.model[s.bone[index(feet[side])]]));
        const Quat footWide = glm::quat_cast(glm::dmat3(wide.model[s.bone[index(feet[side])]]));
        EXPECT_GT(std::abs(glm::dot(footBefore, footWide)), 1.0 - 1e-9);
    }
    EXPECT_LT(glm::distance(wide.offsets.leftFoot.position, before.offsets.leftFoot.position), 0.004);
    EXPECT_LT(glm::distance(wide.offsets.rightFoot.position, before.offsets.rightFoot.position), 0.004);

    // Feet far out, or in past the body's middle: trackers off the instep, the legs straight.
    for (const double metres : {0.4, -0.5 * glm::distance(at(before, hips[0]), at(before, hips[1])) - 0.03}) {
        const WalkinResult off = widened(metres);
        for (int side : {0, 1}) {
            EXPECT_EQ(off.stanceTurn[side], 0.0) << metres;
            EXPECT_LT(glm::distance(at(off, feet[side]), Vec3(modelTransforms(s)[s.bone[index(feet[side])]][3])), 1e-9);
        }
    }
    // A foot tracker's pose not a number: no toe-out, no turn, no NaN in the avatar's joints.
    Profile broken = c.profile;
    broken.walkin->devices[index(BodyPart::LeftFoot)].rotation = Quat(NAN, 0, 0, 0);
    broken.walkin->devices[index(BodyPart::RightFoot)].position.x = NAN;
    const WalkinResult nan = computeWalkinOffsets(broken, c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Measured);
    EXPECT_EQ(nan.toeOut, 0.0);
    EXPECT_EQ(nan.stanceTurn[1], 0.0);
    for (const glm::dmat4& m : nan.model)
        for (int col = 0; col < 4; ++col) EXPECT_TRUE(isFinite(Vec3(m[col])));
    const WalkinResult paper = computeWalkinOffsets(c.profile, c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Paper);
    EXPECT_EQ(paper.stanceTurn[0], 0.0);
    EXPECT_EQ(paper.model, modelTransforms(s));
}

// A user leaning forward: their shoulders 3 cm further ahead of their hips than the avatar's.
// The measured walk-in leans the avatar's upper body as far, about its hips joint, so the
// avatar's hips and shoulders both come onto the user's; a lean to the side is not taken (the
// shoulder centres are least known along the arms).
TEST(WalkinOffsets, MeasuredWalkinLeansTheAvatarsTorsoLikeTheUsers) {
    const WalkinCase c = makeCase(5, Vec3(0.0));
    const Skeleton& s = c.avatar.skeleton;
    const WalkinResult before = computeWalkinOffsets(c.profile, c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Measured);
    const Pose& root0 = c.profile.tpose->devices[index(BodyPart::Root)];
    const Pose& root1 = c.profile.walkin->devices[index(BodyPart::Root)];
    auto shouldersMoved = [&](const Vec3& inAvatar, const FittedSkeleton* avatar = nullptr) {  // metres, the avatar's model axes at the press
        Profile p = c.profile;
        const Vec3 atPress = before.placement.rotation * inAvatar;
        const Vec3 atTpose = root0.rotation * (glm::conjugate(root1.rotation) * atPress);
        p.joints.leftShoulder += atTpose;
        p.joints.rightShoulder += atTpose;
        return computeWalkinOffsets(p, avatar ? *avatar : c.avatar, "t", ScalingMethod::Fitted, WalkinMode::Measured);
    };
    auto placedAt = [&](const WalkinResult& w, HumanBone b) {
        return transformPoint(w.placement, Vec3(w.model[s.bone[index(b)]][3]));
    };
    const WalkinResult ahead = shouldersMoved(Vec3(0, 0, -0.03));
    const WalkinResult behind = shouldersMoved(Vec3(0, 0, 0.03));
    // The turn is about the hips joint, 5 cm above the hip joints' middle on this rig: 3 cm at
    // the shoulders is 3 cm over the shoulders' height above that joint (an angle between
    // lines from the hip joints' middle would lean a tenth short).
    const double torso = placedAt(before, HumanBone::LeftUpperArm).y - placedAt(before, HumanBone::Hips).y;
    EXPECT_NEAR(ahead.torsoLean - before.torsoLean, std::atan2(0.03, torso), 0.0015);
    EXPECT_NEAR(behind.torsoLean - before.torsoLean, -std::atan2(0.03, torso), 0.0015);
    const Vec3 forward = before.placement.rotation * Vec3(0, 0, -1);
    for (HumanBone b : {HumanBone::LeftUpperArm, HumanBone::RightUpperArm}) {
        EXPECT_NEAR(glm::dot(placedAt(ahead, b) - placedAt(before, b), forward), 0.03, 0.0015);
        EXPECT_NEAR(glm::dot(placedAt(behind, b) - placedAt(before, b), forward), -0.03, 0.0015);
    }
    for (HumanBone b : {HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg, HumanBone::Hips})
        EXPECT_LT(glm::distance(placedAt(ahead, b), placedAt(before, b)), 0.002);

    const WalkinResult aside = shouldersMoved(Vec3(0.03, 0, 0));
    EXPECT_NEAR(aside.torsoLean, before.torsoLean, 0.001);  // against 0.06 for 3 cm ahead
    for (HumanBone b : {HumanBone::Neck, HumanBone::LeftUpperArm, HumanBone::RightUpperArm})
        EXPECT_NEAR(glm::dot(placedAt(aside, b) - placedAt(before, b), forward), 0.0, 0.001);

    // A rig with no spine bone mapped, or one whose legs hang from its spine, has no upper body
    // that can turn alone: it stands straight, its legs still turned to the stance.
    FittedSkeleton noSpine = c.avatar;
    noSpine.skeleton.bone[index(HumanBone::Spine)] = -1;
    const WalkinResult straight = shouldersMoved(Vec3(0, 0, -0.03), &noSpine);
    EXPECT_EQ(straight.torsoLean, 0.0);
    EXPECT_NE(straight.stanceTurn[0], 0.0);
    FittedSkeleton legsOnSpine = c.avatar;
    for (HumanBone leg : {HumanBone::LeftUpperLeg, HumanBone::RightUpperLeg})
        legsOnSpine.skeleton.joints[legsOnSpine.skeleton.bone[index(leg)]].parent =
            legsOnSpine.skeleton.bone[index(HumanBone::Spine)];
    EXPECT_EQ(shouldersMoved(Vec3(0, 0, -0.03), &legsOnSpine).torsoLean, 0.0);
}

TEST(WalkinOffsets, ProfileWithoutWalkinIsRefused) {
    WalkinCase c = makeCase(1, Vec3(0.0));
    c.profile.walkin.reset();
    EXPECT_THROW(computeWalkinOffsets(c.profile, c.avatar, "x", ScalingMethod::Fitted, WalkinMode::Paper), InputError);
    c = makeCase(1, Vec3(0.0));
    c.profile.tpose.reset();
    EXPECT_THROW(computeWalkinOffsets(c.profile, c.avatar, "x", ScalingMethod::Fitted, WalkinMode::Measured), InputError);
    EXPECT_NO_THROW(computeWalkinOffsets(c.profile, c.avatar, "x", ScalingMethod::Fitted, WalkinMode::Paper));
}

}  // namespace
}  // namespace fa

#include "procedural_avatar.h"

namespace fa {
namespace {

// Issue 3's acceptance: a simulated user standing exactly inside the fitted avatar; its
// joints in the walk-in T-pose on the user's true joints, within 1.5 cm (knees 2.5 cm, whose
// place along the leg is the avatar's own thigh-to-shin ratio).
TEST(WalkinOffsets, FittedPresetJointsCoincideWithTheTrueJoints) {
    for (const char* preset : {"SA_male", "W_SA_female", "S_LA_male"}) {
        SimulationOptions options;
        options.walkinMisalignment = Vec3(0.0);
        const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 6, options);
        const Profile profile = calibrateRecording(sim.recording, {});
        const FittedSkeleton fitted = fitSkeleton(makeProceduralSkeleton(*presetProportions(preset), preset), profile,
                                                  ScalingMethod::Fitted);
        const WalkinResult w = computeWalkinOffsets(profile, fitted, preset, ScalingMethod::Fitted, WalkinMode::Measured);
        const SimJoints* truth = nullptr;
        for (const SimTruthFrame& f : sim.truth)
            if (f.time == profile.walkin->time) truth = &f.joints;
        ASSERT_NE(truth, nullptr);
        // The joints as step 4 posed them: the legs turned out to the user's stance.
        auto placed = [&](HumanBone b) { return transformPoint(w.placement, Vec3(w.model[fitted.skeleton.bone[index(b)]][3])); };
        for (int s = 0; s < 2; ++s) {
            const bool left = s == 0;
            EXPECT_LT(glm::distance(placed(left ? HumanBone::LeftUpperArm : HumanBone::RightUpperArm), truth->upperArm[s]), 0.015) << preset;
            EXPECT_LT(glm::distance(placed(left ? HumanBone::LeftHand : HumanBone::RightHand), truth->hand[s]), 0.015) << preset;
            EXPECT_LT(glm::distance(placed(left ? HumanBone::LeftUpperLeg : HumanBone::RightUpperLeg), truth->upperLeg[s]), 0.015) << preset;
            EXPECT_LT(glm::distance(placed(left ? HumanBone::LeftFoot : HumanBone::RightFoot), truth->foot[s]), 0.015) << preset;
            EXPECT_LT(glm::distance(placed(left ? HumanBone::LeftLowerLeg : HumanBone::RightLowerLeg), truth->lowerLeg[s]), 0.025) << preset;
        }
    }
}

}  // namespace
}  // namespace fa
