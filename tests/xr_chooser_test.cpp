// The avatar chooser in the headset (app/xr_chooser.h, issue 7): its dwell rule and layout on
// their own, then `session --xr` without --avatar on the simulator runtime, whose simulated
// user points at a preset before its T-pose (FITTED_AVATARS_SIM_CHOOSE): the session calibrates
// that avatar, files the questionnaire under it, and its recording still calibrates to the
// same profile (the chooser never took the trigger). Drawn, the avatar is swapped in the
// renderer mid-session with the Vulkan validation layer on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "command_support.h"
#include "panel_layout.h"
#include "profile_io.h"
#include "recording_io.h"
#include "xr_chooser.h"
#include "xr_panel_pointer.h"
#include "xr_test_support.h"

namespace fa {
namespace {

using namespace testing_support;

int entryOf(const std::string& preset) {
    const auto& e = HeadsetAvatarChooser::entries();
    return int(std::find(e.begin(), e.end(), preset) - e.begin());
}

// `seconds` of pointing at `entry` (-1: at nothing) in 90 Hz frames.
void pointFor(HeadsetAvatarChooser& c, int entry, double seconds) {
    const std::optional<glm::dvec2> at =
        entry < 0 ? std::nullopt : std::optional<glm::dvec2>(chooserEntry(entry).centre());
    for (int f = 0; f < int(seconds * 90 + 0.5); ++f) c.point(at, 1.0 / 90);
}

TEST(HeadsetChooser, EntriesLieOnThePanelApart) {
    for (int a = 0; a < kChooserEntryCount; ++a) {
        const PanelRect r = chooserEntry(a);
        EXPECT_GE(r.x, 0);
        EXPECT_LE(r.x + r.width, kPanelPixelsWide);
        EXPECT_GE(r.y, kChooserHeaderPixels);
        EXPECT_LE(r.y + r.height, kPanelPixelsHigh);
        for (int b = 0; b < a; ++b) {
            const PanelRect q = chooserEntry(b);
            EXPECT_FALSE(r.x < q.x + q.width && q.x < r.x + r.width && r.y < q.y + q.height && q.y < r.y + r.height)
                << a << " overlaps " << b;
        }
    }
    EXPECT_THROW(chooserEntry(kChooserEntryCount), std::out_of_range);
    EXPECT_EQ(HeadsetAvatarChooser::entries().size(), size_t(kChooserEntryCount));
}

TEST(HeadsetChooser, AnEntryHeldForTheDwellIsBuiltAndTaken) {
    HeadsetAvatarChooser c("SA_male", false);
    const int wanted = entryOf("W_SA_female");
    pointFor(c, wanted, 0.8 * kChooserDwellSeconds);
    EXPECT_EQ(c.building(), "");
    EXPECT_EQ(c.hovered(), wanted);
    EXPECT_NEAR(c.dwellFraction(), 0.8, 0.03);
    pointFor(c, wanted, 0.3 * kChooserDwellSeconds);
    EXPECT_EQ(c.building(), "W_SA_female");
    c.waitForBuild();
    ASSERT_TRUE(c.finishBuild());
    EXPECT_EQ(c.name(), "W_SA_female");
    const Avatar a = c.takeAvatar();
    EXPECT_GT(a.skeleton.joints.size(), 20u);
    EXPECT_TRUE(a.primitives.empty());  // headless: the skeleton alone
    // Held on, it does not build again.
    pointFor(c, wanted, 2 * kChooserDwellSeconds);
    EXPECT_EQ(c.building(), "");
    EXPECT_FALSE(c.finishBuild());
}

TEST(HeadsetChooser, MovingOnBeforeTheDwellChoosesNothing) {
    HeadsetAvatarChooser c("SA_male", false);
    for (int round = 0; round < 3; ++round) {
        pointFor(c, entryOf("N_SA_male"), 0.6 * kChooserDwellSeconds);
        pointFor(c, -1, 0.1);
        pointFor(c, entryOf("L_LA_male"), 0.6 * kChooserDwellSeconds);
    }
    EXPECT_EQ(c.building(), "");
    // The avatar in use, held: nothing to build.
    pointFor(c, entryOf("SA_male"), 2 * kChooserDwellSeconds);
    EXPECT_EQ(c.building(), "");
    EXPECT_EQ(c.name(), "SA_male");
}

TEST(HeadsetChooser, ClosedItChoosesNothing) {
    HeadsetAvatarChooser c("SA_male", false);
    c.close();
    pointFor(c, entryOf("S_LA_female"), 3 * kChooserDwellSeconds);
    EXPECT_EQ(c.building(), "");
    EXPECT_FALSE(c.open());
}

TEST(HeadsetChooser, HoverNeverPressesAndDrawsOnlyRaysThatMeetThePanel) {
    const Pose facing{Vec3(0, 1.6, 0), Quat(1, 0, 0, 0)};
    const PanelPlacement panel = panelBesideMirror(facing);
    const Vec3 hand(0.1, 1.2, -0.3);
    const Pose kAim{Vec3(0.0), Quat(1, 0, 0, 0)};
    const Pose atEntry = gripAimingAt(hand, panelPoint(panel, chooserEntry(3).centre()), kAim);
    const Pose away{Vec3(-0.2, 1.0, -0.2), glm::angleAxis(3.0, Vec3(0, 1, 0))};  // turned round
    PanelPointer pointer;
    for (bool trigger : {false, true, true, false}) {
        const PanelPointing p = pointer.hover(panel, {ControllerAim{true, away, trigger}, ControllerAim{true, atEntry, trigger}});
        EXPECT_FALSE(p.mouseDown);
        ASSERT_TRUE(p.mouse);
        EXPECT_TRUE(chooserEntry(3).contains(*p.mouse));
        EXPECT_EQ(p.rays.size(), 1u);  // the right's; the left misses
    }
}

// --- The session: the simulated user chooses before its T-pose. ---------------------------

class XrChooser : public ScratchDirTest {
protected:
    ScopedEnv env;  // this test's settings of the simulator runtime, undone after it
};

TEST_F(XrChooser, TheUserChoosesInTheHeadsetAndCalibratesThatAvatar) {
    useSimulatorRuntime(dir / "validation.txt");
    env.set("FITTED_AVATARS_SIM_CHOOSE", "L_LA_female");
    env.set("FITTED_AVATARS_SIM_EXERCISES", "play");
    const CommandResult r = runFittedAvatars("session --xr --headless --out " + path("live"), dir, "chosen");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    expectNoXrValidationMessages(dir / "validation.txt", r.out, r.err);
    EXPECT_NE(r.out.find("avatar chooser: SA_male for now"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("avatar chooser: L_LA_female chosen"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("avatar chooser closed: step 1 began with L_LA_female"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("step 3, skeleton adjustment of L_LA_female"), std::string::npos) << r.out;
    // The questionnaire is filed under the avatar the user wore.
    std::ifstream csv(path("live/questionnaire.csv"));
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_NE(row.find(",L_LA_female,"), std::string::npos) << row;
    // The chooser took no trigger: `calibrate` on the session's recording gives its profile.
    const CommandResult c = runFittedAvatars(
        "calibrate " + path("live/recording.csv") + " --avatar L_LA_female --out " + path("again.json"), dir, "again");
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_EQ(readWholeFile(path("again.json")), readWholeFile(path("live/profile.json")));
}

TEST_F(XrChooser, WithAvatarGivenThereIsNoChooser) {
    useSimulatorRuntime(dir / "validation.txt");
    env.set("FITTED_AVATARS_SIM_CHOOSE", "L_LA_female");  // it points at nothing the session shows
    const CommandResult r =
        runFittedAvatars("session --xr --headless --avatar W_SA_male --out " + path("live"), dir, "given");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.out.find("avatar chooser"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("step 3, skeleton adjustment of W_SA_male"), std::string::npos) << r.out;
}

TEST_F(XrChooser, SimulatorRefusesANameThatIsNoPreset) {
    useSimulatorRuntime(dir / "validation.txt");
    env.set("FITTED_AVATARS_SIM_CHOOSE", "Gandalf");
    const CommandResult r = runFittedAvatars("session --xr --headless --out " + path("live"), dir, "bad");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("FITTED_AVATARS_SIM_CHOOSE: 'Gandalf' is not a preset (SA_male, "), std::string::npos) << r.err;
}

// Drawn: the chooser's avatar replaces the first in the renderer while frames are in flight,
// and the validation layer says nothing. Only the chooser and the T-pose: the recording ends
// 12 s in (the session then fails, having not calibrated). In real time, as a person's session
// runs, so that the avatar's build on its own thread ends within the playback however fast the
// frames are drawn; "chosen" is said only once it has. The preset comes from the build's .glb
// (well under a second, a second or two under AddressSanitizer on a loaded machine); the 20 s
// this took when the preset was meshed anew (1.5 s, 6 s under ASan) left a slot of CI's idle.
TEST_F(XrChooser, DrawnTheChosenAvatarIsSwappedInWithValidationOn) {
    ASSERT_EQ(runFittedAvatars("simulate calibration --seed 4 --out " + path("rec.csv"), dir, "simulate").status, 0);
    Recording rec = readRecording(path("rec.csv"));
    rec.frames.resize(12 * 90);
    rec.events.clear();
    writeRecording(path("short.csv"), rec);
    useSimulatorRuntime(dir / "validation.txt", path("short.csv"), "realtime");
    env.set("FITTED_AVATARS_SIM_CHOOSE", "S_LA_male");
    env.set("FITTED_AVATARS_SIM_VIEW", "64x48");
    env.set("FA_VULKAN_VALIDATION", "1");
    // Every frame drawn, whatever the stage asks (tests/run.sh's sanitizer stage draws one in
    // three): in real time on a loaded machine a throttled panel's frames come over 0.1 s apart,
    // the most one frame adds to a dwell, and the dwell would fall short of the pointing.
    env.set("FITTED_AVATARS_SIM_RENDER_EVERY", "1");
    const CommandResult r = runFittedAvatars("session --xr --no-spectator --out " + path("live"), dir, "drawn");
    EXPECT_EQ(r.status, 1) << "the recording ends mid-calibration: " << r.err;
    expectNoXrValidationMessages(dir / "validation.txt", r.out, r.err);
    EXPECT_NE(r.out.find(", with VK_LAYER_KHRONOS_validation"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("Vulkan validation"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("avatar chooser: S_LA_male chosen"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("ended before calibration did"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fa
