// profile_io (profile-v1.md): round trips, and a refusal naming the field for each fault.
#include "profile_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "error.h"
#include "round_trip.h"
#include "scratch_dir.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;
using Json = nlohmann::ordered_json;

// Every double of a profile in a fixed order, so that two profiles compare bit for bit.
std::vector<double> allNumbers(const Profile& p) {
    std::vector<double> out;
    auto add = [&](const Vec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); };
    auto addPose = [&](const Pose& pose) {
        add(pose.position);
        out.insert(out.end(), {pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w});
    };
    const Measurements& m = p.measurements;
    out.insert(out.end(), {m.eyeHeight, m.rootHeight, m.leftFootHeight, m.rightFootHeight, m.armLengthLeft,
                           m.armLengthRight, m.legLength, m.torsoLength, m.neckLength, m.eyesLength,
                           m.shoulderWidth});
    add(p.joints.leftShoulder);
    add(p.joints.rightShoulder);
    add(p.joints.neck);
    if (p.joints.leftHip) add(*p.joints.leftHip);
    if (p.joints.rightHip) add(*p.joints.rightHip);
    add(p.headCenter);
    if (p.hips) {
        add(p.hips->leftInRoot);
        add(p.hips->rightInRoot);
        out.insert(out.end(), {p.hips->leftLegLength, p.hips->rightLegLength});
    }
    for (const auto& fit : p.fit) {
        if (fit) out.insert(out.end(), {double(fit->points), fit->radius, fit->rms, fit->seconds});
        if (fit && fit->movedBySymmetry) out.push_back(*fit->movedBySymmetry);
    }
    if (p.walkin) {
        out.insert(out.end(), {p.walkin->time, p.walkin->spot.x, p.walkin->spot.z, p.walkin->spot.yawDeg});
        for (const Pose& pose : p.walkin->devices) addPose(pose);
        if (p.walkin->standingOff) out.push_back(*p.walkin->standingOff);
    }
    if (p.tpose) {
        out.push_back(p.tpose->time);
        for (const Pose& pose : p.tpose->devices) addPose(pose);
    }
    if (p.offsets) {
        addPose(p.offsets->root);
        addPose(p.offsets->leftFoot);
        addPose(p.offsets->rightFoot);
    }
    return out;
}

void expectSameProfile(const Profile& expected, const Profile& actual) {
    EXPECT_EQ(expected.roles, actual.roles);
    EXPECT_EQ(expected.joints.leftHip.has_value(), actual.joints.leftHip.has_value());
    EXPECT_EQ(expected.joints.rightHip.has_value(), actual.joints.rightHip.has_value());
    EXPECT_EQ(expected.hips.has_value(), actual.hips.has_value());
    for (int fit = 0; fit < kFitCount; ++fit) {
        ASSERT_EQ(expected.fit[fit].has_value(), actual.fit[fit].has_value());
        if (!expected.fit[fit]) continue;
        EXPECT_EQ(expected.fit[fit]->outliers, actual.fit[fit]->outliers) << fit;
        EXPECT_EQ(expected.fit[fit]->jumps, actual.fit[fit]->jumps) << fit;
        EXPECT_EQ(expected.fit[fit]->centreStdError, actual.fit[fit]->centreStdError) << fit;
        EXPECT_EQ(expected.fit[fit]->centreUncertainty, actual.fit[fit]->centreUncertainty) << fit;
        EXPECT_EQ(expected.fit[fit]->unfinished, actual.fit[fit]->unfinished) << fit;
    }
    EXPECT_EQ(expected.tpose.has_value(), actual.tpose.has_value());
    ASSERT_EQ(expected.walkin.has_value(), actual.walkin.has_value());
    if (expected.walkin) {
        EXPECT_EQ(expected.walkin->standingOff.has_value(), actual.walkin->standingOff.has_value());
    }
    ASSERT_EQ(expected.offsets.has_value(), actual.offsets.has_value());
    if (expected.offsets) {
        EXPECT_EQ(expected.offsets->avatar, actual.offsets->avatar);
        EXPECT_EQ(expected.offsets->method, actual.offsets->method);
    }
    std::vector<double> e = allNumbers(expected), a = allNumbers(actual);
    ASSERT_EQ(e.size(), a.size());
    for (size_t i = 0; i < e.size(); ++i) EXPECT_TRUE(sameBits(e[i], a[i])) << "number " << i << ": " << e[i] << " vs " << a[i];
}

Profile minimalProfile() {
    Profile p;
    p.roles = {"hmd-serial", "ctrl-2", "ctrl-1", "trk-7", "trk-3", "trk-9"};
    p.measurements = {1.62, 0.98, 0.07, 0.07, 0.61, 0.61, 0.91, 0.45, 0.08, 0.11, 0.37};
    p.joints.leftShoulder = Vec3(-0.185, 1.43, 0.01);
    p.joints.rightShoulder = Vec3(0.185, 1.43, 0.01);
    p.joints.neck = Vec3(0, 1.51, 0.02);
    p.headCenter = Vec3(0, -0.0, 0.09);
    return p;
}

// Every optional section, and doubles that a printf-style writer would not bring back.
Profile fullProfile() {
    Profile p = minimalProfile();
    p.measurements.eyeHeight = 0.1 + 0.2;
    p.measurements.neckLength = 1e-17;
    p.measurements.torsoLength = -0.0;
    p.measurements.legLength = 123456.789012345;
    p.joints.leftHip = Vec3(-0.09, 0.93, 5e-324);
    p.joints.rightHip = Vec3(0.09, 0.93, 1.7976931348623157e308);
    p.hips = HipsInRoot{Vec3(-0.09, -0.05, 0.1), Vec3(0.09, -0.05, 0.1), 0.86, 0.8600000000000001};
    for (int fit = 0; fit < kFitCount; ++fit) p.fit[fit] = FitSummary{70 - fit, 0.61, 0.004 + fit * 1e-4, 9.5, {}, {}, {}, {}, {}, {}};
    // The fits' quality beyond profile-v1.md, on two of them (older profiles have none).
    p.fit[0]->outliers = 3;
    p.fit[0]->jumps = 1;
    p.fit[0]->centreStdError = 0.0012;
    p.fit[0]->centreUncertainty = 0.1 + 0.2;
    p.fit[1]->movedBySymmetry = 0.0123;
    p.fit[3]->outliers = 0;
    p.fit[1]->unfinished = "circle wider: the movement covers 19 of 28 degrees";
    Walkin walkin;
    walkin.time = 52.5;
    walkin.spot = WalkinSpot{0.6, -0.0, 33.3};
    for (int part = 0; part < kBodyPartCount; ++part)
        walkin.devices[part] = Pose{Vec3(part * 0.1, 1.0 / 3.0, -part * 0.7),
                                    glm::normalize(Quat(0.9, 0.1 * part, 0.2, -0.3))};
    walkin.standingOff = 0.012;
    p.walkin = walkin;
    TPoseRecord tpose;
    tpose.time = 2.6;
    for (int part = 0; part < kBodyPartCount; ++part)
        tpose.devices[part] = Pose{Vec3(-part * 0.2, 0.1 + part, 0.3), glm::normalize(Quat(0.7, -0.1, 0.3 * part, 0.2))};
    p.tpose = tpose;
    p.offsets = TrackerOffsets{"SA_male", "fitted", Pose{Vec3(0, -0.08, 0.12), Quat(1, 0, 0, 0)},
                               Pose{Vec3(0.01, 0.02, 0.03), glm::normalize(Quat(0.5, 0.5, 0.5, 0.5))},
                               Pose{Vec3(-0.01, 0.02, 0.03), Quat(0, 0, 1, 0)}};
    return p;
}

TEST(ProfileIo, FullProfileRoundTripsBitForBit) {
    expectRoundTripBitForBit(fullProfile(), formatProfile, parseProfile, expectSameProfile, "p.json");
}

// The fits' quality keys beyond profile-v1.md: written only where known, so a profile of an
// older version rewrites as it was; a count that is not a whole number is refused by name.
TEST(ProfileIo, FitQualityKeysAreWrittenWhereKnownAndCheckedWhenRead) {
    const std::string text = formatProfile(fullProfile());
    const Json json = Json::parse(text);
    EXPECT_EQ(json["fit"]["left_shoulder"]["outliers"], 3);
    EXPECT_EQ(json["fit"]["left_shoulder"]["jumps"], 1);
    EXPECT_DOUBLE_EQ(json["fit"]["left_shoulder"]["centre_std_error"].get<double>(), 0.0012);
    EXPECT_FALSE(json["fit"]["right_shoulder"].contains("outliers"));
    EXPECT_FALSE(json["fit"]["right_shoulder"].contains("centre_uncertainty"));
    EXPECT_DOUBLE_EQ(json["fit"]["right_shoulder"]["moved_by_symmetry"].get<double>(), 0.0123);
    EXPECT_FALSE(json["fit"]["left_shoulder"].contains("moved_by_symmetry"));
    Json bad = json;
    bad["fit"]["left_hip"]["outliers"] = 1.5;
    const std::string message = inputErrorOf([&] { parseProfile(bad.dump(), "p.json"); });
    EXPECT_NE(message.find("fit.left_hip.outliers"), std::string::npos) << message;
}

TEST(ProfileIo, MinimalProfileRoundTripsWithoutOptionalSections) {
    Profile original = minimalProfile();
    std::string text = formatProfile(original);
    EXPECT_EQ(text.find("hips"), std::string::npos);
    EXPECT_EQ(text.find("walkin"), std::string::npos);
    EXPECT_EQ(text.find("\"fit\""), std::string::npos);
    Profile reread = parseProfile(text, "p.json");
    expectSameProfile(original, reread);
    EXPECT_FALSE(reread.fit[0].has_value());
    EXPECT_FALSE(reread.tpose.has_value());
}

TEST(ProfileIo, WritesKeysInTheSpecOrderWithTwoSpaceIndent) {
    std::string text = formatProfile(fullProfile());
    EXPECT_EQ(text.rfind("{\n  \"format\": \"fitted-avatars profile v1\",\n  \"roles\": {\n    \"head\": ", 0), 0u);
    size_t at = 0;
    for (const char* key : {"\"roles\"", "\"measurements\"", "\"eye_height\"", "\"shoulder_width\"", "\"joints\"",
                            "\"head_center\"", "\"hips\"", "\"fit\"", "\"walkin\"", "\"standing_off\"", "\"offsets\""}) {
        size_t next = text.find(key, at);
        EXPECT_NE(next, std::string::npos) << key;
        at = next;
    }
}

std::string specExample() {
    std::ifstream in(std::string(FA_SHARED_DIR) + "/spec/profile-v1.md");
    std::string spec((std::istreambuf_iterator<char>(in)), {});
    size_t start = spec.find("```json\n");
    size_t end = spec.find("```", start + 8);
    if (start == std::string::npos || end == std::string::npos) return "";
    return spec.substr(start + 8, end - start - 8);
}

TEST(ProfileIo, ReadsTheSpecExample) {
    std::string example = specExample();
    ASSERT_FALSE(example.empty()) << "no ```json block in profile-v1.md";
    Profile profile = parseProfile(example, "profile-v1.md");
    EXPECT_EQ(profile.roles[index(BodyPart::LeftHand)], "ctrl-2");
    EXPECT_EQ(profile.measurements.shoulderWidth, 0.37);
    EXPECT_EQ(profile.headCenter.z, 0.09);
    ASSERT_TRUE(profile.fit[static_cast<int>(FitName::Neck)].has_value());
    EXPECT_EQ(profile.fit[static_cast<int>(FitName::Neck)]->points, 60);
    ASSERT_TRUE(profile.walkin && profile.walkin->standingOff);
    EXPECT_EQ(*profile.walkin->standingOff, 0.012);
    ASSERT_TRUE(profile.offsets);
    EXPECT_EQ(profile.offsets->avatar, "SA_male");
}

TEST(ProfileIo, IgnoresUnknownKeysAndNormalisesRotations) {
    Json json = Json::parse(formatProfile(fullProfile()));
    json["future"] = {{"anything", {1, 2, 3}}};
    json["measurements"]["arm_span"] = 1.8;
    json["walkin"]["devices"]["head"]["rotation"] = {0.0, 0.0, 0.0, 2.0};
    Profile profile = parseProfile(json.dump(), "p.json");
    const Quat& q = profile.walkin->devices[index(BodyPart::Head)].rotation;
    EXPECT_EQ(q.w, 1.0);
    EXPECT_EQ(q.x, 0.0);
}

// The refusal that `edit` provokes in the full profile, and what its message must say.
struct BrokenCase {
    std::string name;
    std::function<void(Json&)> edit;
    std::string message;  // after "p.json: "
};

void PrintTo(const BrokenCase& broken, std::ostream* out) { *out << broken.name; }

// Removes the field at a JSON pointer such as "/roles/head".
std::function<void(Json&)> removing(const std::string& pointer) {
    return [pointer](Json& json) {
        Json::json_pointer path(pointer);
        json[path.parent_pointer()].erase(path.back());
    };
}

std::function<void(Json&)> setting(const std::string& pointer, Json value) {
    return [pointer, value](Json& json) { json[Json::json_pointer(pointer)] = value; };
}

std::vector<BrokenCase> brokenCases() {
    std::vector<BrokenCase> cases;
    // Each required field missing once, in the optional sections too.
    for (const char* field :
         {"format", "roles", "roles/head", "roles/left_hand", "roles/right_hand", "roles/root", "roles/left_foot",
          "roles/right_foot", "measurements", "measurements/eye_height", "measurements/root_height",
          "measurements/left_foot_height", "measurements/right_foot_height", "measurements/arm_length_left",
          "measurements/arm_length_right", "measurements/leg_length", "measurements/torso_length",
          "measurements/neck_length", "measurements/eyes_length", "measurements/shoulder_width", "joints",
          "joints/left_shoulder", "joints/right_shoulder", "joints/neck", "head_center", "hips/left_in_root",
          "hips/right_leg_length", "fit/neck/points", "fit/left_hip/rms", "walkin/time", "walkin/spot",
          "walkin/devices", "walkin/devices/right_foot", "walkin/devices/root/rotation", "offsets/avatar",
          "offsets/method", "offsets/left_foot", "offsets/root/position"}) {
        std::string dotted = field;
        std::replace(dotted.begin(), dotted.end(), '/', '.');
        std::string name = "Missing_" + dotted;
        std::replace(name.begin(), name.end(), '.', '_');
        cases.push_back({name, removing(std::string("/") + field), dotted + ": missing"});
    }
    cases.push_back({"WrongFormat", setting("/format", "x"), "format: 'x' is not 'fitted-avatars profile v1'"});
    cases.push_back({"FormatNotAString", setting("/format", 1), "format: not a string but number"});
    cases.push_back({"RootNotAnObject", [](Json& json) { json = Json::array({1, 2}); }, "not a JSON object"});
    cases.push_back({"RolesNotAnObject", setting("/roles", Json::array()), "roles: not a JSON object"});
    cases.push_back({"RoleNotAString", setting("/roles/root", 7), "roles.root: not a string but number"});
    cases.push_back({"RoleEmpty", setting("/roles/root", ""), "roles.root: '' is not a device id"});
    cases.push_back({"RoleWithSpace", setting("/roles/root", "trk 7"), "roles.root: 'trk 7' is not a device id"});
    cases.push_back({"DeviceInTwoRoles", setting("/roles/right_hand", "ctrl-2"),
                     "roles.right_hand: 'ctrl-2' is also roles.left_hand"});
    cases.push_back({"MeasurementIsAString", setting("/measurements/leg_length", "0.91"),
                     "measurements.leg_length: not a number but string"});
    cases.push_back({"MeasurementIsNull", setting("/measurements/eye_height", nullptr),
                     "measurements.eye_height: not a number but null"});
    cases.push_back({"JointTooShort", setting("/joints/neck", {0.0, 1.5}), "joints.neck: expected an array of 3 numbers"});
    cases.push_back({"JointTooLong", setting("/joints/left_hip", {0.0, 1.5, 0.0, 0.0}),
                     "joints.left_hip: expected an array of 3 numbers"});
    cases.push_back({"JointNotAnArray", setting("/head_center", 0.09), "head_center: expected an array of 3 numbers"});
    cases.push_back({"JointElementIsAString", setting("/joints/neck/1", "x"), "joints.neck[1]: not a number but string"});
    cases.push_back({"SpotTooShort", setting("/walkin/spot", {0.6, 0.0}), "walkin.spot: expected an array of 3 numbers"});
    cases.push_back({"RotationOfThree", setting("/offsets/root/rotation", {0.0, 0.0, 1.0}),
                     "offsets.root.rotation: expected an array of 4 numbers"});
    cases.push_back({"ZeroRotation", setting("/walkin/devices/head/rotation", {0.0, 0.0, 0.0, 0.0}),
                     "walkin.devices.head.rotation: a zero quaternion is no rotation"});
    cases.push_back({"FitPointsFractional", setting("/fit/neck/points", 60.5), "fit.neck.points: not a whole number"});
    cases.push_back({"FitPointsNegative", setting("/fit/neck/points", -1), "fit.neck.points: not a count between 0 and 2147483647"});
    cases.push_back({"FitNotAnObject", setting("/fit/left_shoulder", 3), "fit.left_shoulder: not a JSON object"});
    cases.push_back({"StandingOffIsAString", setting("/walkin/standing_off", "far"),
                     "walkin.standing_off: not a number but string"});
    cases.push_back({"UnknownMethod", setting("/offsets/method", "guessed"),
                     "offsets.method: 'guessed' is not fitted or uniform"});
    cases.push_back({"AvatarNotAString", setting("/offsets/avatar", false), "offsets.avatar: not a string but boolean"});
    return cases;
}

class BrokenProfile : public testing::TestWithParam<BrokenCase> {};

std::string refusal(const std::string& text) {
    return inputErrorOf([&] { parseProfile(text, "p.json"); });
}

TEST_P(BrokenProfile, IsRefusedNamingTheField) {
    Json json = Json::parse(formatProfile(fullProfile()));
    GetParam().edit(json);
    EXPECT_EQ(refusal(json.dump()), "p.json: " + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(EveryField, BrokenProfile, testing::ValuesIn(brokenCases()),
                         [](const testing::TestParamInfo<BrokenCase>& info) { return info.param.name; });

// JSON cannot spell inf or nan, but a number too large for a double reads as inf.
TEST(ProfileIo, RefusesNumbersThatOverflowToInfinity) {
    Json json = Json::parse(formatProfile(fullProfile()));
    json["measurements"]["arm_length_left"] = "@";
    json["hips"]["left_in_root"][2] = "@@";
    std::string text = json.dump();
    text.replace(text.find("\"@\""), 3, "1e999");
    EXPECT_EQ(refusal(text), "p.json: measurements.arm_length_left: not a finite number");
    text.replace(text.find("1e999"), 5, "0.61");
    text.replace(text.find("\"@@\""), 4, "-1e400");
    EXPECT_EQ(refusal(text), "p.json: hips.left_in_root[2]: not a finite number");
}

TEST(ProfileIo, RefusesMalformedJson) {
    for (const char* text : {"", "{", "{\"format\": }", "[1, 2,]", "{} trailing", "\xff"}) {
        std::string message = refusal(text);
        EXPECT_EQ(message.rfind("p.json: not valid JSON: parse error at line 1, column ", 0), 0u) << message;
    }
}

using ProfileFile = ScratchDirTest;

TEST_F(ProfileFile, WriteThenReadGivesTheSameProfile) {
    expectFileRoundTrip(fullProfile(), dir / "user.json", writeProfile, readProfile, expectSameProfile);
}

TEST_F(ProfileFile, ErrorsNameThePath) {
    std::filesystem::path path = dir / "user.json";
    EXPECT_EQ(inputErrorOf([&] { readProfile(path); }),
              "cannot read '" + path.string() + "': No such file or directory");
    std::ofstream(path) << "{\"format\": \"x\"}";
    EXPECT_EQ(inputErrorOf([&] { readProfile(path); }),
              path.string() + ": format: 'x' is not 'fitted-avatars profile v1'");
}

TEST_F(ProfileFile, WritingIntoAMissingDirectoryThrows) {
    EXPECT_THROW(writeProfile(dir / "no" / "user.json", minimalProfile()), InputError);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace fa
