// `session --xr`'s embodiment exercises after calibration (issue 7), through the real loader
// with the core validation layer and the simulator runtime's built-in user, whose script
// (FITTED_AVATARS_SIM_EXERCISES, sim_exercises.cpp) does what headset_exercises.h has the
// session ask: the prompts are met and the balls scored on the avatar's joints, and a user who
// stands still through them leaves every prompt and the game to run out, ending the session.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "atomic_file.h"
#include "command_support.h"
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

// The rim-orange pixels in the left eye's image of playback frame `frame` (FITTED_AVATARS_SIM_FRAMES).
int orangeIn(const std::filesystem::path& file) {
    const std::string png = readWholeFile(file);
    int w = 0, h = 0, channels = 0;
    unsigned char* data =
        stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), int(png.size()), &w, &h, &channels, 3);
    if (!data) {
        ADD_FAILURE() << file << " is not a PNG";
        return 0;
    }
    int n = 0;
    for (int i = 0; i < w * h; ++i) n += rimOrange(data + 3 * i);
    stbi_image_free(data);
    return n;
}

class XrExercises : public ScratchDirTest {
protected:
    CommandResult session(const std::string& how, const std::string& args, const std::string& tag) {
        useSimulatorRuntime(dir / "validation.txt");
        setenv("FITTED_AVATARS_SIM_EXERCISES", how.c_str(), 1);
        setenv("FITTED_AVATARS_EXERCISE_SEED", "3", 1);
        const CommandResult r = runFittedAvatars("session --xr " + args + " --out " + path("live"), dir, tag);
        unsetenv("FITTED_AVATARS_SIM_EXERCISES");
        unsetenv("FITTED_AVATARS_EXERCISE_SEED");
        return r;
    }
    void expectNoValidationMessages(const CommandResult& r) {
        EXPECT_EQ(validationMessages(dir / "validation.txt"), "");
        for (const std::string* text : {&r.out, &r.err})
            for (const char* prefix : {"OpenXR WARNING", "OpenXR ERROR"}) EXPECT_TRUE(linesContaining(*text, prefix).empty()) << *text;
    }
};

TEST_F(XrExercises, RuntimeUserMeetsEveryPromptAndScoresHeadless) {
    const CommandResult r = session("play", "--headless", "play");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    expectNoValidationMessages(r);
    const Summary s = summaryOf(r.out);
    EXPECT_EQ(s.asked, 4) << r.out;
    EXPECT_EQ(s.met, 4) << r.out;
    EXPECT_EQ(s.in, 3) << r.out;
    EXPECT_EQ(s.endedIn, "done") << r.out;
    // Each prompt said as it comes, and met on the avatar.
    EXPECT_EQ(linesContaining(r.out, "touch prompts: Touch your").size(), 4u) << r.out;
    EXPECT_EQ(linesContaining(r.out, "touch prompt met in").size(), 4u) << r.out;
    EXPECT_TRUE(fs::exists(path("live") + "/profile.json"));
}

TEST_F(XrExercises, UserWhoStandsStillLetsEveryPromptAndTheGameRunOut) {
    const CommandResult r = session("stand", "--headless", "stand");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    expectNoValidationMessages(r);
    const Summary s = summaryOf(r.out);
    EXPECT_EQ(s.asked, 4) << r.out;
    EXPECT_EQ(s.met, 0) << r.out;
    EXPECT_EQ(s.in + s.missed, 0) << r.out;
    EXPECT_EQ(s.endedIn, "done") << r.out;
    EXPECT_EQ(linesContaining(r.out, "touch prompt passed over in").size(), 4u) << r.out;
    EXPECT_EQ(linesContaining(r.out, "the ball was not played in time").size(), 1u) << r.out;
}

TEST_F(XrExercises, BadExerciseModeIsNamed) {
    const CommandResult r = session("dance", "--headless", "bad");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("FITTED_AVATARS_SIM_EXERCISES 'dance' is not play or stand"), std::string::npos) << r.err;
}

// Drawn for each eye (small views) with the Vulkan validation layer: the same user meets the
// same prompts, and the basket's rim shows in the eyes once the game is on. The left foot's
// tracker is nearly the rim's orange, so the game's frames are held against the frames of the
// free movement and the prompts before it (the walk-in press is playback frame 7065 or so for
// user 1: the game begins some 21 s, 1900 frames, later).
TEST_F(XrExercises, RenderedPerEyeWithValidation) {
    setenv("FITTED_AVATARS_SIM_VIEW", "128x96", 1);
    setenv("FA_VULKAN_VALIDATION", "1", 1);
    setenv("FITTED_AVATARS_SIM_FRAMES", path("frames").c_str(), 1);
    setenv("FITTED_AVATARS_SIM_FRAMES_EVERY", "45", 1);
    const CommandResult r = session("play", "--no-spectator", "rendered");
    for (const char* v : {"FITTED_AVATARS_SIM_VIEW", "FA_VULKAN_VALIDATION", "FITTED_AVATARS_SIM_FRAMES",
                          "FITTED_AVATARS_SIM_FRAMES_EVERY"})
        unsetenv(v);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    expectNoValidationMessages(r);
    EXPECT_EQ(r.err.find("Vulkan validation"), std::string::npos) << r.err;
    const Summary s = summaryOf(r.out);
    EXPECT_EQ(s.met, 4) << r.out;
    EXPECT_EQ(s.in, 3) << r.out;
    EXPECT_EQ(s.endedIn, "done") << r.out;
    int before = 0, during = 0, frames = 0;
    for (const auto& e : fs::directory_iterator(path("frames"))) {
        const std::string name = e.path().filename().string();
        if (name.size() != 21 || name.substr(12) != "_left.png") continue;
        const int frame = std::stoi(name.substr(6, 6));
        if (frame >= 7200 && frame < 8900) before = std::max(before, orangeIn(e.path()));
        if (frame >= 9100) during = std::max(during, orangeIn(e.path())), ++frames;
    }
    ASSERT_GT(frames, 10);
    EXPECT_GT(during, 3 * before + 20) << "before the game " << before << ", during it " << during;
}

}  // namespace
}  // namespace fa
