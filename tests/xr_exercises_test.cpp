// `session --xr`'s embodiment exercises after calibration (issue 7), through the real loader
// with the core validation layer and the simulator runtime's built-in user, whose script
// (FITTED_AVATARS_SIM_EXERCISES, sim_exercises.cpp) does what headset_exercises.h has the
// session ask: the prompts are met and the balls scored on the avatar's joints, and a user who
// stands still through them leaves every prompt and the game to run out, ending the session.
// With --profile the session skips calibration and the runtime's user, calibrated before
// (FITTED_AVATARS_SIM_START=exercises), begins at once; the drawn session runs so, drawing only
// the exercises and the questionnaire.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "command_support.h"
#include "png_fixture.h"
#include "profile_io.h"
#include "questionnaire.h"
#include "recording_io.h"
#include "xr_profile_fixture.h"
#include "xr_test_support.h"

namespace fa {
namespace {

using namespace testing_support;
namespace fs = std::filesystem;

std::vector<std::string> linesContaining(const std::string& text, const std::string& part) {
    std::istringstream in(text);
    std::vector<std::string> found;
    for (std::string line; std::getline(in, line);)
        if (line.find(part) != std::string::npos) found.push_back(line);
    return found;
}

struct Summary {
    int met = -1, asked = -1, in = -1, missed = -1;
    std::string endedIn;
};

// "exercises: 4 of 4 touch prompts met, 3 balls in and 0 missed, ended in done"
Summary summaryOf(const std::string& out) {
    const std::regex line(R"(exercises: (\d+) of (\d+) touch prompts met, (\d+) balls in and (\d+) missed, ended in (.+))");
    Summary s;
    std::smatch m;
    for (const std::string& l : linesContaining(out, "exercises: "))
        if (std::regex_match(l, m, line)) s = {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]), m[5]};
    return s;
}

// The basket's rim (linear 0.95, 0.35, 0.05, lit) in an 8-bit sRGB eye image.
bool rimOrange(const unsigned char* p) { return p[0] > 170 && p[0] > p[1] + 50 && p[1] > p[2] + 40 && p[2] < 120; }

// The rim-orange pixels in an eye image (FITTED_AVATARS_SIM_FRAMES).
int orangeIn(const std::filesystem::path& file) {
    const Picture p = loadPicture(file);
    int n = 0;
    for (int i = 0; i < p.width * p.height; ++i) n += rimOrange(p.rgb.data() + 3 * i);
    return n;
}

class XrExercises : public ScratchDirTest {
protected:
    // `how`: FITTED_AVATARS_SIM_EXERCISES; `start`: FITTED_AVATARS_SIM_START.
    CommandResult session(const std::string& how, const std::string& args, const std::string& tag,
                          const std::string& start = "calibration") {
        useSimulatorRuntime(dir / "validation.txt");
        const ScopedEnv env{{"FITTED_AVATARS_SIM_EXERCISES", how},
                            {"FITTED_AVATARS_SIM_START", start},
                            {"FITTED_AVATARS_EXERCISE_SEED", "3"}};
        return runFittedAvatars("session --xr " + args + " --out " + path("live"), dir, tag);
    }
    void expectNoValidationMessages(const CommandResult& r) {
        EXPECT_EQ(validationMessages(dir / "validation.txt"), "");
        for (const std::string* text : {&r.out, &r.err})
            for (const char* prefix : {"OpenXR WARNING", "OpenXR ERROR"}) EXPECT_TRUE(linesContaining(*text, prefix).empty()) << *text;
    }
    // A session that ran its exercises to the end: status 0, nothing from the validation layer,
    // the four prompts asked; its summary.
    Summary finished(const CommandResult& r) {
        EXPECT_EQ(r.status, 0) << r.out << r.err;
        expectNoValidationMessages(r);
        const Summary s = summaryOf(r.out);
        EXPECT_EQ(s.asked, 4) << r.out;
        EXPECT_EQ(s.endedIn, "done") << r.out;
        return s;
    }
    std::string calibratedProfile() { return calibratedHeadsetProfile(dir); }
};

TEST_F(XrExercises, RuntimeUserMeetsEveryPromptAndScoresHeadless) {
    const CommandResult r = session("play", "--headless", "play");
    const Summary s = finished(r);
    EXPECT_EQ(s.met, 4) << r.out;
    EXPECT_EQ(s.in, 3) << r.out;
    // Each prompt said as it comes, and met on the avatar.
    EXPECT_EQ(linesContaining(r.out, "touch prompts: Touch your").size(), 4u) << r.out;
    EXPECT_EQ(linesContaining(r.out, "touch prompt met in").size(), 4u) << r.out;
    EXPECT_TRUE(fs::exists(path("live") + "/profile.json"));
}

TEST_F(XrExercises, UserWhoStandsStillLetsEveryPromptAndTheGameRunOut) {
    const CommandResult r = session("stand", "--headless", "stand");
    const Summary s = finished(r);
    EXPECT_EQ(s.met, 0) << r.out;
    EXPECT_EQ(s.in + s.missed, 0) << r.out;
    EXPECT_EQ(linesContaining(r.out, "touch prompt passed over in").size(), 4u) << r.out;
    EXPECT_EQ(linesContaining(r.out, "the ball was not played in time").size(), 1u) << r.out;
}

TEST_F(XrExercises, BadExerciseModeIsNamed) {
    const CommandResult r = session("dance", "--headless", "bad");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("FITTED_AVATARS_SIM_EXERCISES 'dance' is not play or stand"), std::string::npos) << r.err;
    const CommandResult start = session("play", "--headless", "badstart", "walkin");
    EXPECT_EQ(start.status, 1);
    EXPECT_NE(start.err.find("FITTED_AVATARS_SIM_START 'walkin' is not calibration or exercises"), std::string::npos)
        << start.err;
}

// --profile: no calibration, no recording, no new profile; the exercises begin once the
// profile's devices are tracked, and the same user meets the same prompts and scores the same
// balls, then answers the questionnaire (the built-in user's answers).
TEST_F(XrExercises, WithAProfileTheExercisesBeginAtOnceHeadless) {
    const std::string profile = calibratedProfile();
    const CommandResult r = session("play", "--headless --profile " + profile, "profile", "exercises");
    const Summary s = finished(r);
    EXPECT_EQ(s.met, 4) << r.out;
    EXPECT_EQ(s.in, 3) << r.out;
    EXPECT_NE(r.out.find("skipping calibration"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("stand in a T-pose"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("arm circles"), std::string::npos) << r.out;
    // The runtime's user wears its devices as when it calibrated: no warning.
    EXPECT_EQ(r.out.find("calibrate afresh"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(path("live") + "/recording.csv"));
    EXPECT_FALSE(fs::exists(path("live") + "/profile.json"));
    // The exercises' devices, recorded: `animate` drives the profile's avatar through them.
    const Recording exercised = readRecording(path("live/exercises.csv"));
    EXPECT_GT(exercised.frames.size(), 90u * 30) << "some 40 s of exercises at 90 Hz";
    EXPECT_EQ(exercised.devices.size(), 6u);
    const CommandResult a = runFittedAvatars("animate " + path("live/exercises.csv") + " --profile " + profile +
                                                 " --out " + path("joints.csv"),
                                             dir, "animate");
    EXPECT_EQ(a.status, 0) << a.err;
    EXPECT_TRUE(fs::exists(path("joints.csv")));
    const Answers defaults = {2, 2, 1, 2, 2, 6, 6, 5, 7, 6, 6};  // the built-in user's (sim_pointing.h)
    EXPECT_EQ(readWholeFile(path("live/questionnaire.csv")),
              questionnaireCsvHeader() + "\n" + questionnaireCsvRow({"headset", 1, "SA_fitted", "SA_male", defaults}) + "\n");
}

// A controller lost for 1.5 s in the free movement pauses the exercises, saying which, and they
// go on when it is back: their clock stops meanwhile, so nothing runs out on the user. The
// runtime's user does not wait (its script is timed), and the prompts' slack absorbs the lag.
TEST_F(XrExercises, ADeviceDroppingOutPausesTheExercisesAndTheyGoOn) {
    const std::string profile = calibratedProfile();
    const ScopedEnv dropout("FITTED_AVATARS_SIM_DROPOUT", "right_hand:2:1.5");
    const CommandResult r = session("play", "--headless --profile " + profile, "dropout", "exercises");
    const Summary s = finished(r);
    const std::vector<std::string> paused = linesContaining(r.out, "exercises: session paused at");
    ASSERT_EQ(paused.size(), 1u) << r.out;
    EXPECT_NE(paused[0].find("the right controller (user_hand_right) is not tracked"), std::string::npos) << paused[0];
    const std::vector<std::string> resumed = linesContaining(r.out, "exercises: session resumed at");
    ASSERT_EQ(resumed.size(), 1u) << r.out;
    // 1.5 s gone, a quarter second and a frame of it before the pause.
    const double pausedFor = std::stod(resumed[0].substr(resumed[0].find("after ") + 6));
    EXPECT_NEAR(pausedFor, 1.25, 0.06) << resumed[0];
    // The pause is in the exercises' recording.
    const Recording exercised = readRecording(path("live/exercises.csv"));
    ASSERT_EQ(exercised.events.size(), 2u);
    EXPECT_EQ(exercised.events[0].name, "pause");
    EXPECT_EQ(exercised.events[1].name, "resume");
    EXPECT_EQ(s.met, 4) << r.out;
    EXPECT_EQ(s.in, 3) << r.out;
}

// Every device gone at once (the headset taken off, the runtime tracking nothing): no frame
// reaches the exercises, and that gap is left out of their clock when frames come again.
TEST_F(XrExercises, AMomentWithNoDeviceAtAllIsLeftOutOfTheExercisesTime) {
    const std::string profile = calibratedProfile();
    const ScopedEnv dropout("FITTED_AVATARS_SIM_DROPOUT",
                            "head:2:1.5,left_hand:2:1.5,right_hand:2:1.5,root:2:1.5,left_foot:2:1.5,right_foot:2:1.5");
    const CommandResult r = session("play", "--headless --profile " + profile, "nothing", "exercises");
    const Summary s = finished(r);
    const std::vector<std::string> gap = linesContaining(r.out, "exercises: no device seen for");
    ASSERT_EQ(gap.size(), 1u) << r.out;
    const double seconds = std::stod(gap[0].substr(gap[0].find(" for ") + 5));
    EXPECT_NEAR(seconds, 1.5, 0.05) << gap[0];
    EXPECT_EQ(s.met, 4) << r.out;
    EXPECT_EQ(s.in, 3) << r.out;
}

// A profile whose roles do not fit this runtime's devices is refused, naming the part and the
// device; so is one without a walk-in (no offsets to drive the avatar with) or, older, without
// the T-pose record the measured joints are carried with.
TEST_F(XrExercises, AProfileTheDevicesDoNotFitIsRefused) {
    Profile p = readProfile(calibratedProfile());
    Profile swapped = p, foreign = p, noWalkin = p;
    std::swap(swapped.roles[index(BodyPart::LeftHand)], swapped.roles[index(BodyPart::Root)]);
    foreign.roles[index(BodyPart::RightFoot)] = "user_vive_tracker_htcx_role_chest";
    noWalkin.walkin.reset();
    noWalkin.offsets.reset();
    writeProfile(path("swapped.json"), swapped);
    writeProfile(path("foreign.json"), foreign);
    writeProfile(path("nowalkin.json"), noWalkin);
    const CommandResult a = session("play", "--headless --profile " + path("swapped.json"), "swapped", "exercises");
    EXPECT_EQ(a.status, 2) << "bad input";
    EXPECT_NE(a.err.find("the profile's left_hand device '" + p.roles[index(BodyPart::Root)] +
                         "' is a tracker in this session, not a controller"),
              std::string::npos)
        << a.err;
    const CommandResult b = session("play", "--headless --profile " + path("foreign.json"), "foreign", "exercises");
    EXPECT_EQ(b.status, 2) << "bad input";
    EXPECT_NE(b.err.find("the profile's right_foot device 'user_vive_tracker_htcx_role_chest' is not one of this OpenXR "
                         "session's devices"),
              std::string::npos)
        << b.err;
    const CommandResult c = session("play", "--headless --profile " + path("nowalkin.json"), "nowalkin", "exercises");
    EXPECT_EQ(c.status, 2) << "bad input";
    EXPECT_NE(c.err.find("nowalkin.json: the profile has no walk-in"), std::string::npos) << c.err;
    Profile older = p;  // from before the T-pose record
    older.tpose.reset();
    writeProfile(path("older.json"), older);
    const CommandResult d = session("play", "--headless --profile " + path("older.json"), "older", "exercises");
    EXPECT_EQ(d.status, 2) << "bad input";
    EXPECT_NE(d.err.find("older.json: the profile has no T-pose record"), std::string::npos) << d.err;
    for (const CommandResult* r : {&a, &b, &c, &d}) EXPECT_FALSE(fs::exists(path("live") + "/questionnaire.csv")) << r->err;
}

// Drawn for each eye (small views) with the Vulkan validation layer, with --profile so that only
// the exercises and the questionnaire are drawn: the same user meets the same prompts, the
// basket's rim shows in the eyes once the game is on, and the answers pointed at on the drawn
// panel arrive. The left foot's tracker is nearly the rim's orange, so the game's frames are
// held against the frames of the free movement and the prompts before it (the playback begins
// at the walk-in press; the game begins some 22 s, 2000 frames, later).
TEST_F(XrExercises, RenderedPerEyeWithValidation) {
    const std::string profile = calibratedProfile();
    const ScopedEnv env{{"FITTED_AVATARS_SIM_VIEW", "128x96"},
                        {"FA_VULKAN_VALIDATION", "1"},
                        {"FITTED_AVATARS_SIM_FRAMES", path("frames")},
                        {"FITTED_AVATARS_SIM_FRAMES_EVERY", "45"},
                        {"FITTED_AVATARS_SIM_ANSWERS", "3,3,3,3,3,5,5,5,5,5,5"}};
    const CommandResult r = session("play", "--no-spectator --profile " + profile, "rendered", "exercises");
    const Summary s = finished(r);
    EXPECT_EQ(r.err.find("Vulkan validation"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find(", with VK_LAYER_KHRONOS_validation"), std::string::npos) << r.out;
    EXPECT_EQ(s.met, 4) << r.out;
    EXPECT_EQ(s.in, 3) << r.out;
    int before = 0, during = 0, frames = 0;
    for (const auto& e : fs::directory_iterator(path("frames"))) {
        const std::string name = e.path().filename().string();
        if (name.size() != 21 || name.substr(12) != "_left.png") continue;
        const int frame = std::stoi(name.substr(6, 6));
        if (frame >= 135 && frame < 1835) before = std::max(before, orangeIn(e.path()));
        if (frame >= 2035) during = std::max(during, orangeIn(e.path())), ++frames;
    }
    ASSERT_GT(frames, 10);
    EXPECT_GT(during, 3 * before + 20) << "before the game " << before << ", during it " << during;
    const Answers pointed = {3, 3, 3, 3, 3, 5, 5, 5, 5, 5, 5};
    EXPECT_EQ(readWholeFile(path("live/questionnaire.csv")),
              questionnaireCsvHeader() + "\n" + questionnaireCsvRow({"headset", 1, "SA_fitted", "SA_male", pointed}) + "\n");
}

}  // namespace
}  // namespace fa
