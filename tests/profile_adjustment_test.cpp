// Fine adjustment after calibration (profile_adjustment.h): each change moves the fitted
// skeleton by exactly what it says, reset gives the measured profile back byte for byte, the
// bounds refuse, and the profile's JSON keeps the record (profile_io.h).
#include <gtest/gtest.h>

#include <cmath>

#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "profile_adjustment.h"
#include "profile_io.h"
#include "simulation.h"
#include "test_support.h"

namespace fa {
namespace {

using testing_support::inputErrorOf;

constexpr double kExact = 1e-9;  // metres: what rounding leaves of an exact change

class ProfileAdjustment : public ::testing::Test {
protected:
    // One whole calibration of the simulated standard user (seed 1), coupled to SA_male as a
    // session saves it: leg swings measured, a T-pose record, offsets.
    static void SetUpTestSuite() {
        avatar_ = new Skeleton(resolveAvatarSkeleton(kDefaultAvatar));
        measured_ = new Profile(calibrateRecording(simulate(SimScript::Calibration, SimulatedBody{}, 1).recording, {}));
        coupleAvatar(*measured_, *avatar_, kDefaultAvatar, ScalingMethod::Fitted, WalkinMode::Measured);
    }
    static void TearDownTestSuite() {
        delete avatar_;
        delete measured_;
    }
    static Profile adjusted(const AdjustmentChange& c) { return adjustProfile(*measured_, c, avatar_); }
    static FittedSkeleton fitted(const Profile& p) { return fitSkeleton(*avatar_, p, ScalingMethod::Fitted); }

    static Skeleton* avatar_;
    static Profile* measured_;
};
Skeleton* ProfileAdjustment::avatar_ = nullptr;
Profile* ProfileAdjustment::measured_ = nullptr;

double reach(const Skeleton& s, int side) {  // shoulder joint to wrist along the arm's two bones
    const HumanBone upper = side ? HumanBone::RightUpperArm : HumanBone::LeftUpperArm;
    const HumanBone lower = side ? HumanBone::RightLowerArm : HumanBone::LeftLowerArm;
    const HumanBone hand = side ? HumanBone::RightHand : HumanBone::LeftHand;
    return glm::distance(restPosition(s, upper), restPosition(s, lower)) +
           glm::distance(restPosition(s, lower), restPosition(s, hand));
}

double shoulderHeight(const Skeleton& s) {
    return 0.5 * (restPosition(s, HumanBone::LeftUpperArm).y + restPosition(s, HumanBone::RightUpperArm).y);
}

TEST_F(ProfileAdjustment, ArmChangesLengthenEachFittedArmByExactlyTheChange) {
    ASSERT_TRUE(measured_->offsets && measured_->tpose && measured_->hips);
    const FittedSkeleton before = fitted(*measured_);
    const FittedSkeleton after = fitted(adjusted({.armLengthLeft = 0.03, .armLengthRight = -0.02}));
    EXPECT_NEAR(reach(after.skeleton, 0) - reach(before.skeleton, 0), 0.03, kExact);
    EXPECT_NEAR(reach(after.skeleton, 1) - reach(before.skeleton, 1), -0.02, kExact);
    // Nothing else moved: the shoulders stay where they were.
    EXPECT_NEAR(glm::distance(restPosition(after.skeleton, HumanBone::LeftUpperArm),
                              restPosition(before.skeleton, HumanBone::LeftUpperArm)), 0.0, kExact);
}

TEST_F(ProfileAdjustment, ShoulderWidthSpreadsTheShouldersAndKeepsTheirHeight) {
    const Profile p = adjusted({.shoulderWidth = 0.04});
    EXPECT_NEAR(glm::distance(p.joints.leftShoulder, p.joints.rightShoulder),
                measured_->measurements.shoulderWidth + 0.04, kExact);
    EXPECT_NEAR(p.measurements.shoulderWidth, measured_->measurements.shoulderWidth + 0.04, kExact);
    EXPECT_NEAR(p.measurements.torsoLength, measured_->measurements.torsoLength, kExact);
    const FittedSkeleton before = fitted(*measured_), after = fitted(p);
    auto width = [](const Skeleton& s) {
        return glm::distance(restPosition(s, HumanBone::LeftUpperArm), restPosition(s, HumanBone::RightUpperArm));
    };
    EXPECT_NEAR(width(after.skeleton) - width(before.skeleton), 0.04, kExact);
    EXPECT_NEAR(shoulderHeight(after.skeleton), shoulderHeight(before.skeleton), kExact);
}

TEST_F(ProfileAdjustment, TorsoMovesTheShouldersAndTheEyesStayAtTheHeadset) {
    const Profile p = adjusted({.torsoLength = -0.025});
    EXPECT_NEAR(p.measurements.torsoLength - measured_->measurements.torsoLength, -0.025, kExact);
    EXPECT_NEAR(p.measurements.neckLength - measured_->measurements.neckLength, 0.025, kExact);
    EXPECT_EQ(p.measurements.eyeHeight, measured_->measurements.eyeHeight);
    EXPECT_EQ(p.joints.neck, measured_->joints.neck);
    const FittedSkeleton before = fitted(*measured_), after = fitted(p);
    EXPECT_NEAR(shoulderHeight(after.skeleton) - shoulderHeight(before.skeleton), -0.025, kExact);
    EXPECT_NEAR(after.skeleton.eyeHeight, before.skeleton.eyeHeight, kExact);
}

TEST_F(ProfileAdjustment, ATorsoRaisedPastTheAvatarsNeckShrinksTheAvatarSoTheEyesStayAtTheHeadset) {
    // SA_male's neck, fitted to this user, is short: shoulders 2.5 cm higher would need less
    // than the quarter of it step 3 keeps, so step 3 scales the whole avatar down (its head
    // smaller) until the eyes reach the headset again, and its report says so.
    const FittedSkeleton before = fitted(*measured_), after = fitted(adjusted({.torsoLength = 0.025}));
    EXPECT_NEAR(shoulderHeight(after.skeleton) - shoulderHeight(before.skeleton), 0.025, kExact);
    const ChainReport& neck = after.chains.back();
    ASSERT_EQ(neck.chain, "neck");
    EXPECT_NE(neck.target.find("the head is large for the body"), std::string::npos) << neck.target;
    EXPECT_LT(after.uniformScale, before.uniformScale - 0.005);
    EXPECT_NEAR(after.skeleton.eyeHeight, before.skeleton.eyeHeight, kExact);
}

TEST_F(ProfileAdjustment, LegsRaiseTheHipJointsByTheChangeInStageAndInTheRootFrame) {
    const Profile p = adjusted({.legLength = -0.03});
    EXPECT_NEAR(p.joints.leftHip->y - measured_->joints.leftHip->y, -0.03, kExact);
    EXPECT_NEAR(p.measurements.legLength - measured_->measurements.legLength, -0.03, kExact);
    // The hips in the root tracker's frame say the same place (jointsAtWalkin carries them so).
    const Pose& root = p.tpose->devices[index(BodyPart::Root)];
    EXPECT_NEAR(glm::distance(transformPoint(root, p.hips->leftInRoot), *p.joints.leftHip), 0.0, kExact);
    const FittedSkeleton before = fitted(*measured_), after = fitted(p);
    ASSERT_TRUE(after.legsFromHipJoints);
    EXPECT_NEAR(restPosition(after.skeleton, HumanBone::LeftUpperLeg).y -
                    restPosition(before.skeleton, HumanBone::LeftUpperLeg).y, -0.03, kExact);
    // Step 4 again with the shorter legs: the root tracker now sits higher above the avatar's hips.
    EXPECT_GT(glm::distance(p.offsets->root.position, measured_->offsets->root.position), 0.01);
    EXPECT_EQ(p.offsets->avatar, kDefaultAvatar);
}

TEST_F(ProfileAdjustment, WithoutLegSwingsTheLegChainGrowsByTheChange) {
    Profile noHips = *measured_;
    noHips.hips.reset();
    noHips.joints.leftHip.reset();
    noHips.joints.rightHip.reset();
    const Profile p = adjustProfile(noHips, {.legLength = 0.04}, avatar_);
    auto leg = [](const Skeleton& s) {
        return glm::distance(restPosition(s, HumanBone::LeftUpperLeg), restPosition(s, HumanBone::LeftLowerLeg)) +
               glm::distance(restPosition(s, HumanBone::LeftLowerLeg), restPosition(s, HumanBone::LeftFoot));
    };
    EXPECT_NEAR(leg(fitted(p).skeleton) - leg(fitted(noHips).skeleton), 0.04, kExact);
}

TEST_F(ProfileAdjustment, HeadCentreMovesInTheHmdFrame) {
    const Profile p = adjusted({.headCenter = Vec3(0, -0.01, 0.02)});
    EXPECT_NEAR(glm::distance(p.headCenter, measured_->headCenter + Vec3(0, -0.01, 0.02)), 0.0, kExact);
}

TEST_F(ProfileAdjustment, ResetAndZeroGiveTheMeasuredProfileByteForByte) {
    const std::string original = formatProfile(*measured_);
    const Profile once = adjusted({.armLengthLeft = 0.01, .legLength = 0.02, .headCenter = Vec3(0.01, 0, 0)});
    ASSERT_TRUE(once.adjustments);
    EXPECT_NE(formatProfile(once), original);
    EXPECT_EQ(formatProfile(measuredProfile(once)), original);
    EXPECT_EQ(formatProfile(adjustProfile(once, {}, avatar_)), original);
    // A change counts from the measured body, not from the last adjustment: twice is once.
    const AdjustmentChange second{.torsoLength = -0.01};
    EXPECT_EQ(formatProfile(adjustProfile(once, second, avatar_)), formatProfile(adjusted(second)));
    // Read back from its JSON, the adjusted profile resets the same way.
    EXPECT_EQ(formatProfile(measuredProfile(parseProfile(formatProfile(once), "once.json"))), original);
}

TEST_F(ProfileAdjustment, AnAdjustedProfileRoundTripsAndAnOlderOneLoadsWithout) {
    const AdjustmentChange change{.armLengthLeft = 0.012, .armLengthRight = -0.007, .legLength = 0.015,
                                  .torsoLength = -0.004, .shoulderWidth = 0.02, .headCenter = Vec3(0, 0.005, -0.01)};
    const Profile p = adjusted(change);
    const std::string json = formatProfile(p);
    EXPECT_NE(json.find("\"adjustments\""), std::string::npos);
    const Profile back = parseProfile(json, "adjusted.json");
    ASSERT_TRUE(back.adjustments);
    EXPECT_EQ(back.adjustments->change, change);
    EXPECT_EQ(formatProfile(back), json);
    // A profile from before adjustments (no key) loads as measured; older readers see the
    // adjusted values at the top level, which is what they fit to.
    const Profile older = parseProfile(formatProfile(*measured_), "older.json");
    EXPECT_FALSE(older.adjustments);
    EXPECT_EQ(measuredBody(older).measurements.armLengthLeft, measured_->measurements.armLengthLeft);
    EXPECT_NEAR(back.measurements.armLengthLeft, measured_->measurements.armLengthLeft + 0.012, kExact);
}

TEST_F(ProfileAdjustment, ChangesBeyondTheBoundsAreRefusedNamingTheField) {
    EXPECT_NE(inputErrorOf([] { adjusted({.armLengthLeft = 0.101}); })
                  .find("adjustments.arm_length_left: +10.1 cm is beyond the bound of 10.0 cm"),
              std::string::npos);
    // 20 % of the measured shoulder width (about 37 cm) is tighter than 10 cm.
    const double bound = lengthChangeBound(measured_->measurements, AdjustedLength::ShoulderWidth);
    EXPECT_NEAR(bound, 0.2 * measured_->measurements.shoulderWidth, 1e-12);
    EXPECT_NO_THROW(adjusted({.shoulderWidth = -0.99 * bound}));
    EXPECT_NE(inputErrorOf([&] { adjusted({.shoulderWidth = -1.01 * bound}); }).find("adjustments.shoulder_width: "),
              std::string::npos);
    EXPECT_NE(inputErrorOf([] { adjusted({.headCenter = Vec3(0, 0, 0.06)}); })
                  .find("adjustments.head_center: +6.0 cm along z is beyond the bound of 5.0 cm"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([] { adjusted({.legLength = std::nan("")}); }).find("adjustments.leg_length: not a finite"),
              std::string::npos);
    // The same bounds when reading: a hand-edited file is refused, naming the field.
    std::string json = formatProfile(adjusted({.torsoLength = 0.01}));
    json.replace(json.find("\"torso_length\": 0.01"), std::string("\"torso_length\": 0.01").size(),
                 "\"torso_length\": 0.5");
    EXPECT_NE(inputErrorOf([&] { parseProfile(json, "edited.json"); }).find("edited.json: adjustments.torso_length: +50.0 cm"),
              std::string::npos);
    std::string noMeasured = formatProfile(adjusted({.torsoLength = 0.01}));
    noMeasured.replace(noMeasured.find("\"measured\""), 10, "\"measureD\"");
    EXPECT_NE(inputErrorOf([&] { parseProfile(noMeasured, "edited.json"); }).find("adjustments.measured: missing"),
              std::string::npos);
}

}  // namespace
}  // namespace fa
