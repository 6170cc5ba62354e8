// The desktop window as the spectator view of `session --xr` (ctest runs this under xvfb-run):
// the runtime made the Vulkan instance and device with the window's surface and swapchain
// extensions, the window draws the mirror and the top view every frame beside the eyes, with
// the Vulkan validation layer and the OpenXR core validation layer on and silent; the option
// and the missing display turn it off, and say so.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "command_support.h"
#include "recording_io.h"
#include "xr_test_support.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

class XrSpectator : public ScratchDirTest {
protected:
    // The rendered session on the simulator runtime, fast, validation on, small eyes.
    CommandResult session(const std::string& recording, const std::string& args, const std::string& tag,
                          const std::string& envPrefix = "") {
        useSimulatorRuntime(dir / "validation.txt", recording);
        return runFittedAvatars("session --xr " + args + " --out " + path("live"), dir, tag,
                                "FITTED_AVATARS_SIM_VIEW=96x108 FA_VULKAN_VALIDATION=1 " + envPrefix);
    }
    void expectNoValidationMessages(const CommandResult& r) {
        EXPECT_EQ(validationMessages(dir / "validation.txt"), "");
        for (const std::string* text : {&r.out, &r.err}) {
            EXPECT_EQ(text->find("OpenXR WARNING"), std::string::npos) << *text;
            EXPECT_EQ(text->find("OpenXR ERROR"), std::string::npos) << *text;
        }
        EXPECT_EQ(r.err.find("Vulkan validation"), std::string::npos) << r.err;
    }
    // A recording of the simulated user that ends in the arm circles: the session ends when the
    // runtime does, after a few hundred frames.
    std::string shortRecording() {
        EXPECT_EQ(runFittedAvatars("simulate calibration --seed 2 --out " + path("rec.csv"), dir, "simulate").status, 0);
        Recording rec = readRecording(path("rec.csv"));
        rec.frames.resize(rec.frames.size() / 8);
        rec.events.clear();
        writeRecording(path("short.csv"), rec);
        return path("short.csv");
    }
};

int spectatorFrames(const std::string& out) {
    const size_t at = out.find("\nspectator: ");
    int frames = -1;
    if (at != std::string::npos) std::sscanf(out.c_str() + at + 1, "spectator: %d frames drawn in the window", &frames);
    return frames;
}

// The headset session with the window beside it, until the runtime ends it (the recording
// stops in the arm circles; a whole calibration drawn twice over takes lavapipe minutes here):
// a window frame for every headset frame, both validation layers silent through the teardown.
TEST_F(XrSpectator, TheWindowShowsTheMirrorAndTheTopViewBesideTheHeadset) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    const CommandResult s = session(shortRecording(), "", "session");
    EXPECT_EQ(s.status, 1) << s.out << s.err;
    EXPECT_NE(s.err.find("ended before calibration did"), std::string::npos) << s.err;
    expectNoValidationMessages(s);
    EXPECT_NE(s.out.find("spectator window: the mirror and the top view"), std::string::npos) << s.out;
    int eyes = -1;
    if (const size_t at = s.out.find(" frames rendered for both eyes"); at != std::string::npos) {
        const size_t line = s.out.rfind('\n', at);
        eyes = std::atoi(s.out.c_str() + (line == std::string::npos ? 0 : line + 1));
    }
    EXPECT_GT(eyes, 100) << s.out;
    // Every frame the headset got, the window got too (a frame whose views the runtime did not
    // locate has no eye images but still has the window's picture).
    EXPECT_GE(spectatorFrames(s.out), eyes) << s.out;
    // The recording the session kept is whole: the window took nothing from the flow.
    EXPECT_GT(readRecording(path("live/recording.csv")).frames.size(), 100u);
}

TEST_F(XrSpectator, TheOptionTurnsTheWindowOff) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (ctest runs this test under xvfb-run)";
    const CommandResult s = session(shortRecording(), "--no-spectator", "session");
    EXPECT_EQ(s.status, 1) << s.err;  // the recording ends before calibration does
    expectNoValidationMessages(s);
    EXPECT_NE(s.out.find("no spectator window: turned off (--no-spectator)"), std::string::npos) << s.out;
    EXPECT_EQ(spectatorFrames(s.out), -1) << s.out;
}

TEST_F(XrSpectator, WithoutADisplayTheHeadsetSessionRunsAlone) {
    const CommandResult s = session(shortRecording(), "", "session", "env -u DISPLAY -u WAYLAND_DISPLAY ");
    EXPECT_EQ(s.status, 1) << s.err;
    expectNoValidationMessages(s);
    EXPECT_NE(s.out.find("no spectator window: no display"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("frames rendered for both eyes"), std::string::npos) << s.out;
}

}  // namespace
}  // namespace fa
