#include "xr_runtime_probe.h"

#include <openxr/openxr.h>

#include <cstring>
#include <sstream>
#include <vector>

namespace fa::xr {
namespace {

std::string resultName(XrInstance instance, XrResult r) {
    char name[XR_MAX_RESULT_STRING_SIZE] = {};
    if (instance != XR_NULL_HANDLE && XR_SUCCEEDED(xrResultToString(instance, r, name))) return name;
    return "XrResult " + std::to_string(static_cast<int>(r));
}

}  // namespace

std::optional<std::filesystem::path> activeRuntimeManifest(const LoaderSearch& search) {
    namespace fs = std::filesystem;
    std::error_code ec;
    // XR_RUNTIME_JSON names the runtime outright: the loader tries nothing else, so neither do we.
    if (!search.runtimeJson.empty()) return fs::path(search.runtimeJson);
    std::vector<fs::path> dirs;
    if (!search.configHome.empty()) dirs.emplace_back(search.configHome);
    else if (!search.home.empty()) dirs.push_back(fs::path(search.home) / ".config");
    std::stringstream configDirs(search.configDirs.empty() ? std::string("/etc/xdg") : search.configDirs);
    for (std::string dir; std::getline(configDirs, dir, ':');)
        if (!dir.empty()) dirs.emplace_back(dir);
    dirs.emplace_back("/etc");
    // Newer loaders look for the architecture's own name first in each folder.
#if defined(__x86_64__)
    const char* arch = "active_runtime.x86_64.json";
#elif defined(__aarch64__)
    const char* arch = "active_runtime.aarch64.json";
#elif defined(__i386__)
    const char* arch = "active_runtime.i686.json";
#else
    const char* arch = nullptr;
#endif
    for (const fs::path& dir : dirs) {
        const fs::path folder = dir / "openxr" / "1";
        if (arch && fs::exists(folder / arch, ec)) return folder / arch;
        if (fs::exists(folder / "active_runtime.json", ec)) return folder / "active_runtime.json";
    }
    return std::nullopt;
}

RuntimeProbe probeRuntime(const LoaderSearch& search) {
    RuntimeProbe probe;
    const std::optional<std::filesystem::path> manifest = activeRuntimeManifest(search);
    if (!manifest) {
        probe.reason = "no OpenXR runtime is installed (no XR_RUNTIME_JSON, no openxr/1/active_runtime.json)";
        return probe;
    }
    // The session needs XR_KHR_vulkan_enable2 to draw for the eyes: a runtime without it is not
    // taken, rather than started and refused.
    uint32_t count = 0;
    bool vulkan = false, trackers = false;
    if (XR_SUCCEEDED(xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr))) {
        std::vector<XrExtensionProperties> extensions(count, {XR_TYPE_EXTENSION_PROPERTIES});
        if (XR_SUCCEEDED(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, extensions.data())))
            for (const XrExtensionProperties& e : extensions)
            {
                vulkan = vulkan || std::strcmp(e.extensionName, "XR_KHR_vulkan_enable2") == 0;
                trackers = trackers || std::strcmp(e.extensionName, "XR_HTCX_vive_tracker_interaction") == 0;
            }
    }
    XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
    std::strncpy(info.applicationInfo.applicationName, "fitted-avatars probe", XR_MAX_APPLICATION_NAME_SIZE - 1);
    info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
    XrInstance instance = XR_NULL_HANDLE;
    if (const XrResult r = xrCreateInstance(&info, &instance); XR_FAILED(r)) {
        probe.reason = "the OpenXR runtime of " + manifest->string() + " could not be started (" +
                       resultName(XR_NULL_HANDLE, r) + ")";
        return probe;
    }
    XrInstanceProperties properties{XR_TYPE_INSTANCE_PROPERTIES};
    if (XR_SUCCEEDED(xrGetInstanceProperties(instance, &properties))) probe.runtime = properties.runtimeName;
    XrSystemGetInfo system{XR_TYPE_SYSTEM_GET_INFO};
    system.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
    XrSystemId id = XR_NULL_SYSTEM_ID;
    if (const XrResult r = xrGetSystem(instance, &system, &id); XR_FAILED(r)) {
        probe.reason = "the OpenXR runtime '" + probe.runtime + "' has no headset (" + resultName(instance, r) +
                       (r == XR_ERROR_FORM_FACTOR_UNAVAILABLE ? ": is it connected and on?" : "") + ")";
    } else if (!vulkan) {
        probe.reason = "the OpenXR runtime '" + probe.runtime + "' offers no XR_KHR_vulkan_enable2, which the "
                       "headset session draws through";
    } else if (!trackers) {
        // Calibration needs the waist and feet trackers (the session refuses without them).
        probe.reason = "the OpenXR runtime '" + probe.runtime + "' offers no XR_HTCX_vive_tracker_interaction, "
                       "and calibration needs the three body trackers";
    } else {
        probe.headset = true;
    }
    xrDestroyInstance(instance);
    return probe;
}

}  // namespace fa::xr
