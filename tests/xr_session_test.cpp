// The OpenXR program (engine/xr) against the simulator runtime through the real loader and the
// core validation layer: the device source hands calibration exactly the recorded samples, the
// runtime's end of the session ends the loop cleanly, and no runtime is a clear XrFailure.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "command_support.h"
#include "recording_io.h"
#include "simulation.h"
#include "xr_check.h"
#include "xr_device_source.h"
#include "xr_input.h"
#include "xr_program.h"
#include "xr_test_support.h"

namespace fa {
namespace {

using namespace testing_support;

class XrSession : public ScratchDirTest {
protected:
    void TearDown() override {
        EXPECT_EQ(validationMessages(dir / "validation.txt"), "");
        ScratchDirTest::TearDown();
    }

    // The whole frame loop, as the session verb runs it, collecting every frame.
    std::vector<Frame> play(const Recording& rec, std::vector<std::string>* out_log = nullptr) {
        writeRecording(path("rec.csv"), rec);
        useSimulatorRuntime(dir / "validation.txt", path("rec.csv"));
        std::vector<std::string> log;
        auto say = [&log](const std::string& line) { log.push_back(line); };
        std::vector<Frame> frames;
        {
            xr::Program program({.log = say});
            program.createSession();
            xr::Input input(program, say);
            EXPECT_TRUE(input.hasTrackers());
            program.onEvent = [&input](const XrEventDataBuffer& e) { input.onEvent(e); };
            xr::DeviceSource source(input);
            EXPECT_EQ(source.devices()[0].id, "user_head");
            EXPECT_EQ(source.devices()[3].id, "user_vive_tracker_htcx_role_waist");
            int loops = 0;
            while (program.pollEvents()) {
                if (++loops > 100000) {
                    ADD_FAILURE() << "the session never ended";
                    break;
                }
                if (!program.sessionRunning()) continue;
                const XrFrameState f = program.beginFrame();
                if (program.focused())
                    if (auto frame = source.frameAt(f.predictedDisplayTime)) frames.push_back(*frame);
                program.endFrame(f);
            }
            EXPECT_FALSE(program.sessionRunning());
            EXPECT_EQ(program.sessionState(), XR_SESSION_STATE_EXITING);
            EXPECT_TRUE(program.debugMessages().empty()) << program.debugMessages().front();
        }
        if (out_log) *out_log = log;
        return frames;
    }
};

// Fast pacing: each recorded sample once, in order, at its own time, with its pose and trigger.
TEST_F(XrSession, DeviceSourceGivesExactlyTheRecordedSamples) {
    const Recording rec = simulate(SimScript::Arms, SimulatedBody{}, 7).recording;
    std::vector<std::string> log;
    const std::vector<Frame> frames = play(rec, &log);
    ASSERT_EQ(frames.size(), rec.frames.size());
    // The session's devices by the recording's: the same pose at the first frame.
    std::vector<int> mapping(6, -1);
    for (const DeviceSample& live : frames[0].samples)
        for (const DeviceSample& orig : rec.frames[0].samples)
            if (glm::length(live.pose.position - orig.pose.position) < 1e-5) mapping[live.device] = orig.device;
    for (int d = 0; d < 6; ++d) ASSERT_GE(mapping[d], 0) << "device " << d;
    const double t0 = rec.frames[0].time;
    for (size_t f = 0; f < frames.size(); ++f) {
        ASSERT_NEAR(frames[f].time, rec.frames[f].time - t0, 1e-9) << "frame " << f;
        ASSERT_EQ(frames[f].samples.size(), rec.frames[f].samples.size()) << "frame " << f;
        for (const DeviceSample& live : frames[f].samples) {
            const auto orig = std::find_if(rec.frames[f].samples.begin(), rec.frames[f].samples.end(),
                                           [&](const DeviceSample& s) { return s.device == mapping[live.device]; });
            ASSERT_NE(orig, rec.frames[f].samples.end()) << "frame " << f;
            // Poses pass through OpenXR's floats: a few tenths of a micrometre at 2 m.
            EXPECT_LT(glm::length(live.pose.position - orig->pose.position), 1e-6);
            EXPECT_GT(std::abs(glm::dot(live.pose.rotation, orig->pose.rotation)), 1.0 - 1e-12);
            EXPECT_EQ(live.trigger, orig->trigger) << "frame " << f;
        }
    }
    EXPECT_NE(std::find(log.begin(), log.end(), "controllers: /interaction_profiles/htc/vive_controller"), log.end());
}

// A device that drops out for a while has no samples then and comes back; nothing breaks.
TEST_F(XrSession, ADeviceDroppingOutIsUntrackedThenBack) {
    Recording rec = simulate(SimScript::Arms, SimulatedBody{}, 8).recording;
    const int gone = rec.frames[0].samples[0].device;
    int removed = 0;
    for (size_t f = 100; f < 300; ++f) {
        auto& s = rec.frames[f].samples;
        const auto before = s.size();
        s.erase(std::remove_if(s.begin(), s.end(), [&](const DeviceSample& x) { return x.device == gone; }), s.end());
        removed += static_cast<int>(before - s.size());
    }
    ASSERT_GT(removed, 150);
    const std::vector<Frame> frames = play(rec);
    ASSERT_EQ(frames.size(), rec.frames.size());
    size_t liveRows = 0, recordedRows = 0;
    for (size_t f = 0; f < frames.size(); ++f) {
        liveRows += frames[f].samples.size();
        recordedRows += rec.frames[f].samples.size();
    }
    EXPECT_EQ(liveRows, recordedRows);
}

TEST_F(XrSession, NoRuntimeIsAnXrFailureNamingTheCall) {
    useSimulatorRuntime(dir / "validation.txt");
    const testing_support::ScopedEnv noRuntime("XR_RUNTIME_JSON", path("nowhere.json"));
    try {
        xr::Program program({});
        FAIL() << "an instance without a runtime";
    } catch (const xr::XrFailure& e) {
        EXPECT_EQ(e.result(), XR_ERROR_RUNTIME_UNAVAILABLE) << e.what();
        // The first call that needs a runtime is the extension query before xrCreateInstance.
        EXPECT_EQ(std::string(e.what()),
                  "XrResult failure [XR_ERROR_RUNTIME_UNAVAILABLE] Origin: xrEnumerateInstanceExtensionProperties");
    }
}

TEST_F(XrSession, CheckNamesResultAndOrigin) {
    EXPECT_EQ(xr::check(XR_SESSION_NOT_FOCUSED, "xrSyncActions"), XR_SESSION_NOT_FOCUSED);
    try {
        xr::check(XR_ERROR_SESSION_NOT_RUNNING, "xrWaitFrame");
        FAIL();
    } catch (const xr::XrFailure& e) {
        EXPECT_STREQ(e.what(), "XrResult failure [XR_ERROR_SESSION_NOT_RUNNING] Origin: xrWaitFrame");
    }
}

}  // namespace
}  // namespace fa
