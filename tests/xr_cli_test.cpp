// `fitted-avatars session --xr --headless` as a user meets it, through the real loader with
// the simulator runtime and the core validation layer.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "command_support.h"
#include "profile_io.h"
#include "recording_io.h"
#include "simulation_scripts.h"
#include "xr_cli_fixture.h"
#include "xr_test_support.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

// The whole guided calibration driven by the simulator runtime from a recording, fast: the
// same body as `calibrate` finds on that recording, and the session's own recording
// calibrates to the session's profile.
TEST_F(XrCli, LiveCalibrationMatchesCalibrateOnTheSameRecording) {
    ASSERT_EQ(run("simulate calibration --seed 4 --out " + path("rec.csv"), "simulate").status, 0);
    const CommandResult s = headlessSession(path("rec.csv"));
    ASSERT_EQ(s.status, 0) << s.err;
    for (const char* step : {"step 1, T-pose identification", "step 2a, arm circles", "step 2b, head rotations",
                             "step 2c, leg swings", "step 3, skeleton adjustment", "step 4, walk-in"})
        EXPECT_NE(s.out.find(step), std::string::npos) << step;
    expectNoValidationMessages(s);
    ASSERT_TRUE(fs::exists(path("live/recording.csv")));
    EXPECT_FALSE(fs::exists(path("live/recording.csv.partial")));
    const Profile live = readProfile(path("live/profile.json"));

    ASSERT_EQ(run("calibrate " + path("rec.csv") + " --out " + path("offline.json"), "calibrate").status, 0);
    expectSameMeasurements(live, readProfile(path("offline.json")), 0.001, "live vs calibrate");

    ASSERT_EQ(run("calibrate " + path("live/recording.csv") + " --out " + path("again.json"), "again").status, 0);
    const Profile again = readProfile(path("again.json"));
    expectSameMeasurements(live, again, 1e-9, "live vs its own recording");
    EXPECT_EQ(live.roles, again.roles);
    EXPECT_EQ(live.roles[index(BodyPart::Root)], "user_vive_tracker_htcx_role_waist");
}

// Roles from the runtime are not trusted: with the simulator handing out the trackers' and
// controllers' roles in the recording's (shuffled) device order, step 1 still tells the
// devices apart by geometry and the body comes out the same.
TEST_F(XrCli, WrongRolesFromTheRuntimeDoNotMatter) {
    ASSERT_EQ(run("simulate calibration --seed 6 --out " + path("rec.csv"), "simulate").status, 0);
    const CommandResult s = headlessSession(path("rec.csv"), "FITTED_AVATARS_SIM_ROLES", "order");
    ASSERT_EQ(s.status, 0) << s.err;
    expectNoValidationMessages(s);
    ASSERT_EQ(run("calibrate " + path("rec.csv") + " --out " + path("offline.json"), "calibrate").status, 0);
    const Profile live = readProfile(path("live/profile.json"));
    expectSameMeasurements(live, readProfile(path("offline.json")), 0.001, "wrong roles vs calibrate");
    // Which user paths ended up where says how wrong the runtime's roles were; for this seed
    // at least one body part is not where the runtime's role put it.
    const PerBodyPart<std::string> asRuntimeSays = {"user_head", "user_hand_left", "user_hand_right",
                                                    "user_vive_tracker_htcx_role_waist",
                                                    "user_vive_tracker_htcx_role_left_foot",
                                                    "user_vive_tracker_htcx_role_right_foot"};
    EXPECT_NE(live.roles, asRuntimeSays);
}

// A recording that ends mid-calibration: the runtime ends the session, the session ends
// cleanly, keeps what it recorded and says which step it stopped in.
TEST_F(XrCli, TheRuntimeEndingTheSessionEndsItCleanly) {
    ASSERT_EQ(run("simulate calibration --seed 2 --out " + path("rec.csv"), "simulate").status, 0);
    Recording rec = readRecording(path("rec.csv"));
    rec.frames.resize(rec.frames.size() / 3);  // into the head rotations or so
    rec.events.clear();
    writeRecording(path("short.csv"), rec);
    const CommandResult s = headlessSession(path("short.csv"));
    EXPECT_EQ(s.status, 1) << s.err;
    const std::vector<std::string> ours = linesStartingWith(s.err, "fitted-avatars session:");
    ASSERT_EQ(ours.size(), 1u) << s.err;
    EXPECT_NE(ours[0].find("ended before calibration did, during 2"), std::string::npos) << s.err;
    expectNoValidationMessages(s);
    const Recording kept = readRecording(path("live/recording.csv"));
    EXPECT_EQ(kept.frames.size(), rec.frames.size());
    EXPECT_FALSE(fs::exists(path("live/profile.json")));
}

// A tracker losing tracking for two seconds in the arm circles: no crash, and calibration
// still ends.
TEST_F(XrCli, ADeviceDroppingOutDoesNotBreakTheSession) {
    ASSERT_EQ(run("simulate calibration --seed 3 --out " + path("rec.csv"), "simulate").status, 0);
    Recording rec = readRecording(path("rec.csv"));
    const int lost = [&] {
        for (size_t d = 0; d < rec.devices.size(); ++d)
            if (rec.devices[d].kind == DeviceKind::Tracker) return static_cast<int>(d);
        return -1;
    }();
    const double from = rec.frames.size() > 0 ? rec.frames[rec.frames.size() / 6].time : 0;
    for (Frame& f : rec.frames)
        if (f.time >= from && f.time < from + 2.0)
            f.samples.erase(std::remove_if(f.samples.begin(), f.samples.end(),
                                           [&](const DeviceSample& s) { return s.device == lost; }),
                            f.samples.end());
    writeRecording(path("dropout.csv"), rec);
    const CommandResult s = headlessSession(path("dropout.csv"));
    EXPECT_EQ(s.status, 0) << s.err;
    expectNoValidationMessages(s);
    EXPECT_TRUE(fs::exists(path("live/profile.json")));
}

// The right controller lost for 1.5 s in the middle of the arm circles, by the simulator
// runtime (FITTED_AVATARS_SIM_DROPOUT, its XrSpaceLocation without the valid bits): the session
// pauses once, names the right controller by its role from step 1, resumes when it is back, and
// writes both into its recording, so that `calibrate` on the recording gives its profile.
TEST_F(XrCli, ADropoutMidStepPausesNamesTheRoleAndResumes) {
    ASSERT_EQ(run("simulate calibration --seed 4 --out " + path("rec.csv"), "simulate").status, 0);
    const CommandResult offline = run("calibrate " + path("rec.csv") + " --out " + path("offline.json"), "calibrate");
    ASSERT_EQ(offline.status, 0) << offline.err;
    const size_t at = offline.out.find("step 1, T-pose identification at ");
    ASSERT_NE(at, std::string::npos) << offline.out;
    const double tpose = std::stod(offline.out.substr(at + std::string("step 1, T-pose identification at ").size()));
    const Recording rec = readRecording(path("rec.csv"));
    // One second into the arm circles, on the runtime's clock (from the first frame).
    const double start = tpose - rec.frames.front().time + 1.0;
    const CommandResult s =
        headlessSession(path("rec.csv"), "FITTED_AVATARS_SIM_DROPOUT", "right_hand:" + std::to_string(start) + ":1.5");
    ASSERT_EQ(s.status, 0) << s.err;
    expectNoValidationMessages(s);

    const size_t identified = s.out.find("step 1, T-pose identification at");
    const size_t paused = s.out.find("session paused at");
    const size_t resumed = s.out.find("session resumed at");
    const size_t shoulder = s.out.find("step 2a, arm circles:");
    ASSERT_NE(paused, std::string::npos) << s.out;
    ASSERT_NE(resumed, std::string::npos) << s.out;
    ASSERT_NE(shoulder, std::string::npos) << s.out;
    EXPECT_LT(identified, paused);
    EXPECT_LT(paused, resumed);
    EXPECT_LT(resumed, shoulder) << "the dropout is meant to come before either shoulder converged";
    EXPECT_EQ(s.out.find("session paused at", paused + 1), std::string::npos) << "one pause only: " << s.out;
    EXPECT_NE(s.out.find("the right controller (user_hand_right) is not tracked; waiting for it", paused),
              std::string::npos)
        << s.out;

    const Recording live = readRecording(path("live/recording.csv"));
    std::vector<RecordingEvent> pauses;
    for (const RecordingEvent& e : live.events)
        if (e.name == "pause" || e.name == "resume") pauses.push_back(e);
    ASSERT_EQ(pauses.size(), 2u);
    EXPECT_EQ(pauses[0].name, "pause");
    EXPECT_EQ(pauses[0].args, "the right controller (user_hand_right) not tracked");
    EXPECT_EQ(pauses[1].name, "resume");
    // Paused once the controller was gone 0.25 s, resumed at its first row back: 1.25 s, give
    // or take a frame (1/90 s) at each end.
    EXPECT_NEAR(pauses[1].time - pauses[0].time, 1.25, 0.025);

    ASSERT_EQ(run("calibrate " + path("live/recording.csv") + " --out " + path("again.json"), "again").status, 0);
    const Profile profile = readProfile(path("live/profile.json"));
    const Profile again = readProfile(path("again.json"));
    expectSameMeasurements(profile, again, 0.001, "the paused session vs calibrate on its recording");
    EXPECT_EQ(profile.roles, again.roles);
}

// A driver that reports poses that are not numbers, flagged tracked (FITTED_AVATARS_SIM_GARBAGE):
// the session says so once, takes them as not tracked, pauses as for a device lost, and nothing
// that is not a number reaches the recording or the profile.
TEST_F(XrCli, PosesThatAreNotNumbersAreTakenAsNotTracked) {
    const CommandResult s = headlessSession("", "FITTED_AVATARS_SIM_GARBAGE", "right_hand:12:1.5");
    ASSERT_EQ(s.status, 0) << s.out << s.err;
    expectNoValidationMessages(s);
    const std::vector<std::string> said = linesStartingWith(s.out, "OpenXR: the runtime reported a tracked pose of");
    ASSERT_EQ(said.size(), 1u) << s.out;
    EXPECT_NE(said[0].find("/user/hand/right that is not a finite number: taken as not tracked"), std::string::npos)
        << said[0];
    EXPECT_NE(s.out.find("the right controller (user_hand_right) is not tracked; waiting for it"), std::string::npos)
        << s.out;
    EXPECT_NE(s.out.find("session resumed at"), std::string::npos) << s.out;
    for (const char* file : {"live/recording.csv", "live/profile.json"}) {
        std::ifstream in(path(file));
        std::stringstream text;
        text << in.rdbuf();
        EXPECT_EQ(text.str().find("nan"), std::string::npos) << file;
    }
    EXPECT_NO_THROW(readProfile(path("live/profile.json")));
    // A bad span is named with its variable.
    const CommandResult bad = headlessSession("", "FITTED_AVATARS_SIM_GARBAGE", "right_hand:12");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("FITTED_AVATARS_SIM_GARBAGE: 'right_hand:12' is not ROLE:START:SECONDS"), std::string::npos)
        << bad.err;
}

// The runtime hands the controllers' roles to each other during the arm circles, and the root
// tracker's to the left foot's during the head rotations (FITTED_AVATARS_SIM_SWAP, as SteamVR
// does when a device is switched off and on): the session says so, keeps each device, and
// measures the body `calibrate` finds on the recording without the swaps.
TEST_F(XrCli, RolesHandedToOtherDevicesMidSessionKeepTheBody) {
    ASSERT_EQ(run("simulate calibration --seed 4 --out " + path("rec.csv"), "simulate").status, 0);
    const CommandResult offline = run("calibrate " + path("rec.csv") + " --out " + path("offline.json"), "calibrate");
    ASSERT_EQ(offline.status, 0) << offline.err;
    const Recording rec = readRecording(path("rec.csv"));
    const CalibrationTimeline timeline;
    // On the runtime's clock (from the first frame): 2 s into the circles, 5 s into the head's.
    const double hands = timeline.armCirclesStart + 2.0 - rec.frames.front().time;
    const double trackers = timeline.headStart + 5.0 - rec.frames.front().time;
    const CommandResult s = headlessSession(
        path("rec.csv"), "FITTED_AVATARS_SIM_SWAP",
        "left_hand:right_hand:" + std::to_string(hands) + ",root:left_foot:" + std::to_string(trackers));
    ASSERT_EQ(s.status, 0) << s.err;
    expectNoValidationMessages(s);
    const size_t first = s.out.find("the runtime gave roles to other devices");
    ASSERT_NE(first, std::string::npos) << s.out;
    EXPECT_NE(s.out.find("role user_hand_left now holds user_hand_right"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("the runtime gave roles to other devices", first + 1), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("role user_vive_tracker_htcx_role_waist now holds user_vive_tracker_htcx_role_left_foot"),
              std::string::npos)
        << s.out;

    const Profile live = readProfile(path("live/profile.json"));
    expectSameMeasurements(live, readProfile(path("offline.json")), 0.001, "swapped roles vs calibrate");
    ASSERT_EQ(run("calibrate " + path("live/recording.csv") + " --out " + path("again.json"), "again").status, 0);
    expectSameMeasurements(live, readProfile(path("again.json")), 1e-9, "live vs its own recording");
}

TEST_F(XrCli, ABadRoleSwapListIsRefusedNamingIt) {
    const CommandResult s = headlessSession("", "FITTED_AVATARS_SIM_SWAP", "left_hand:root:3");
    EXPECT_NE(s.status, 0);
    EXPECT_NE((s.out + s.err).find("FITTED_AVATARS_SIM_SWAP: 'left_hand:root:3'"), std::string::npos) << s.out << s.err;
}

TEST_F(XrCli, NoRuntimeIsOneClearLineAndExitOne) {
    const CommandResult s = headlessSession("", "XR_RUNTIME_JSON", path("nowhere/runtime.json"));
    EXPECT_EQ(s.status, 1);
    // One line of ours; the loader adds lines of its own ("Error [GENERAL | ...] : failed to
    // open ...") before it, which are its to print.
    const std::vector<std::string> ours = linesStartingWith(s.err, "fitted-avatars");
    ASSERT_EQ(ours.size(), 1u) << s.err;
    EXPECT_EQ(ours[0].rfind("fitted-avatars session: XrResult failure [XR_ERROR_RUNTIME_UNAVAILABLE] Origin: ", 0), 0u)
        << ours[0];
    EXPECT_NE(ours[0].find("XR_RUNTIME_JSON"), std::string::npos) << ours[0];
    EXPECT_FALSE(fs::exists(path("live")));
}

// A runtime without XR_HTCX_vive_tracker_interaction: said in one line, pointing at the README.
TEST_F(XrCli, ARuntimeWithoutTrackersIsSaidSo) {
    const CommandResult s = headlessSession("", "FITTED_AVATARS_SIM_TRACKERS", "none");
    EXPECT_EQ(s.status, 1);
    const std::vector<std::string> ours = linesStartingWith(s.err, "fitted-avatars session:");
    ASSERT_EQ(ours.size(), 1u) << s.err;
    EXPECT_NE(ours[0].find("offers no XR_HTCX_vive_tracker_interaction"), std::string::npos) << ours[0];
    EXPECT_NE(ours[0].find("README"), std::string::npos) << ours[0];
    expectNoValidationMessages(s);
}

}  // namespace
}  // namespace fa
