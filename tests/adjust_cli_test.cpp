// `fitted-avatars adjust`: the real executable on a saved profile (profile_adjustment.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "command_support.h"
#include "profile_io.h"
#include "simulation.h"

namespace fa {
namespace {

using testing_support::CommandResult;
using testing_support::ScratchDirTest;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A whole calibration of simulated user `seed`, as a session saves it.
Profile calibratedProfile(std::uint64_t seed) {
    Profile p = calibrateRecording(simulate(SimScript::Calibration, SimulatedBody{}, seed).recording, {});
    coupleAvatar(p, resolveAvatarSkeleton(kDefaultAvatar), kDefaultAvatar, ScalingMethod::Fitted, WalkinMode::Measured);
    return p;
}

class AdjustCli : public ScratchDirTest {
protected:
    CommandResult run(const std::string& args) { return testing_support::runFittedAvatars(args, dir, "adjust"); }
};

TEST_F(AdjustCli, HelpNamesEveryFlag) {
    const CommandResult r = run("adjust --help");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* flag : {"--arm-length-left", "--arm-length-right", "--leg-length", "--torso-length",
                             "--shoulder-width", "--head-center", "--reset", "--adjustments-of", "--out"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST_F(AdjustCli, AdjustsPrintsAndResetsByteForByte) {
    writeProfile(path("p.json"), calibratedProfile(1));
    const std::string measured = slurp(path("p.json"));
    CommandResult r = run("adjust " + path("p.json") + " --arm-length-left +0.01 --leg-length -0.02 --out " + path("q.json"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("arm_length_left"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("+1.0 cm"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("-2.0 cm"), std::string::npos) << r.out;
    EXPECT_EQ(slurp(path("p.json")), measured) << "--out given: the input stays";
    const Profile q = readProfile(path("q.json"));
    ASSERT_TRUE(q.adjustments);
    EXPECT_EQ(q.adjustments->change.armLengthLeft, 0.01);
    EXPECT_EQ(q.adjustments->change.legLength, -0.02);

    // In place, another flag keeps the first ones; then --reset gives the measured file back.
    r = run("adjust " + path("q.json") + " --head-center 0,0,-0.01");
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    const Profile q2 = readProfile(path("q.json"));
    EXPECT_EQ(q2.adjustments->change.armLengthLeft, 0.01);
    EXPECT_EQ(q2.adjustments->change.headCenter.z, -0.01);
    r = run("adjust " + path("q.json") + " --reset");
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_EQ(slurp(path("q.json")), measured);
}

TEST_F(AdjustCli, AdjustmentsOfAnotherProfileAreMadeToOneMeasuredAnew) {
    writeProfile(path("old.json"), calibratedProfile(1));
    ASSERT_EQ(run("adjust " + path("old.json") + " --torso-length 0.015 --shoulder-width -0.01").status, 0);
    const Profile fresh = calibratedProfile(2);
    writeProfile(path("new.json"), fresh);
    const CommandResult r = run("adjust " + path("new.json") + " --adjustments-of " + path("old.json"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    const Profile p = readProfile(path("new.json"));
    ASSERT_TRUE(p.adjustments);
    EXPECT_EQ(p.adjustments->change.torsoLength, 0.015);
    EXPECT_EQ(p.adjustments->change.shoulderWidth, -0.01);
    EXPECT_EQ(p.adjustments->measured.measurements.torsoLength, fresh.measurements.torsoLength);
}

TEST_F(AdjustCli, BadValuesExitTwoNamingTheFlagAndWriteNothing) {
    writeProfile(path("p.json"), calibratedProfile(1));
    const std::string measured = slurp(path("p.json"));
    struct Case {
        std::string args, expected;
    };
    const Case cases[] = {
        {"--leg-length 0.5", "--leg-length 0.5: +50.0 cm is beyond the bound of 10.0 cm"},
        {"--arm-length-right 1cm", "--arm-length-right '1cm' is not a number of metres"},
        {"--torso-length nan", "--torso-length 'nan' is not a number of metres"},
        {"--head-center 0,0", "--head-center '0,0' is not DX,DY,DZ in metres"},
        {"--head-center 0,0.08,0", "--head-center 0,0.08,0: +8.0 cm along y is beyond the bound of 5.0 cm"},
        {"--reset --adjustments-of " + path("p.json"), "--reset and --adjustments-of"},
    };
    for (const Case& c : cases) {
        const CommandResult r = run("adjust " + path("p.json") + " " + c.args);
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(slurp(path("p.json")), measured) << c.args;
    }
}

}  // namespace
}  // namespace fa
