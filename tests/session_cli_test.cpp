// `fitted-avatars session` beyond the first calibration (issue 7): a saved profile loaded
// instead of calibrating (--profile), one step redone (--redo), devices that drop out, and the
// simulated user following the session's prompts. Through the real executable.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "avatar_coupling.h"
#include "avatar_source.h"
#include "command_support.h"
#include "profile_io.h"
#include "recording_io.h"
#include "simulation.h"
#include "text.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

CommandResult run(const std::string& args) {
    static int counter = 0;
    const fs::path captures = fs::temp_directory_path() / ("fa_session_cli_" + std::to_string(getpid()));
    fs::create_directories(captures);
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

}  // namespace
}  // namespace fa
