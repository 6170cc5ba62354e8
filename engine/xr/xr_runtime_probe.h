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

// The loader's own environment variables, which say where it looks for the runtime on Linux; ""
// where one is unset (the loader takes an empty one as unset too). The program reads them with
// its other options (app/app_environment.h); the loader itself reads them again when asked.
struct LoaderSearch {
    std::string runtimeJson;  // XR_RUNTIME_JSON: the runtime's manifest, named outright
    std::string configHome;   // XDG_CONFIG_HOME
    std::string home;         // HOME, for ~/.config where XDG_CONFIG_HOME is unset
    std::string configDirs;   // XDG_CONFIG_DIRS, ':'-separated
};

// The active runtime's manifest as the loader looks for it on Linux: XR_RUNTIME_JSON, then
// openxr/1/active_runtime.<arch>.json or active_runtime.json under $XDG_CONFIG_HOME (~/.config), each of $XDG_CONFIG_DIRS
// (/etc/xdg), and /etc. None when there is none.
std::optional<std::filesystem::path> activeRuntimeManifest(const LoaderSearch& search);

// `search` must be what the loader will read, the process's own environment.
RuntimeProbe probeRuntime(const LoaderSearch& search);

}  // namespace fa::xr
