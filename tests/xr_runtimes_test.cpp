// The headset session against runtimes that differ from the simulator's defaults as real ones
// do (issue 20): only a LOCAL space, a controller profile the session had not used so far,
// irregular frame pacing, and a tracker lost and found again under a new serial. Each passes
// or is refused as engine/xr/README.md, "Real runtimes", says.
#include <gtest/gtest.h>

#include <string>

#include "profile_io.h"
#include "recording_io.h"
#include "xr_cli_fixture.h"

namespace fa {
namespace {

using namespace testing_support;

class XrRuntimes : public XrCli {
protected:
    void SetUp() override {
        XrCli::SetUp();
        ASSERT_EQ(run("simulate calibration --seed 4 --out " + path("rec.csv"), "simulate").status, 0);
        ASSERT_EQ(run("calibrate " + path("rec.csv") + " --out " + path("offline.json"), "calibrate").status, 0);
    }
    // The session calibrated, its own recording calibrates to its profile, and the profile is
    // within `tolerance` of `calibrate` on the recording the runtime played.
    void expectCalibrated(const CommandResult& s, double tolerance) {
        ASSERT_EQ(s.status, 0) << s.out << s.err;
        expectNoValidationMessages(s);
        const Profile live = readProfile(path("live/profile.json"));
        expectSameMeasurements(live, readProfile(path("offline.json")), tolerance, "live vs calibrate");
        ASSERT_EQ(run("calibrate " + path("live/recording.csv") + " --out " + path("again.json"), "again").status, 0);
        expectSameMeasurements(live, readProfile(path("again.json")), 1e-9, "live vs its own recording");
    }
};

// No STAGE space: heights above the floor cannot be known, so the session refuses at once,
// saying what to do, rather than guessing the floor.
TEST_F(XrRuntimes, OnlyALocalSpaceIsRefusedSayingWhy) {
    const CommandResult s = headlessSession(path("rec.csv"), "FITTED_AVATARS_SIM_SPACES", "local");
    EXPECT_EQ(s.status, 1) << s.out << s.err;
    EXPECT_NE(s.err.find("the OpenXR runtime offers no STAGE space: set up the play area"), std::string::npos) << s.err;
    EXPECT_FALSE(std::filesystem::exists(path("live/profile.json")));
    expectNoValidationMessages(s);
}

// A runtime whose controllers bind only the Windows Mixed Reality profile, which the session
// did not suggest bindings for until issue 20: the triggers still reach the flow.
TEST_F(XrRuntimes, AControllerProfileOfItsOwnStillGivesTheTriggers) {
    const CommandResult s = headlessSession(path("rec.csv"), "FITTED_AVATARS_SIM_CONTROLLER",
                                            "/interaction_profiles/microsoft/motion_controller");
    EXPECT_NE(s.out.find("controllers: /interaction_profiles/microsoft/motion_controller"), std::string::npos) << s.out;
    expectCalibrated(s, 0.001);
}

// Frames late by one or two display periods (the recorded samples between never shown) and
// early ones: the session sees about a quarter fewer samples, at uneven times.
TEST_F(XrRuntimes, IrregularFramePacingStillCalibrates) {
    const CommandResult s = headlessSession(path("rec.csv"), "FITTED_AVATARS_SIM_PACE", "irregular");
    const Recording played = readRecording(path("rec.csv")), seen = readRecording(path("live/recording.csv"));
    EXPECT_LT(seen.frames.size(), played.frames.size() * 9 / 10);
    expectCalibrated(s, 0.01);
}

// The waist tracker lost for two seconds and found again as another device (a spare puck given
// the same role): the session pauses, resumes on the new device and calibrates; the role, not
// the serial, is what it records.
TEST_F(XrRuntimes, ATrackerFoundAgainUnderANewSerialResumesTheSession) {
    const CommandResult s = headlessSession(path("rec.csv"), "FITTED_AVATARS_SIM_RESERIAL", "root:20:2");
    ASSERT_EQ(s.status, 0) << s.out << s.err;
    expectNoValidationMessages(s);
    const size_t found = s.out.find("_spare connected, role /user/vive_tracker_htcx/role/waist");
    ASSERT_NE(found, std::string::npos) << s.out;
    const size_t paused = s.out.find("session paused at"), resumed = s.out.find("session resumed at");
    EXPECT_LT(paused, found);
    EXPECT_LT(found, resumed) << s.out;
    EXPECT_NE(resumed, std::string::npos);
    const Profile live = readProfile(path("live/profile.json"));
    EXPECT_EQ(live.roles[index(BodyPart::Root)], "user_vive_tracker_htcx_role_waist");
    ASSERT_EQ(run("calibrate " + path("live/recording.csv") + " --out " + path("again.json"), "again").status, 0);
    expectSameMeasurements(live, readProfile(path("again.json")), 1e-9, "live vs its own recording");
}

TEST_F(XrRuntimes, ANewSerialForAControllerIsRefusedNamingTheVariable) {
    const CommandResult s = headlessSession(path("rec.csv"), "FITTED_AVATARS_SIM_RESERIAL", "left_hand:20:2");
    EXPECT_NE(s.status, 0);
    EXPECT_NE(s.err.find("FITTED_AVATARS_SIM_RESERIAL: left_hand is not a tracker's role"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace fa
