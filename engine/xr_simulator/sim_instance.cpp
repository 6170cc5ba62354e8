// Instance, system, paths, view configurations and the event queue of the simulator runtime.
#include <openxr/openxr_reflection.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string_view>
#include <vector>

#include "sim_functions.h"

namespace fa::xrsim {
namespace {

struct ExtensionOffer {
    const char* name;
    uint32_t version;
};

// XR_EXT_debug_utils is the loader's own: it offers it whatever the runtime does.
constexpr ExtensionOffer kExtensions[] = {
    {XR_MND_HEADLESS_EXTENSION_NAME, XR_MND_headless_SPEC_VERSION},
    {XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME, XR_HTCX_vive_tracker_interaction_SPEC_VERSION},
    {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_vulkan_enable2_SPEC_VERSION},
    {XR_KHR_VULKAN_ENABLE_EXTENSION_NAME, XR_KHR_vulkan_enable_SPEC_VERSION},
    {XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME, XR_KHR_composition_layer_depth_SPEC_VERSION},
};

// The two-call idiom of the spec (§2.11): count first, then fill.
template <class T, class Fill>
XrResult twoCall(uint32_t capacity, uint32_t* count, T* out, uint32_t available, Fill fill) {
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = available;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < available) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!out) return XR_ERROR_VALIDATION_FAILURE;
    for (uint32_t i = 0; i < available; ++i) fill(out[i], i);
    return XR_SUCCESS;
}

// Path rules of the spec (§6.1): lower case letters, digits, '-', '_', '.', separated by single
// '/', starting with '/', not ending with one, no "." or ".." elements.
bool wellFormedPath(std::string_view p) {
    if (p.size() < 2 || p.size() >= XR_MAX_PATH_LENGTH || p.front() != '/' || p.back() == '/') return false;
    size_t start = 1;
    while (start <= p.size()) {
        size_t end = p.find('/', start);
        if (end == std::string_view::npos) end = p.size();
        const std::string_view element = p.substr(start, end - start);
        if (element.empty() || element == "." || element == "..") return false;
        for (char c : element)
            if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.')) return false;
        start = end + 1;
    }
    return true;
}

Instance* findInstance(XrInstance handle) { return runtime().instances.find(handle); }

void recommendedViewSize(const std::string& view, uint32_t& out_width, uint32_t& out_height) {
    out_width = 320;
    out_height = 360;
    if (!view.empty()) {
        unsigned w = 0, h = 0;
        if (std::sscanf(view.c_str(), "%ux%u", &w, &h) == 2 && w > 0 && h > 0 && w <= 8192 && h <= 8192) {
            out_width = w;
            out_height = h;
        } else {
            logLine("FITTED_AVATARS_SIM_VIEW '" + view + "' is not WxH; using 320x360");
        }
    }
}

// FITTED_AVATARS_SIM_TRACKERS=none: a runtime without the trackers extension, as many are,
// so that the application's answer to one can be tried; FITTED_AVATARS_SIM_DEPTH=none the same
// for XR_KHR_composition_layer_depth.
std::vector<ExtensionOffer> offeredExtensions(const SimEnvironment& env) {
    std::vector<ExtensionOffer> offers(std::begin(kExtensions), std::end(kExtensions));
    auto withhold = [&](const std::string& value, const char* extension) {
        if (value == "none")
            std::erase_if(offers, [&](const ExtensionOffer& e) { return std::string_view(e.name) == extension; });
    };
    withhold(env.trackers, XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME);
    withhold(env.depth, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME);
    return offers;
}

// The enumerant's name as the headers spell it (XR_LIST_ENUM_*), or null for a value they do
// not list: one switch per enum, from one case macro.
#define FA_XRSIM_NAME_CASE(n, v) \
    case n: return #n;
const char* enumName(XrResult value) {
    switch (value) {
        XR_LIST_ENUM_XrResult(FA_XRSIM_NAME_CASE) default: return nullptr;
    }
}
const char* enumName(XrStructureType value) {
    switch (value) {
        XR_LIST_ENUM_XrStructureType(FA_XRSIM_NAME_CASE) default: return nullptr;
    }
}
#undef FA_XRSIM_NAME_CASE

}  // namespace

XrResult XRAPI_CALL xrEnumerateInstanceExtensionProperties(const char* layerName, uint32_t capacity, uint32_t* count,
                                                           XrExtensionProperties* properties) {
    if (layerName && *layerName) return XR_ERROR_API_LAYER_NOT_PRESENT;
    const std::vector<ExtensionOffer> offers = offeredExtensions(readSimEnvironment());
    return twoCall(capacity, count, properties, static_cast<uint32_t>(offers.size()),
                   [&](XrExtensionProperties& p, uint32_t i) {
                       std::snprintf(p.extensionName, sizeof p.extensionName, "%s", offers[i].name);
                       p.extensionVersion = offers[i].version;
                   });
}

XrResult XRAPI_CALL xrEnumerateApiLayerProperties(uint32_t, uint32_t* count, XrApiLayerProperties*) {
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = 0;
    return XR_SUCCESS;
}

namespace {

// The extensions the application enabled, each one this runtime offers.
XrResult enableExtensions(const XrInstanceCreateInfo& info, const std::vector<ExtensionOffer>& offers,
                          Instance& instance) {
    for (uint32_t i = 0; i < info.enabledExtensionCount; ++i) {
        const std::string_view name = info.enabledExtensionNames[i];
        const bool known = std::any_of(offers.begin(), offers.end(),
                                       [&](const ExtensionOffer& e) { return name == e.name; });
        if (!known) return XR_ERROR_EXTENSION_NOT_PRESENT;
        if (name == XR_MND_HEADLESS_EXTENSION_NAME) instance.headlessEnabled = true;
        if (name == XR_HTCX_VIVE_TRACKER_INTERACTION_EXTENSION_NAME) instance.trackersEnabled = true;
        if (name == XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME) instance.vulkanEnabled = true;
        if (name == XR_KHR_VULKAN_ENABLE_EXTENSION_NAME) instance.vulkan1Enabled = true;
        if (name == XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME) instance.depthEnabled = true;
    }
    return XR_SUCCESS;
}

// A count of frames from the variable NAME, 1 or more, into `frames`; unset keeps the default.
// False, with the variable named on stderr, where it is not one.
bool wholeFrames(const char* name, const std::string& value, int& frames) {
    if (value.empty()) return true;
    char* end = nullptr;
    const long n = std::strtol(value.c_str(), &end, 10);
    if (end == value.c_str() || *end || n < 1 || n > 1'000'000) {
        logLine(std::string(name) + " '" + value + "' is not a whole number of frames, 1 or more");
        return false;
    }
    frames = static_cast<int>(n);
    return true;
}

// The instance's own values of the environment (its view size, frames, pace, spaces, formats and
// controllers): false, with the variable named on stderr, where one is wrong.
bool takeEnvironment(const SimEnvironment& env, Instance& instance) {
    recommendedViewSize(env.view, instance.viewWidth, instance.viewHeight);
    instance.framesDir = env.frames;
    if (!wholeFrames("FITTED_AVATARS_SIM_FRAMES_EVERY", env.framesEvery, instance.framesEvery)) return false;
    if (!wholeFrames("FITTED_AVATARS_SIM_RENDER_EVERY", env.renderEvery, instance.renderEvery)) return false;
    if (env.pace == "fast") instance.pacing = Pacing::Fast;
    else if (env.pace == "irregular") instance.pacing = Pacing::Irregular;
    else if (!env.pace.empty() && env.pace != "realtime") {
        logLine("FITTED_AVATARS_SIM_PACE '" + env.pace + "' is not fast, irregular or realtime");
        return false;
    }
    // Two more ways a runtime may differ (for tests): no STAGE space, and the swapchain
    // formats in another order of preference.
    auto oneWord = [](const char* variable, const std::string& value, std::string_view word, bool& out_set) {
        if (value.empty()) return true;
        if (value != word) {
            logLine(std::string(variable) + " '" + value + "' is not " + std::string(word));
            return false;
        }
        out_set = true;
        return true;
    };
    if (!oneWord("FITTED_AVATARS_SIM_SPACES", env.spaces, "local", instance.noStage) ||
        !oneWord("FITTED_AVATARS_SIM_FORMATS", env.formats, "reversed", instance.formatsReversed))
        return false;
    // FITTED_AVATARS_SIM_CONTROLLER=PROFILE: the controllers are of that one kind, as on a
    // runtime that binds only its own controllers' profile (a Windows Mixed Reality headset).
    if (const std::string& only = env.controller; !only.empty()) {
        if (!isHandProfile(only)) {
            logLine("FITTED_AVATARS_SIM_CONTROLLER '" + only +
                    "' is not a hand controller's interaction profile of the core specification");
            return false;
        }
        instance.onlyHandProfile = only;
    }
    return true;
}

// The three trackers' paths: a persistent path of the kind SteamVR gives, and the role's.
void nameTrackers(Instance& instance) {
    for (int t = 0; t < 3; ++t) {
        const UserPath role = static_cast<UserPath>(static_cast<int>(UserPath::Waist) + t);
        // A persistent path of the kind SteamVR gives (/devices/htc/vive_trackerLHR-...), made
        // from the recording's id, which may hold characters a path may not.
        std::string serial;
        for (char c : instance.playback->deviceIds[static_cast<int>(role)]) {
            const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            serial += ((l >= 'a' && l <= 'z') || (l >= '0' && l <= '9') || l == '-' || l == '_') ? l : '_';
        }
        XrViveTrackerPathsHTCX& paths = instance.trackerPaths[t];
        paths.type = XR_TYPE_VIVE_TRACKER_PATHS_HTCX;
        paths.next = nullptr;
        paths.persistentPath = instance.path("/devices/htc/vive_tracker" + serial);
        paths.rolePath = instance.path(userPathText(role));
    }
}

}  // namespace

XrResult XRAPI_CALL xrCreateInstance(const XrInstanceCreateInfo* info, XrInstance* out) {
    if (!info || !out || info->type != XR_TYPE_INSTANCE_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (XR_VERSION_MAJOR(info->applicationInfo.apiVersion) != 1) return XR_ERROR_API_VERSION_UNSUPPORTED;
    if (info->enabledApiLayerCount > 0) return XR_ERROR_API_LAYER_NOT_PRESENT;
    auto instance = std::make_unique<Instance>();
    const SimEnvironment env = readSimEnvironment();
    const std::vector<ExtensionOffer> offers = offeredExtensions(env);
    if (const XrResult r = enableExtensions(*info, offers, *instance); XR_FAILED(r)) return r;
    if (!takeEnvironment(env, *instance)) return XR_ERROR_INITIALIZATION_FAILED;
    // The recording is read here, not at session start, so that a bad file fails as early as
    // possible, with the runtime's reason on stderr.
    try {
        instance->playback = std::make_shared<const Playback>(loadPlayback(env));
    } catch (const std::exception& e) {
        logLine(e.what());
        return XR_ERROR_RUNTIME_FAILURE;
    }
    const Playback& playback = *instance->playback;
    logLine(std::to_string(playback.frames.size()) + " frames to play, " +
            (instance->pacing == Pacing::Fast        ? "fast"
                                     : instance->pacing == Pacing::Irregular ? "fast with irregular frames"
                                                                             : "in real time") + "; " + playback.roleRule);
    nameTrackers(*instance);
    std::lock_guard guard(runtime().lock);
    *out = toHandle<XrInstance>(runtime().instances.add(std::move(instance)));
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrDestroyInstance(XrInstance handle) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = findInstance(handle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    // Destroying an instance destroys its children (spec §4.3).
    for (auto it = runtime().spaces.objects.begin(); it != runtime().spaces.objects.end();)
        it = it->second->session->instance == instance ? runtime().spaces.objects.erase(it) : std::next(it);
    if (instance->session) {
        destroySwapchains(*instance->session);
        unbindVulkan(*instance->session);
        runtime().sessions.remove(instance->session);
    }
    for (ActionSet* set : instance->actionSets) {
        for (Action* a : set->actions) runtime().actions.remove(a);
        runtime().actionSets.remove(set);
    }
    runtime().instances.remove(handle);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrGetInstanceProperties(XrInstance handle, XrInstanceProperties* properties) {
    std::lock_guard guard(runtime().lock);
    if (!findInstance(handle)) return XR_ERROR_HANDLE_INVALID;
    if (!properties || properties->type != XR_TYPE_INSTANCE_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
    properties->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
    std::snprintf(properties->runtimeName, sizeof properties->runtimeName, "fitted-avatars simulator");
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrResultToString(XrInstance, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]) {
    if (const char* name = enumName(value)) std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "%s", name);
    else std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "XR_%s_%d", value < 0 ? "UNKNOWN_FAILURE" : "UNKNOWN_SUCCESS",
                       static_cast<int>(value));
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrStructureTypeToString(XrInstance, XrStructureType value, char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
    if (const char* name = enumName(value)) std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "%s", name);
    else std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "XR_UNKNOWN_STRUCTURE_TYPE_%d", static_cast<int>(value));
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrPollEvent(XrInstance handle, XrEventDataBuffer* event) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = findInstance(handle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    if (!event || event->type != XR_TYPE_EVENT_DATA_BUFFER) return XR_ERROR_VALIDATION_FAILURE;
    if (instance->events.empty()) return XR_EVENT_UNAVAILABLE;
    *event = instance->events.front();
    instance->events.pop_front();
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrStringToPath(XrInstance handle, const char* text, XrPath* path) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = findInstance(handle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    if (!text || !path) return XR_ERROR_VALIDATION_FAILURE;
    if (!wellFormedPath(text)) return XR_ERROR_PATH_FORMAT_INVALID;
    *path = instance->path(text);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrPathToString(XrInstance handle, XrPath path, uint32_t capacity, uint32_t* count, char* buffer) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = findInstance(handle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    if (path == XR_NULL_PATH || path >= instance->paths.size()) return XR_ERROR_PATH_INVALID;
    const std::string& text = instance->paths[path];
    return twoCall(capacity, count, buffer, static_cast<uint32_t>(text.size() + 1),
                   [&](char& c, uint32_t i) { c = i < text.size() ? text[i] : '\0'; });
}

XrResult XRAPI_CALL xrGetSystem(XrInstance handle, const XrSystemGetInfo* info, XrSystemId* systemId) {
    std::lock_guard guard(runtime().lock);
    if (!findInstance(handle)) return XR_ERROR_HANDLE_INVALID;
    if (!info || !systemId || info->type != XR_TYPE_SYSTEM_GET_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY) return XR_ERROR_FORM_FACTOR_UNSUPPORTED;
    *systemId = kSystemId;
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrGetSystemProperties(XrInstance handle, XrSystemId systemId, XrSystemProperties* properties) {
    std::lock_guard guard(runtime().lock);
    if (!findInstance(handle)) return XR_ERROR_HANDLE_INVALID;
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (!properties || properties->type != XR_TYPE_SYSTEM_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
    properties->systemId = kSystemId;
    properties->vendorId = 0;
    std::snprintf(properties->systemName, sizeof properties->systemName, "fitted-avatars simulated room");
    properties->graphicsProperties = {2048, 2048, 16};
    properties->trackingProperties = {XR_TRUE, XR_TRUE};
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrEnumerateEnvironmentBlendModes(XrInstance handle, XrSystemId systemId, XrViewConfigurationType type,
                                                     uint32_t capacity, uint32_t* count, XrEnvironmentBlendMode* modes) {
    std::lock_guard guard(runtime().lock);
    if (!findInstance(handle)) return XR_ERROR_HANDLE_INVALID;
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    return twoCall(capacity, count, modes, 1,
                   [](XrEnvironmentBlendMode& m, uint32_t) { m = XR_ENVIRONMENT_BLEND_MODE_OPAQUE; });
}

XrResult XRAPI_CALL xrEnumerateViewConfigurations(XrInstance handle, XrSystemId systemId, uint32_t capacity,
                                                  uint32_t* count, XrViewConfigurationType* types) {
    std::lock_guard guard(runtime().lock);
    if (!findInstance(handle)) return XR_ERROR_HANDLE_INVALID;
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    return twoCall(capacity, count, types, 1,
                   [](XrViewConfigurationType& t, uint32_t) { t = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO; });
}

XrResult XRAPI_CALL xrGetViewConfigurationProperties(XrInstance handle, XrSystemId systemId,
                                                     XrViewConfigurationType type,
                                                     XrViewConfigurationProperties* properties) {
    std::lock_guard guard(runtime().lock);
    if (!findInstance(handle)) return XR_ERROR_HANDLE_INVALID;
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    if (!properties || properties->type != XR_TYPE_VIEW_CONFIGURATION_PROPERTIES) return XR_ERROR_VALIDATION_FAILURE;
    properties->viewConfigurationType = type;
    properties->fovMutable = XR_FALSE;
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrEnumerateViewConfigurationViews(XrInstance handle, XrSystemId systemId,
                                                      XrViewConfigurationType type, uint32_t capacity,
                                                      uint32_t* count, XrViewConfigurationView* views) {
    std::lock_guard guard(runtime().lock);
    if (!findInstance(handle)) return XR_ERROR_HANDLE_INVALID;
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    const Instance* instance = findInstance(handle);
    const uint32_t width = instance->viewWidth, height = instance->viewHeight;
    return twoCall(capacity, count, views, 2, [&](XrViewConfigurationView& v, uint32_t) {
        v.recommendedImageRectWidth = width;
        v.recommendedImageRectHeight = height;
        v.maxImageRectWidth = std::max(width, 2048u);
        v.maxImageRectHeight = std::max(height, 2048u);
        v.recommendedSwapchainSampleCount = 1;
        v.maxSwapchainSampleCount = 1;
    });
}

XrResult XRAPI_CALL xrEnumerateViveTrackerPathsHTCX(XrInstance handle, uint32_t capacity, uint32_t* count,
                                                    XrViveTrackerPathsHTCX* paths) {
    std::lock_guard guard(runtime().lock);
    Instance* instance = findInstance(handle);
    if (!instance) return XR_ERROR_HANDLE_INVALID;
    return twoCall(capacity, count, paths, 3, [&](XrViveTrackerPathsHTCX& p, uint32_t i) {
        p.persistentPath = instance->trackerPaths[i].persistentPath;
        p.rolePath = instance->trackerPaths[i].rolePath;
    });
}

}  // namespace fa::xrsim
