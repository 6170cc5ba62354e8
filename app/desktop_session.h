#pragma once
// The guided session in a desktop window with the built-in simulated user (issue 7, "without a
// headset"): the mirror fills the window, the top-view screen sits in its corner, and a panel
// beside them says in large text what to do, with each step's progress. The simulated user
// plays the calibration script in real time; the calibration flow follows it frame by frame
// (RecordingPlayback, the same path `calibrate` takes), so the saved profile is the one
// `calibrate` gives on the session's recording.
//
// Environment, for scripted runs and tests (README, "The desktop session"):
//   FITTED_AVATARS_SIM_PACE=fast           0.2 s of the simulated user per frame, not the clock's
//   FITTED_AVATARS_DESKTOP_EXIT=calibrated close the window a few frames after the profile is saved
//   FITTED_AVATARS_WINDOW=WxH              the window's size (default 1280x720)
//   FA_VULKAN_VALIDATION=1                 the Khronos validation layer on; any message fails the run
#include <filesystem>
#include <optional>
#include <string>

#include "avatar.h"
#include "simulated_body.h"

namespace fa {

struct DesktopSessionOptions {
    std::filesystem::path out;  // recording.csv and profile.json
    std::string avatarName;
    const Avatar* avatar = nullptr;
    SimulatedBody body;
};

// The exit status; nullopt when there is no display to open a window on (the caller then runs
// the session headless). Throws InputError for bad options, render::GpuError when Vulkan fails.
std::optional<int> runDesktopSession(const DesktopSessionOptions& options);

}  // namespace fa
