// `session --desktop --profile P.json` (ctest runs this under xvfb-run): a user who calibrated
// before goes straight to the exercises in the window, with the validation layer on. The
// profile is printed as the headless profile session prints it, the avatar chosen is fitted
// from it, the simulated user wearing its devices does the exercises and the questionnaire
// (questionnaire.csv), and the fine adjustment's Save rewrites P.json; a profile adjusted
// before starts the sliders from its adjustment. The refusals and the headless fallbacks (no
// display, no walk-in) are session_cli_test's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "command_support.h"
#include "desktop_exercises_expect.h"
#include "profile_io.h"

namespace fa {
namespace {

using testing_support::runFittedAvatars;

class DesktopProfileSession : public testing_support::ScratchDirTest {
protected:
    // A calibration of the simulated user the window's user is (seed 1, the standard body),
    // made by `calibrate` on its recording, coupled to SA_male: P.json in each test's directory.
    void SetUp() override {
        ScratchDirTest::SetUp();
        ASSERT_EQ(runFittedAvatars("simulate calibration --seed 1 --out " + path("rec.csv"), dir, "simulate").status, 0);
        ASSERT_EQ(runFittedAvatars("calibrate " + path("rec.csv") + " --out " + path("p.json"), dir, "calibrate").status, 0);
    }
};

const char* kScripted = "FITTED_AVATARS_SIM_PACE=fast FITTED_AVATARS_WINDOW=480x270 FA_VULKAN_VALIDATION=1 ";

TEST_F(DesktopProfileSession, TheProfileGoesStraightToTheExercisesAndSaveRewritesIt) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    const auto r = runFittedAvatars("session --desktop --profile " + path("p.json") + " --out " + path("s"), dir, "window",
                                    std::string(kScripted) + "FITTED_AVATARS_DESKTOP_EXIT=exercises "
                                                             "FITTED_AVATARS_DESKTOP_ADJUST=arm_length_left=0.02 ");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    // Printed as the headless profile session prints it; nothing calibrated.
    EXPECT_NE(r.out.find("loaded " + path("p.json") + ", skipping calibration"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  roles             head "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the exercises in a desktop window"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("step 3, skeleton adjustment of SA_male (fitted)"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("step 1, T-pose"), std::string::npos) << "calibrated again:\n" << r.out;
    EXPECT_EQ(r.out.find("step 2a"), std::string::npos) << r.out;
    // The simulated user in the profile's devices met every prompt on the avatar fitted from it.
    testing_support::expectSimulatedUsersExercisesAndRow(r.out, dir / "s" / "questionnaire.csv");
    // Save rewrote the profile loaded, not one in DIR.
    EXPECT_NE(r.out.find("fine adjustment: saved to " + path("p.json")), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "s" / "profile.json"));
    const Profile loaded = readProfile(path("p.json"));
    ASSERT_TRUE(loaded.adjustments);
    EXPECT_EQ(loaded.adjustments->change.armLengthLeft, 0.02);
    EXPECT_NEAR(loaded.measurements.armLengthLeft - loaded.adjustments->measured.measurements.armLengthLeft, 0.02, 1e-12);
    ASSERT_TRUE(loaded.offsets);
    EXPECT_EQ(loaded.offsets->avatar, "SA_male");
}

TEST_F(DesktopProfileSession, AnAdjustedProfileStartsTheSlidersFromItsAdjustment) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    ASSERT_EQ(runFittedAvatars("adjust " + path("p.json") + " --arm-length-left 0.02", dir, "adjust").status, 0);
    // No --desktop: where there is a display the profile session runs in the window. Another
    // avatar chosen than the one the profile's offsets name; once the exercises begin another
    // slider is moved and Save pressed, and the window closes.
    const auto r = runFittedAvatars("session --profile " + path("p.json") + " --avatar SA_female --out " + path("s"), dir,
                                    "start", std::string(kScripted) + "FITTED_AVATARS_DESKTOP_EXIT=calibrated "
                                                                      "FITTED_AVATARS_DESKTOP_ADJUST=leg_length=0.01 ");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("the exercises in a desktop window"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("avatar: SA_female"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("step 3, skeleton adjustment of SA_female (fitted)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("fine adjustment: the sliders start from " + path("p.json") + "'s (arm_length_left +2.0 cm)"),
              std::string::npos) << r.out;
    // The slider not moved stays where the profile had it; the offsets are taken again for the
    // avatar the profile names, as `adjust` takes them.
    const Profile p = readProfile(path("p.json"));
    ASSERT_TRUE(p.adjustments && p.offsets);
    EXPECT_EQ(p.adjustments->change.armLengthLeft, 0.02);
    EXPECT_EQ(p.adjustments->change.legLength, 0.01);
    EXPECT_EQ(p.offsets->avatar, "SA_male");
}

}  // namespace
}  // namespace fa
