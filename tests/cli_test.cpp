// The command line as a user meets it: exit statuses, one-line errors, files written whole.
#include <gtest/gtest.h>


#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "command_support.h"
#include "profile_io.h"

namespace fa {
namespace {

namespace fs = std::filesystem;

using namespace testing_support;

// Each command's output goes to a folder of the process's own, numbered in order.
CommandResult run(const std::string& args) {
    static int counter = 0;
    const fs::path captures = fs::temp_directory_path() / ("fa_cli_" + std::to_string(getpid()));
    fs::create_directories(captures);
    return runFittedAvatars(args, captures, std::to_string(counter++));
}

class Cli : public ScratchDirTest {
protected:
    // Simulated user 3 calibrated (p.json) and then swinging its legs (legs.csv).
    void calibratedLegs() {
        ASSERT_EQ(run("simulate calibration --seed 3 --out " + path("cal.csv")).status, 0);
        ASSERT_EQ(run("calibrate " + path("cal.csv") + " --out " + path("p.json")).status, 0);
        ASSERT_EQ(run("simulate legs --seed 3 --out " + path("legs.csv")).status, 0);
    }
};

TEST_F(Cli, SimulateThenCalibrate) {
    CommandResult s = run("simulate calibration --seed 3 --out " + path("rec.csv") + " --truth " + path("truth.csv"));
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_TRUE(fs::exists(path("truth.csv")));
    CommandResult c = run("calibrate " + path("rec.csv") + " --out " + path("p.json"));
    ASSERT_EQ(c.status, 0) << c.err;
    for (const char* step : {"step 1, T-pose identification", "step 2a, arm circles", "step 2b, head rotations",
                             "step 2c, leg swings", "step 4, walk-in"})
        EXPECT_NE(c.out.find(step), std::string::npos) << step;
    const Profile p = readProfile(path("p.json"));
    EXPECT_GT(p.measurements.eyeHeight, 1.5);
}

TEST_F(Cli, MalformedRecordingIsExitTwoWithTheLine) {
    ASSERT_EQ(run("simulate arms --out " + path("rec.csv")).status, 0);
    // Break the kind on line 6 (the first rows start after 4 metadata/header lines).
    std::ifstream in(path("rec.csv"));
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    size_t line = 0, pos = 0;
    while (line < 5) pos = s.find('\n', pos) + 1, ++line;
    const size_t comma1 = s.find(',', pos), comma2 = s.find(',', comma1 + 1), comma3 = s.find(',', comma2 + 1);
    s.replace(comma2 + 1, comma3 - comma2 - 1, "trackr");
    std::ofstream(path("bad.csv")) << s;
    std::ofstream(path("p.json")) << "keep";
    CommandResult c = run("calibrate " + path("bad.csv") + " --out " + path("p.json"));
    EXPECT_EQ(c.status, 2);
    EXPECT_NE(c.err.find("line 6"), std::string::npos) << c.err;
    EXPECT_NE(c.err.find("trackr"), std::string::npos) << c.err;
    EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
    std::ifstream kept(path("p.json"));
    std::string content;
    kept >> content;
    EXPECT_EQ(content, "keep");  // nothing written over
}

TEST_F(Cli, BadArgumentsAreExitTwo) {
    EXPECT_EQ(run("simulate calibration").status, 2);                       // no --out
    EXPECT_EQ(run("simulate dance --out " + path("x.csv")).status, 2);      // unknown script
    EXPECT_EQ(run("simulate arms --seed -3 --out " + path("x.csv")).status, 2);
    EXPECT_EQ(run("calibrate --frobnicate").status, 2);
    EXPECT_EQ(run("no-such-verb").status, 2);
    EXPECT_EQ(run("calibrate " + path("missing.csv") + " --out " + path("p.json")).status, 2);
    EXPECT_FALSE(fs::exists(path("x.csv")));
    EXPECT_FALSE(fs::exists(path("p.json")));
}

TEST_F(Cli, WritingIntoAMissingFolderIsExitTwoAndLeavesNothing) {
    const CommandResult r = run("simulate arms --out " + path("nowhere/rec.csv"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("nowhere")));
}

TEST_F(Cli, EveryVerbHasHelp) {
    for (const char* verb : {"", "session", "simulate", "calibrate", "animate", "make-avatar", "study"}) {
        const CommandResult r = run(std::string(verb) + " --help");
        EXPECT_EQ(r.status, 0) << verb;
        EXPECT_NE(r.out.find("usage:"), std::string::npos) << verb;
    }
}

TEST_F(Cli, MainJobRunsHeadlessWithTheSimulatedUser) {
    const CommandResult r = run("session --headless --out " + path("session"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("measured body"), std::string::npos);
    EXPECT_TRUE(fs::exists(path("session/recording.csv")));
    EXPECT_TRUE(fs::exists(path("session/profile.json")));
    // A picture of each step (what each shows: tests/session_pictures_test.cpp).
    for (const char* png : {"step1_tpose.png", "step2a_arm_circles.png", "step2b_head_rotations.png",
                            "step2c_leg_swings.png", "step3_fitted_avatar.png", "step4_walkin_mirror.png",
                            "step4_walkin_top.png"})
        EXPECT_TRUE(fs::exists(path(std::string("session/") + png))) << png;
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

TEST_F(Cli, ShippedBodyFilesSimulateAndCalibrate) {
    for (const char* body : {"standard", "child"}) {
        const std::string file = std::string(FA_SOURCE_DIR) + "/assets/bodies/" + body + ".json";
        ASSERT_EQ(run("simulate calibration --body " + file + " --out " + path("rec.csv")).status, 0) << body;
        const CommandResult c = run("calibrate " + path("rec.csv") + " --out " + path("p.json"));
        ASSERT_EQ(c.status, 0) << body << ": " << c.err;
        const Profile p = readProfile(path("p.json"));
        EXPECT_NEAR(p.measurements.eyeHeight, std::string(body) == "child" ? 1.12 : 1.62, 0.01) << body;
    }
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// Goal of issue 2: any malformed recording ends with exit status 2 and one line naming the
// line and the fault. One break of each kind, through the real command.
TEST_F(Cli, EveryKindOfMalformedRecordingIsOneLineAndExitTwo) {
    const std::string header = "# fitted-avatars recording v1\ntime,device,kind,px,py,pz,qx,qy,qz,qw,trigger\n";
    const std::string row = "0,h,hmd,0,1.6,0,0,0,0,1,0\n";
    const std::pair<const char*, std::string> cases[] = {
        {"line 1", "# fitted-avatars recording v2\n"},
        {"line 2", "# fitted-avatars recording v1\ntime,device\n"},
        {"line 3", header + "0,h,hmd,0,1.6\n"},
        {"line 3", header + "0,h,hmd,nan,1.6,0,0,0,0,1,0\n"},
        {"line 3", header + "0,h,hmd,0,1.6,0,0,0,0,2,0\n"},
        {"line 3", header + "0,h,trackr,0,1.6,0,0,0,0,1,0\n"},
        {"line 3", header + "0,h,hmd,0,1.6,0,0,0,0,1,1\n"},
        {"line 4", header + "1," + row.substr(2) + row},
        {"line 4", header + row + row},
        {"line 4", header + row + "# event: -1 skip 2b\n"},
        {"line 3", header + row},  // one device where six are needed
    };
    for (const auto& [where, text] : cases) {
        std::ofstream(path("bad.csv"), std::ios::trunc) << text;
        const CommandResult r = run("calibrate " + path("bad.csv") + " --out " + path("p.json"));
        EXPECT_EQ(r.status, 2) << text;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(path("bad.csv") + ": " + where + ":"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(path("p.json")));
    }
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

TEST_F(Cli, CalibrateRunsStepsThreeAndFourWithAnAvatar) {
    ASSERT_EQ(run("simulate calibration --seed 2 --out " + path("rec.csv")).status, 0);
    const CommandResult c = run("calibrate " + path("rec.csv") + " --out " + path("p.json"));
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_NE(c.out.find("step 3, skeleton adjustment of SA_male (fitted)"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("left arm"), std::string::npos);
    EXPECT_NE(c.out.find("step 4, walk-in offsets (measured)"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("the avatar as the user stood: feet turned out"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("step 2, shoulders about the neck"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("step 2c, hips at one height and either side of the head"), std::string::npos) << c.out;
    const Profile p = readProfile(path("p.json"));
    ASSERT_TRUE(p.offsets.has_value());
    EXPECT_EQ(p.offsets->avatar, "SA_male");
    EXPECT_EQ(p.offsets->method, "fitted");
    ASSERT_TRUE(p.walkin && p.walkin->standingOff);
    EXPECT_LT(*p.walkin->standingOff, 0.03);

    const CommandResult paper = run("calibrate " + path("rec.csv") + " --avatar W_SA_female --walkin paper --out " + path("q.json"));
    ASSERT_EQ(paper.status, 0) << paper.err;
    EXPECT_NE(paper.out.find("step 4, walk-in offsets (paper)"), std::string::npos);
    EXPECT_EQ(readProfile(path("q.json")).offsets->avatar, "W_SA_female");
}

TEST_F(Cli, UnknownAvatarIsExitTwoNamingIt) {
    ASSERT_EQ(run("simulate calibration --seed 2 --out " + path("rec.csv")).status, 0);
    const CommandResult c = run("calibrate " + path("rec.csv") + " --avatar XL_male --out " + path("p.json"));
    EXPECT_EQ(c.status, 2);
    EXPECT_NE(c.err.find("XL_male"), std::string::npos) << c.err;
    EXPECT_FALSE(fs::exists(path("p.json")));
    EXPECT_EQ(run("calibrate " + path("rec.csv") + " --walkin sideways --out " + path("p.json")).status, 2);
}

TEST_F(Cli, CalibrateWithAThirdPartyVrm) {
    const std::string vrm = std::string(FA_SHARED_DIR) + "/avatars/cryptovoxels.vrm";
    if (!fs::exists(vrm)) GTEST_SKIP() << vrm << " is absent";
    ASSERT_EQ(run("simulate calibration --seed 4 --out " + path("rec.csv")).status, 0);
    const CommandResult c = run("calibrate " + path("rec.csv") + " --avatar " + vrm + " --out " + path("p.json"));
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_NE(c.out.find("step 3, skeleton adjustment of"), std::string::npos);
    EXPECT_TRUE(readProfile(path("p.json")).offsets.has_value());
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

TEST_F(Cli, AnimateWritesEveryJointAtEverySample) {
    ASSERT_NO_FATAL_FAILURE(calibratedLegs());
    const CommandResult a = run("animate " + path("legs.csv") + " --profile " + path("p.json") + " --out " + path("j.csv"));
    ASSERT_EQ(a.status, 0) << a.err;
    std::ifstream in(path("j.csv"));
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, "time,joint,x,y,z");
    std::set<std::string> joints;
    size_t rows = 0;
    while (std::getline(in, line)) {
        ++rows;
        const size_t a1 = line.find(','), a2 = line.find(',', a1 + 1);
        joints.insert(line.substr(a1 + 1, a2 - a1 - 1));
        EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    }
    for (const char* j : {"hips", "spine", "chest", "neck", "head", "leftUpperArm", "leftLowerArm", "leftHand",
                          "rightUpperLeg", "rightLowerLeg", "rightFoot", "leftToes", "upperChest"})
        EXPECT_TRUE(joints.count(j)) << j;
    EXPECT_EQ(rows % joints.size(), 0u);
    EXPECT_EQ(run("animate " + path("legs.csv") + " --profile " + path("p.json") + " --method sideways --out " + path("k.csv")).status, 2);
    // A profile of another user's devices.
    ASSERT_EQ(run("simulate legs --seed 4 --out " + path("other.csv")).status, 0);
    const CommandResult wrong = run("animate " + path("other.csv") + " --profile " + path("p.json") + " --out " + path("k.csv"));
    EXPECT_EQ(wrong.status, 2);
    EXPECT_NE(wrong.err.find("roles."), std::string::npos) << wrong.err;
    EXPECT_FALSE(fs::exists(path("k.csv")));
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// animate --bvh (app/README.md): the T-pose as frame 0, then a frame every 1/90 s from the
// first sample, each holding the last sample at or before its time: the root's channels are
// that sample's hips (SA_male's root joint is its hips).
TEST_F(Cli, AnimateBvhHoldsTheJointsCsvSamplesAtNinetyHertz) {
    ASSERT_NO_FATAL_FAILURE(calibratedLegs());
    const CommandResult a = run("animate " + path("legs.csv") + " --profile " + path("p.json") + " --out " +
                                path("j.csv") + " --bvh " + path("m.bvh"));
    ASSERT_EQ(a.status, 0) << a.err;
    std::map<double, Vec3> hips;
    std::ifstream csv(path("j.csv"));
    std::string line;
    std::getline(csv, line);
    while (std::getline(csv, line)) {
        std::istringstream fields(line);
        std::string time, joint, x, y, z;
        std::getline(fields, time, ',') && std::getline(fields, joint, ',') && std::getline(fields, x, ',') &&
            std::getline(fields, y, ',') && std::getline(fields, z, ',');
        if (joint == "hips") hips[std::stod(time)] = Vec3(std::stod(x), std::stod(y), std::stod(z));
    }
    ASSERT_GT(hips.size(), 100u);
    std::ifstream bvh(path("m.bvh"));
    std::getline(bvh, line);
    EXPECT_EQ(line, "HIERARCHY");
    std::getline(bvh, line);
    EXPECT_EQ(line, "ROOT hips");
    while (std::getline(bvh, line) && line != "MOTION") {}
    size_t frames = 0;
    double frameTime = 0;
    std::getline(bvh, line);
    std::sscanf(line.c_str(), "Frames: %zu", &frames);
    std::getline(bvh, line);
    std::sscanf(line.c_str(), "Frame Time: %lf", &frameTime);
    EXPECT_NEAR(frameTime, 1.0 / 90, 1e-9);
    const double t0 = hips.begin()->first, last = hips.rbegin()->first;
    EXPECT_EQ(frames, static_cast<size_t>(std::floor((last - t0) * 90 + 1e-6)) + 2);
    for (size_t f = 0; f < frames && std::getline(bvh, line); ++f) {
        Vec3 root;
        ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf", &root.x, &root.y, &root.z), 3) << f;
        if (f == 0) {
            EXPECT_NEAR(root.x, 0, 1e-9);  // the T-pose, on the model's origin
            EXPECT_NEAR(root.z, 0, 1e-9);
            continue;
        }
        const double t = t0 + (f - 1) / 90.0;
        const auto held = std::prev(hips.upper_bound(t + 1e-6));
        EXPECT_LT(glm::length(root - held->second), 2e-6) << "frame " << f << " at " << t << " s";
    }
    EXPECT_FALSE(std::getline(bvh, line) && !line.empty()) << "more frames than announced";
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// animate --vmc's bad values (app/README.md, "`--vmc`"): usage errors naming the value, found
// before any file is read, and nothing written.
TEST_F(Cli, AnimateVmcBadTargetOrRateIsExitTwoNamingIt) {
    const std::string base = "animate " + path("none.csv") + " --profile " + path("none.json") + " --out " + path("j.csv");
    for (const char* bad : {"127.0.0.1", "127.0.0.1:70000", "localhost:", ":39539"}) {
        const CommandResult c = run(base + " --vmc '" + bad + "'");
        EXPECT_EQ(c.status, 2) << bad;
        EXPECT_NE(c.err.find(std::string("--vmc '") + bad + "'"), std::string::npos) << c.err;
    }
    const CommandResult rate = run(base + " --vmc default --vmc-rate fast");
    EXPECT_EQ(rate.status, 2);
    EXPECT_NE(rate.err.find("--vmc-rate 'fast'"), std::string::npos) << rate.err;
    const CommandResult alone = run(base + " --vmc-unbundled");
    EXPECT_EQ(alone.status, 2);
    EXPECT_NE(alone.err.find("only with --vmc"), std::string::npos) << alone.err;
    EXPECT_FALSE(fs::exists(path("j.csv")));
}

}  // namespace
}  // namespace fa
