// `fitted-avatars session` beyond the first calibration (issue 7): a saved profile loaded
// instead of calibrating (--profile), one step redone (--redo), devices that drop out, and the
// simulated user following the session's prompts. Through the real executable.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "avatar_coupling.h"
#include "avatar_source.h"
#include "command_support.h"
#include "calibration_flow.h"
#include "profile_adjustment.h"
#include "profile_io.h"
#include "recording_io.h"
#include "simulation.h"
#include "test_support.h"
#include "text.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

// `environment`: VAR=value words put before the command (the simulated user's settings).
CommandResult run(const std::string& args, const std::string& environment = "") {
    static int counter = 0;
    const fs::path captures = fs::temp_directory_path() / ("fa_session_cli_" + std::to_string(getpid()));
    fs::create_directories(captures);
    const std::string saved = environment;
    // runFittedAvatars runs `FA_EXECUTABLE ARGS` through the shell; the variables go in front.
    std::vector<std::pair<std::string, std::string>> vars;
    for (size_t pos = 0; pos < saved.size();) {
        const size_t space = std::min(saved.find(' ', pos), saved.size());
        const std::string word = saved.substr(pos, space - pos);
        const size_t eq = word.find('=');
        if (eq != std::string::npos) vars.push_back({word.substr(0, eq), word.substr(eq + 1)});
        pos = space + 1;
    }
    ScopedEnv env;
    for (const auto& [k, v] : vars) env.set(k, v);
    return runFittedAvatars(args, captures, std::to_string(counter++));
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A profile as a whole calibration of the simulated user (seed 1, the standard body) saves it.
Profile calibratedProfile() {
    Profile p = calibrateRecording(simulate(SimScript::Calibration, SimulatedBody{}, 1).recording, {});
    coupleAvatar(p, resolveAvatarSkeleton(kDefaultAvatar), kDefaultAvatar, ScalingMethod::Fitted, WalkinMode::Measured);
    return p;
}

class SessionCli : public ScratchDirTest {};

TEST_F(SessionCli, ProfileSkipsCalibrationAndGoesToTheExercises) {
    const Profile saved = calibratedProfile();
    writeProfile(path("p.json"), saved);
    const std::string before = slurp(path("p.json"));
    const CommandResult r = run("session --headless --profile " + path("p.json") + " --out " + path("out"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("loaded " + path("p.json")), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("step 1, T-pose identification"), std::string::npos) << "calibrated again:\n" << r.out;
    EXPECT_EQ(r.out.find("step 2a"), std::string::npos) << r.out;
    // It prints what it loaded: the saved measurements, to the millimetre.
    EXPECT_NE(r.out.find(formatText("eye height        %.3f m; arms %.3f / %.3f m", saved.measurements.eyeHeight,
                                    saved.measurements.armLengthLeft, saved.measurements.armLengthRight)),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("step 3, skeleton adjustment of SA_male"), std::string::npos) << r.out;
    for (const char* png : {"step3_fitted_avatar.png", "exercise_arms.png", "exercise_legs.png"})
        EXPECT_TRUE(fs::exists(path(std::string("out/") + png))) << png;
    // The exercises were recorded with the profile's devices, and the profile is left as it was.
    const Recording rec = readRecording(path("out/recording.csv"));
    for (int part = 0; part < kBodyPartCount; ++part) {
        bool found = false;
        for (const RecordedDevice& d : rec.devices) found |= d.id == saved.roles[part];
        EXPECT_TRUE(found) << saved.roles[part];
    }
    EXPECT_GT(rec.frames.back().time, 38.0);  // arms (22 s) then legs (17 s)
    EXPECT_EQ(slurp(path("p.json")), before);
    EXPECT_FALSE(fs::exists(path("out/profile.json")));
}

TEST_F(SessionCli, AnOlderProfileWithoutTheOptionalFieldsStillLoads) {
    // profile-v1.md's required fields only: what a run from before leg swings, fits, the T-pose
    // record and the walk-in were written would have saved.
    nlohmann::json j = nlohmann::json::parse(formatProfile(calibratedProfile()));
    for (const char* key : {"hips", "fit", "walkin", "offsets", "tpose"}) {
        ASSERT_TRUE(j.contains(key)) << key;
        j.erase(key);
    }
    j["joints"].erase("left_hip");
    j["joints"].erase("right_hip");
    std::ofstream(path("old.json")) << j.dump(2);
    const CommandResult r = run("session --headless --profile " + path("old.json") + " --out " + path("out"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("hip joints        none (no leg swings)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("walk-in           none"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--redo 4"), std::string::npos) << r.out;
    // Without a walk-in there are no tracker offsets: the waiting avatar is drawn, the exercises not.
    EXPECT_TRUE(fs::exists(path("out/step3_fitted_avatar.png")));
    EXPECT_FALSE(fs::exists(path("out/exercise_arms.png")));
    EXPECT_FALSE(fs::exists(path("out/exercise_legs.png")));

    // Without the T-pose record the other joints cannot be carried to a new T-pose: redoing an
    // exercise is refused naming the field, and the file is left alone...
    const std::string before = slurp(path("old.json"));
    CommandResult redo = run("session --headless --profile " + path("old.json") + " --redo 2a --out " + path("r"));
    EXPECT_EQ(redo.status, 2);
    EXPECT_NE(redo.err.find("tpose: missing"), std::string::npos) << redo.err;
    EXPECT_EQ(slurp(path("old.json")), before);
    // ...but the walk-in alone is taken (the paper's way, from where the avatar stood).
    redo = run("session --headless --profile " + path("old.json") + " --redo 4 --out " + path("r"));
    ASSERT_EQ(redo.status, 0) << redo.err << redo.out;
    const Profile walked = readProfile(path("old.json"));
    ASSERT_TRUE(walked.walkin && walked.offsets);
    EXPECT_EQ(walked.measurements.armLengthLeft, j["measurements"]["arm_length_left"].get<double>());  // untouched
    EXPECT_NEAR(glm::length(walked.offsets->root.position), 0.1, 0.05);  // the waist tracker about 10 cm off the hips
}

TEST_F(SessionCli, ABadProfileIsExitTwoNamingTheField) {
    nlohmann::json j = nlohmann::json::parse(formatProfile(calibratedProfile()));
    j["measurements"]["arm_length_left"] = "long";
    std::ofstream(path("bad.json")) << j.dump(2);
    CommandResult r = run("session --headless --profile " + path("bad.json") + " --out " + path("out"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("measurements.arm_length_left"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(path("out")));
    r = run("session --headless --profile " + path("missing.json") + " --out " + path("out"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
    r = run("session --headless --redo 2a --out " + path("out"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--redo needs --profile"), std::string::npos) << r.err;
}


// A fine adjustment is the user's, not a measurement: redoing a step measures anew and makes the
// same change again (carryAdjustment), as `adjust --adjustments-of` would.
TEST_F(SessionCli, RedoingAStepMakesTheFineAdjustmentAgainOnTheNewMeasurement) {
    const Skeleton avatar = resolveAvatarSkeleton(kDefaultAvatar);
    Profile measured = calibrateRecording(simulate(SimScript::Calibration, SimulatedBody{}, 1).recording, {});
    coupleAvatar(measured, avatar, kDefaultAvatar, ScalingMethod::Fitted, WalkinMode::Measured);
    const AdjustmentChange change{.armLengthLeft = 0.02, .headCenter = Vec3(0, 0, -0.01)};
    writeProfile(path("p.json"), adjustProfile(measured, change, &avatar));
    CommandResult r = run("session --headless --profile " + path("p.json") + " --redo 4 --out " + path("redo"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("fine adjustment of " + path("p.json") +
                         " made again on the new measurements: arm_length_left +2.0 cm, head_center (+0.0, +0.0, -1.0) cm"),
              std::string::npos) << r.out;
    const Profile after = readProfile(path("p.json"));
    ASSERT_TRUE(after.adjustments && after.walkin && after.offsets);
    EXPECT_EQ(after.adjustments->change, change);
    // Counted from what this run measured: the measured record is the redo's walk-in, not the old one.
    const Profile remeasured = measuredProfile(after);
    ASSERT_TRUE(remeasured.walkin);
    EXPECT_EQ(remeasured.walkin->time, after.walkin->time);
    EXPECT_NEAR(after.measurements.armLengthLeft - remeasured.measurements.armLengthLeft, 0.02, 1e-12);
    EXPECT_FALSE(remeasured.adjustments);

    // A change the new measurement cannot take is dropped, saying so: a shoulder width of 8.5 cm
    // more, made when it measured 0.45 m (bound 9 cm), on the user's true width measured anew by
    // the arm circles (about 0.37 m: bound 7.4 cm).
    Profile broad = measured;
    broad.measurements.shoulderWidth = 0.45;
    writeProfile(path("w.json"), adjustProfile(broad, {.shoulderWidth = 0.085}, &avatar));
    r = run("session --headless --profile " + path("w.json") + " --redo 2a --out " + path("redo-w"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("warning: the fine adjustment of " + path("w.json") + " is not made again: adjustments.shoulder_width"),
              std::string::npos) << r.out;
    EXPECT_FALSE(readProfile(path("w.json")).adjustments);
}

TEST_F(SessionCli, TheSessionPrintsTheExerciseTimeAndRedoingAStepRewritesTheProfile) {
    CommandResult r = run("session --headless --out " + path("first"));
    ASSERT_EQ(r.status, 0) << r.err;
    const size_t at = r.out.find("exercise time: ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const double seconds = std::stod(r.out.substr(at + 15));
    EXPECT_GT(seconds, 10.0);
    EXPECT_LT(seconds, 60.0);  // the paper's figure
    const Profile before = readProfile(path("first/profile.json"));

    // The arms were circled badly last time: redo 2a alone.
    Profile bad = before;
    bad.measurements.armLengthLeft = 0.71;
    writeProfile(path("p.json"), bad);
    r = run("session --headless --profile " + path("p.json") + " --redo 2a --out " + path("redo"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("redoing step 2a, arm circles"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("step 2b, head rotations: neck"), std::string::npos) << "2b ran:\n" << r.out;
    EXPECT_EQ(r.out.find("step 2c, leg swings: left hip"), std::string::npos) << "2c ran:\n" << r.out;
    EXPECT_NE(r.out.find("step 4, walk-in offsets"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rewrote " + path("p.json")), std::string::npos) << r.out;
    const Profile after = readProfile(path("p.json"));
    EXPECT_NEAR(after.measurements.armLengthLeft, 0.58, 0.015);  // the simulated user's true arm
    EXPECT_EQ(after.measurements.eyesLength, before.measurements.eyesLength) << "2b's neck is kept, as is the T-pose";
    EXPECT_EQ(after.headCenter, before.headCenter);
    ASSERT_TRUE(after.offsets);
    EXPECT_TRUE(fs::exists(path("redo/step2a_arm_circles.png")));
    EXPECT_FALSE(fs::exists(path("redo/step2b_head_rotations.png")));
    for (const auto& entry : fs::directory_iterator(dir))  // rewritten atomically: no temporary left
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();

    r = run("session --headless --profile " + path("p.json") + " --redo 3 --out " + path("redo"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--redo '3' is not a step"), std::string::npos) << r.err;
}

TEST_F(SessionCli, APlausibilityWarningNamesTheCommandThatRedoesItsStep) {
    Profile p = calibratedProfile();
    p.measurements.armLengthLeft = 1.9;
    writeProfile(path("odd.json"), p);
    const CommandResult r = run("session --headless --profile " + path("odd.json") + " --out " + path("out"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("repeat step 2a, arm circles: fitted-avatars session --profile " + path("odd.json") + " --redo 2a"),
              std::string::npos)
        << r.out;
}

TEST_F(SessionCli, ADeviceDroppingOutPausesTheSessionAndTheProfileIsStillRight) {
    const CommandResult r = run("session --headless --out " + path("s"), "FITTED_AVATARS_SIM_DROPOUT=right_hand:4:2.5,head:15:1");
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_NE(r.out.find("session paused at"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the right controller ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the headset ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("session resumed at"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("pauses left out (2,"), std::string::npos) << r.out;
    const Profile p = readProfile(path("s/profile.json"));
    EXPECT_NEAR(p.measurements.armLengthRight, 0.58, 0.015);
    EXPECT_NEAR(p.measurements.eyeHeight, 1.62, 0.01);
    const CommandResult bad = run("session --headless --out " + path("t"), "FITTED_AVATARS_SIM_DROPOUT=elbow:4:2");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("FITTED_AVATARS_SIM_DROPOUT: 'elbow:4:2'"), std::string::npos) << bad.err;
}


TEST_F(SessionCli, TheStudyVerbRunsAParticipantAndRefusesBadArguments) {
    writeProfile(path("p.json"), calibratedProfile());
    CommandResult r = run("study --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("balanced Latin square"), std::string::npos) << r.out;
    r = run("study --profile " + path("p.json") + " --participant P01 --out " + path("s"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--gender"), std::string::npos) << r.err;
    r = run("study --profile " + path("p.json") + " --participant P,01 --gender male --out " + path("s"));
    EXPECT_EQ(r.status, 2);
    r = run("study --profile " + path("p.json") + " --participant P01 --gender male --index x --out " + path("s"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--index 'x'"), std::string::npos) << r.err;
    r = run("study --profile " + path("p.json") + " --participant P01 --gender male --out " + path("s"));
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream csv(slurp(path("s/study.csv")));
    int rows = 0;
    for (std::string line; std::getline(csv, line);) rows += line.rfind("P01,", 0) == 0;
    EXPECT_EQ(rows, 4);
    EXPECT_NE(r.out.find("1. SA_uniform"), std::string::npos) << r.out;  // row 0 of the square
}


// --desktop with no display at all says so and runs headless, pictures and all.
TEST_F(SessionCli, TheDesktopSessionRunsInAWindowOrFallsBackToHeadless) {
    // The window itself: tests/desktop_session_test.cpp, under xvfb-run.
    const CommandResult r = [&] {
        const ScopedEnv noDisplay("DISPLAY", std::nullopt);
        return run("session --desktop --out " + path("nodisplay"));
    }();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("running headless instead"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(path("nodisplay/profile.json")));
    EXPECT_TRUE(fs::exists(path("nodisplay/step1_tpose.png")));
    EXPECT_EQ(run("session --desktop --headless --out " + path("x")).status, 2);
    // The spring-bone switch takes on or off, nothing else (before anything runs).
    const CommandResult springs = run("session --headless --spring-bones maybe --out " + path("x"));
    EXPECT_EQ(springs.status, 2);
    EXPECT_NE(springs.err.find("--spring-bones 'maybe' is neither on nor off"), std::string::npos) << springs.err;
}

// --desktop --profile: the window itself is tests/desktop_profile_session_test.cpp (xvfb-run).
// With no display, and with a profile the window's exercises cannot drive the avatar with (no
// walk-in), it says why and runs the headless profile session; with --redo it is refused.
TEST_F(SessionCli, TheDesktopProfileSessionFallsBackToHeadlessOrIsRefused) {
    writeProfile(path("p.json"), calibratedProfile());
    CommandResult r = [&] {
        const ScopedEnv noDisplay("DISPLAY", std::nullopt);
        return run("session --desktop --profile " + path("p.json") + " --out " + path("nodisplay"));
    }();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("no display to open a window on; running the headless profile session instead"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("loaded " + path("p.json")), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(path("nodisplay/exercise_arms.png")));

    nlohmann::json j = nlohmann::json::parse(formatProfile(calibratedProfile()));
    j.erase("walkin");
    j.erase("offsets");
    std::ofstream(path("nowalkin.json")) << j.dump(2);
    r = run("session --desktop --profile " + path("nowalkin.json") + " --out " + path("nowalkin"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(path("nowalkin.json") + " cannot go to the exercises in a window: it has no walk-in, so no "
                         "tracker offsets to drive the avatar with (fitted-avatars session --profile " +
                         path("nowalkin.json") + " --redo 4 takes them); running the headless profile session instead"),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(fs::exists(path("nowalkin/step3_fitted_avatar.png")));
    EXPECT_FALSE(fs::exists(path("nowalkin/questionnaire.csv")));

    r = run("session --desktop --profile " + path("p.json") + " --redo 2a --out " + path("redo"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--desktop runs the session in a window: not with --headless or --redo"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("redo")));
}

}  // namespace
}  // namespace fa
