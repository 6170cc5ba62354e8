#pragma once
// Is a live OpenXR runtime there, with a headset? The main job's first question (cli.md: "On a
// live OpenXR runtime it runs in the headset ...; with no runtime it runs in a desktop window").
// The probe asks the Khronos loader only where a runtime manifest can be found the way the
// loader finds one on Linux, so that a machine with no runtime (Debian has none) starts at
// once and without the loader's error lines; where there is one, it creates an instance, asks
// for the head-mounted system and destroys the instance again.
#include <filesystem>
#include <optional>
#include <string>

namespace fa::xr {

struct RuntimeProbe {
    bool headset = false;  // a runtime with a head-mounted system, XR_KHR_vulkan_enable2 and trackers
    std::string runtime;   // the runtime's name, where an instance was made
    std::string reason;    // why not, for the line the main job prints: "no OpenXR runtime is installed"
};

// The active runtime's manifest as the loader looks for it on Linux: XR_RUNTIME_JSON, then
// openxr/1/active_runtime.<arch>.json or active_runtime.json under $XDG_CONFIG_HOME (~/.config), each of $XDG_CONFIG_DIRS
// (/etc/xdg), and /etc. None when there is none.
std::optional<std::filesystem::path> activeRuntimeManifest();

RuntimeProbe probeRuntime();

}  // namespace fa::xr
