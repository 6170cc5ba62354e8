// The guided session in a desktop window (ctest runs this under xvfb-run): the simulated user
// calibrated through the window's frame loop, with the validation layer on, saves the profile
// `calibrate` gives on the session's recording, then does the embodiment exercises (the touch
// prompts, the basketball game drawn in the scene); with no display the session runs headless
// and says so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "command_support.h"
#include "desktop_exercises_expect.h"
#include "profile_io.h"

namespace fa {
namespace {

using testing_support::runFittedAvatars;

class DesktopSession : public testing_support::ScratchDirTest {};

const char* kScripted = "FITTED_AVATARS_SIM_PACE=fast FITTED_AVATARS_DESKTOP_EXIT=calibrated "
                        "FITTED_AVATARS_WINDOW=480x270 FA_VULKAN_VALIDATION=1 ";

testing_support::CommandResult runWithEnv(const std::string& env, const std::string& args,
                                          const std::filesystem::path& dir, const std::string& tag) {
    return runFittedAvatars(args, dir, tag, env);
}

TEST_F(DesktopSession, WindowCalibratesToTheProfileOfItsRecording) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    const auto r = runWithEnv(kScripted, "session --desktop --out " + path("s"), dir, "desktop");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("in a desktop window"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("exercise time: "), std::string::npos) << r.out;  // the prompted user's
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    // No pictures in the window session: the window was what the user saw.
    EXPECT_FALSE(std::filesystem::exists(dir / "s" / "step1_tpose.png"));

    const auto c = runFittedAvatars("calibrate " + path("s/recording.csv") + " --out " + path("c.json"), dir, "calibrate");
    ASSERT_EQ(c.status, 0) << c.err;
    const Profile window = readProfile(dir / "s" / "profile.json");
    const Profile offline = readProfile(dir / "c.json");
    EXPECT_EQ(window.roles, offline.roles);
    EXPECT_NEAR(window.measurements.eyeHeight, offline.measurements.eyeHeight, 1e-9);
    EXPECT_NEAR(window.measurements.armLengthLeft, offline.measurements.armLengthLeft, 1e-9);
    EXPECT_NEAR(window.measurements.shoulderWidth, offline.measurements.shoulderWidth, 1e-9);
    EXPECT_NEAR(glm::distance(window.headCenter, offline.headCenter), 0.0, 1e-9);
    ASSERT_TRUE(window.walkin && offline.walkin);
    EXPECT_EQ(window.walkin->time, offline.walkin->time);
}

TEST_F(DesktopSession, SimulatedUserDoesTheExercisesInTheWindow) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    const auto r = runWithEnv("FITTED_AVATARS_SIM_PACE=fast FITTED_AVATARS_DESKTOP_EXIT=exercises "
                              "FITTED_AVATARS_WINDOW=480x270 FA_VULKAN_VALIDATION=1 ",
                              "session --desktop --out " + path("s"), dir, "exercises");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "s" / "profile.json"));
    // The window's frame loop drove the simulated user through each exercise, the touch prompts
    // and the balls judged on the avatar's joints (the default plan: 6 prompts, 5 balls).
    EXPECT_NE(r.out.find("the embodiment exercises: free movement"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    // The questionnaire's answers, scored, in the study's CSV: the header and this condition's row.
    testing_support::expectSimulatedUsersExercisesAndRow(r.out, dir / "s" / "questionnaire.csv");
}

TEST_F(DesktopSession, TheAvatarChosenIsFittedAndAStepIsRedoneInTheWindow) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    // Nobody touches the chooser: it starts by itself with the avatar given; once calibrated,
    // step 2a is redone (FITTED_AVATARS_DESKTOP_REDO clicks it) and the profile saved again.
    const auto r = runWithEnv(std::string(kScripted) + "FITTED_AVATARS_DESKTOP_REDO=2a ",
                              "session --desktop --avatar SA_female --out " + path("s"), dir, "redo");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("avatar: SA_female"), std::string::npos) << r.out;
    const size_t redo = r.out.find("redoing step 2a in the window");
    ASSERT_NE(redo, std::string::npos) << r.out;
    const size_t first = r.out.find("profile.json");
    EXPECT_LT(first, redo);                                                  // saved once...
    EXPECT_NE(r.out.find("profile.json", redo), std::string::npos) << r.out;  // ...and again after the redo
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const Profile p = readProfile(dir / "s" / "profile.json");
    ASSERT_TRUE(p.offsets);
    EXPECT_EQ(p.offsets->avatar, "SA_female");
    ASSERT_TRUE(p.walkin);

    const auto bad = runWithEnv("FITTED_AVATARS_DESKTOP_REDO=9 ", "session --desktop --out " + path("t"), dir, "badredo");
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.err.find("FITTED_AVATARS_DESKTOP_REDO"), std::string::npos) << bad.err;
}

TEST_F(DesktopSession, FineAdjustmentIsMadeLiveAndSavedInTheWindow) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    // Once calibrated, the sliders moved and Save pressed (FITTED_AVATARS_DESKTOP_ADJUST does
    // it as desktop_adjustment_test's mouse does): the profile saved again with the change. Then
    // the walk-in is redone (FITTED_AVATARS_DESKTOP_REDO), which makes the change again.
    const auto r = runWithEnv(std::string(kScripted) +
                                  "FITTED_AVATARS_DESKTOP_ADJUST=arm_length_left=0.02,head_center_z=-0.01 "
                                  "FITTED_AVATARS_DESKTOP_REDO=4 ",
                              "session --desktop --out " + path("s"), dir, "adjust");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const size_t saved = r.out.find("fine adjustment: saved to " + path("s/profile.json"));
    ASSERT_NE(saved, std::string::npos) << r.out;
    const size_t redo = r.out.find("redoing step 4 in the window", saved);
    ASSERT_NE(redo, std::string::npos) << r.out;
    EXPECT_NE(r.out.find("fine adjustment made again on the new measurements: arm_length_left +2.0 cm, head_center "
                         "(+0.0, +0.0, -1.0) cm", redo), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("fine adjustment: saved to " + path("s/profile.json"), redo), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const Profile p = readProfile(dir / "s" / "profile.json");
    ASSERT_TRUE(p.adjustments);
    EXPECT_EQ(p.adjustments->change.armLengthLeft, 0.02);
    EXPECT_EQ(p.adjustments->change.headCenter.z, -0.01);
    EXPECT_NEAR(p.measurements.armLengthLeft - p.adjustments->measured.measurements.armLengthLeft, 0.02, 1e-12);
    ASSERT_TRUE(p.offsets);
    EXPECT_EQ(p.offsets->avatar, "SA_male");
}

TEST_F(DesktopSession, BadScriptedAdjustmentIsNamed) {
    const auto r = runWithEnv("FITTED_AVATARS_DESKTOP_ADJUST=neck_length=0.01 ", "session --desktop --out " + path("s"),
                              dir, "bad-adjust");
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("FITTED_AVATARS_DESKTOP_ADJUST: 'neck_length=0.01': 'neck_length' is not a length"),
              std::string::npos) << r.err;
}

TEST_F(DesktopSession, BadWindowSizeIsNamed) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    const auto r = runWithEnv("FITTED_AVATARS_WINDOW=big ", "session --desktop --out " + path("s"), dir, "size");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("FITTED_AVATARS_WINDOW"), std::string::npos) << r.err;
}

TEST_F(DesktopSession, NoDisplayFallsBackToHeadless) {
    const auto r = runWithEnv("env -u DISPLAY -u WAYLAND_DISPLAY ", "session --desktop --out " + path("s"), dir, "nodisplay");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("running headless instead"), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "s" / "profile.json"));
    EXPECT_TRUE(std::filesystem::exists(dir / "s" / "step4_walkin_top.png"));
}

}  // namespace
}  // namespace fa
