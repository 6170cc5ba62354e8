#pragma once
// Running OpenXR tests through the real Khronos loader, with the simulator runtime the build
// made (FA_XR_SIMULATOR_MANIFEST) and the core validation layer stacked on it. The layer does
// not call XR_EXT_debug_utils messengers in Debian's 1.0.20, so what it finds is taken from its
// text log (XR_CORE_VALIDATION_FILE_NAME), which it writes and flushes at once; a test fails
// on any line there. xr_runtime_test's ValidationLayerIsListening shows that this can fail.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "recording.h"
#include "test_support.h"

namespace fa::testing_support {

// The environment a process needs before its first xrCreateInstance (the loader and the layer
// read it then). `recording` empty: the simulator's built-in simulated user.
inline void useSimulatorRuntime(const std::filesystem::path& validationLog, const std::string& recording = "",
                                const char* pace = "fast") {
    setenv("XR_RUNTIME_JSON", FA_XR_SIMULATOR_MANIFEST, 1);
    setenv("XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation", 1);
    setenv("XR_CORE_VALIDATION_EXPORT_TYPE", "text", 1);
    setenv("XR_CORE_VALIDATION_FILE_NAME", validationLog.c_str(), 1);
    setenv("FITTED_AVATARS_SIM_PACE", pace, 1);
    if (recording.empty()) unsetenv("FITTED_AVATARS_SIM_RECORDING");
    else setenv("FITTED_AVATARS_SIM_RECORDING", recording.c_str(), 1);
}

// What the validation layer wrote; "" when it found nothing (or wrote no file).
inline std::string validationMessages(const std::filesystem::path& validationLog) {
    std::ifstream in(validationLog);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The lines of `text` that begin with `prefix`: the runtime, the layer and the loader write
// lines of their own to stderr beside ours.
inline std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    std::vector<std::string> found;
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) found.push_back(line);
    return found;
}

// No line in the validation layer's log, and no warning or error the loader printed on a
// program's stdout (`out`) or stderr (`err`).
inline void expectNoXrValidationMessages(const std::filesystem::path& validationLog, const std::string& out,
                                         const std::string& err) {
    EXPECT_EQ(validationMessages(validationLog), "");
    for (const std::string* text : {&out, &err})
        for (const char* prefix : {"OpenXR WARNING", "OpenXR ERROR"})
            EXPECT_TRUE(linesStartingWith(*text, prefix).empty()) << *text;
}

// Six devices standing still as a person would in front of the HMD (which faces -Z), in a
// shuffled device order, `frames` frames 1/90 s apart. The right controller's trigger is held
// from frame 3 to 5; the left foot's tracker has no row at frame 4.
inline Recording standingRecording(int frames) {
    Recording rec;
    rec.metadata = {{"source", "xr_test_support standingRecording"}};
    rec.devices = {{"wand-2", DeviceKind::Controller}, {"puck-1", DeviceKind::Tracker}, {"hmd-0", DeviceKind::Hmd},
                   {"wand-1", DeviceKind::Controller}, {"puck-3", DeviceKind::Tracker}, {"puck-2", DeviceKind::Tracker}};
    // Where each device of rec.devices stands: right hand, waist, head, left hand, left foot, right foot.
    const Vec3 at[6] = {{0.3, 1.0, -0.1}, {0.0, 1.0, 0.1}, {0.0, 1.6, 0.0},
                        {-0.3, 1.0, -0.1}, {-0.1, 0.1, 0.0}, {0.1, 0.1, 0.0}};
    for (int f = 0; f < frames; ++f) {
        Frame frame;
        frame.time = 0.5 + f / 90.0;
        for (int d = 0; d < 6; ++d) {
            if (d == 4 && f == 4) continue;
            DeviceSample s;
            s.device = d;
            // Each frame moves a little, so that a pose says which frame it came from.
            s.pose.position = at[d] + Vec3(0.001 * f, 0, 0);
            s.pose.rotation = glm::normalize(Quat(1.0, 0.0, 0.01 * d, 0.0));
            s.trigger = d == 0 && f >= 3 && f <= 5;
            frame.samples.push_back(s);
        }
        rec.frames.push_back(frame);
    }
    return rec;
}

}  // namespace fa::testing_support
