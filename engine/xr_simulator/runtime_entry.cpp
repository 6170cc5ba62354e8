// The runtime's face to the loader: negotiation, xrGetInstanceProcAddr, and the little the
// other files share (the lock, the log, pose conversion).
#include <cstdio>
#include <cstring>
#include <string_view>

#include "loader_negotiation.h"
#include "sim_functions.h"
#include "vk_check.h"

namespace fa::xrsim {

Runtime& runtime() {
    static Runtime r;
    return r;
}

void logLine(const std::string& text) { std::fprintf(stderr, "fitted-avatars simulator: %s\n", text.c_str()); }

XrResult vulkanFailure(VkResult result, const char* origin) {
    logLine(std::string("VkResult failure [") + render::vkResultName(result) + "] Origin: " + origin);
    return XR_ERROR_RUNTIME_FAILURE;
}

Pose poseFromXr(const XrPosef& p) {
    return {Vec3(p.position.x, p.position.y, p.position.z),
            glm::normalize(Quat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z))};
}

XrPosef poseToXr(const Pose& p) {
    XrPosef out;
    out.position = {static_cast<float>(p.position.x), static_cast<float>(p.position.y),
                    static_cast<float>(p.position.z)};
    out.orientation = {static_cast<float>(p.rotation.x), static_cast<float>(p.rotation.y),
                       static_cast<float>(p.rotation.z), static_cast<float>(p.rotation.w)};
    return out;
}

XrPath Instance::path(const std::string& text) {
    auto it = pathIds.find(text);
    if (it != pathIds.end()) return it->second;
    paths.push_back(text);
    const XrPath id = paths.size() - 1;
    pathIds.emplace(text, id);
    return id;
}

void Instance::queue(const void* event, size_t size) {
    XrEventDataBuffer buffer{};
    std::memcpy(&buffer, event, size);
    events.push_back(buffer);
}

namespace {

struct Entry {
    std::string_view name;
    PFN_xrVoidFunction function;
};

#define FA_XRSIM_ENTRY(name) Entry{#name, reinterpret_cast<PFN_xrVoidFunction>(&fa::xrsim::name)}

// Functions that need no instance (the loader asks for these with XR_NULL_HANDLE).
const Entry kGlobal[] = {
    FA_XRSIM_ENTRY(xrEnumerateInstanceExtensionProperties),
    FA_XRSIM_ENTRY(xrEnumerateApiLayerProperties),
    FA_XRSIM_ENTRY(xrCreateInstance),
};

const Entry kInstance[] = {
    FA_XRSIM_ENTRY(xrGetInstanceProcAddr),
    FA_XRSIM_ENTRY(xrDestroyInstance),
    FA_XRSIM_ENTRY(xrGetInstanceProperties),
    FA_XRSIM_ENTRY(xrResultToString),
    FA_XRSIM_ENTRY(xrStructureTypeToString),
    FA_XRSIM_ENTRY(xrPollEvent),
    FA_XRSIM_ENTRY(xrStringToPath),
    FA_XRSIM_ENTRY(xrPathToString),
    FA_XRSIM_ENTRY(xrGetSystem),
    FA_XRSIM_ENTRY(xrGetSystemProperties),
    FA_XRSIM_ENTRY(xrEnumerateEnvironmentBlendModes),
    FA_XRSIM_ENTRY(xrEnumerateViewConfigurations),
    FA_XRSIM_ENTRY(xrGetViewConfigurationProperties),
    FA_XRSIM_ENTRY(xrEnumerateViewConfigurationViews),
    FA_XRSIM_ENTRY(xrCreateSession),
    FA_XRSIM_ENTRY(xrDestroySession),
    FA_XRSIM_ENTRY(xrBeginSession),
    FA_XRSIM_ENTRY(xrEndSession),
    FA_XRSIM_ENTRY(xrRequestExitSession),
    FA_XRSIM_ENTRY(xrWaitFrame),
    FA_XRSIM_ENTRY(xrBeginFrame),
    FA_XRSIM_ENTRY(xrEndFrame),
    FA_XRSIM_ENTRY(xrEnumerateSwapchainFormats),
    FA_XRSIM_ENTRY(xrCreateSwapchain),
    FA_XRSIM_ENTRY(xrDestroySwapchain),
    FA_XRSIM_ENTRY(xrEnumerateSwapchainImages),
    FA_XRSIM_ENTRY(xrAcquireSwapchainImage),
    FA_XRSIM_ENTRY(xrWaitSwapchainImage),
    FA_XRSIM_ENTRY(xrReleaseSwapchainImage),
    FA_XRSIM_ENTRY(xrEnumerateReferenceSpaces),
    FA_XRSIM_ENTRY(xrCreateReferenceSpace),
    FA_XRSIM_ENTRY(xrGetReferenceSpaceBoundsRect),
    FA_XRSIM_ENTRY(xrCreateActionSpace),
    FA_XRSIM_ENTRY(xrDestroySpace),
    FA_XRSIM_ENTRY(xrLocateSpace),
    FA_XRSIM_ENTRY(xrLocateViews),
    FA_XRSIM_ENTRY(xrCreateActionSet),
    FA_XRSIM_ENTRY(xrDestroyActionSet),
    FA_XRSIM_ENTRY(xrCreateAction),
    FA_XRSIM_ENTRY(xrDestroyAction),
    FA_XRSIM_ENTRY(xrSuggestInteractionProfileBindings),
    FA_XRSIM_ENTRY(xrAttachSessionActionSets),
    FA_XRSIM_ENTRY(xrGetCurrentInteractionProfile),
    FA_XRSIM_ENTRY(xrSyncActions),
    FA_XRSIM_ENTRY(xrGetActionStateBoolean),
    FA_XRSIM_ENTRY(xrGetActionStateFloat),
    FA_XRSIM_ENTRY(xrGetActionStatePose),
    FA_XRSIM_ENTRY(xrGetActionStateVector2f),
    FA_XRSIM_ENTRY(xrEnumerateBoundSourcesForAction),
    FA_XRSIM_ENTRY(xrGetInputSourceLocalizedName),
    FA_XRSIM_ENTRY(xrApplyHapticFeedback),
    FA_XRSIM_ENTRY(xrStopHapticFeedback),
};

// Extension functions are only handed out to an instance that enabled the extension.
const Entry kTrackers[] = {
    FA_XRSIM_ENTRY(xrEnumerateViveTrackerPathsHTCX),
};
const Entry kVulkan[] = {
    FA_XRSIM_ENTRY(xrGetVulkanGraphicsRequirements2KHR),
    FA_XRSIM_ENTRY(xrCreateVulkanInstanceKHR),
    FA_XRSIM_ENTRY(xrGetVulkanGraphicsDevice2KHR),
    FA_XRSIM_ENTRY(xrCreateVulkanDeviceKHR),
};
const Entry kVulkan1[] = {
    FA_XRSIM_ENTRY(xrGetVulkanGraphicsRequirementsKHR),
    FA_XRSIM_ENTRY(xrGetVulkanInstanceExtensionsKHR),
    FA_XRSIM_ENTRY(xrGetVulkanDeviceExtensionsKHR),
    FA_XRSIM_ENTRY(xrGetVulkanGraphicsDeviceKHR),
};

#undef FA_XRSIM_ENTRY

template <size_t N>
PFN_xrVoidFunction lookUp(const Entry (&table)[N], std::string_view name) {
    for (const Entry& e : table)
        if (e.name == name) return e.function;
    return nullptr;
}

}  // namespace

XrResult XRAPI_CALL xrGetInstanceProcAddr(XrInstance instance, const char* name, PFN_xrVoidFunction* function) {
    if (!name || !function) return XR_ERROR_VALIDATION_FAILURE;
    *function = nullptr;
    if (PFN_xrVoidFunction f = lookUp(kGlobal, name)) {
        *function = f;
        return XR_SUCCESS;
    }
    if (instance == XR_NULL_HANDLE) return XR_ERROR_HANDLE_INVALID;
    std::lock_guard guard(runtime().lock);
    const Instance* inst = runtime().instances.find(instance);
    if (!inst) return XR_ERROR_HANDLE_INVALID;
    if (PFN_xrVoidFunction f = lookUp(kInstance, name)) *function = f;
    else if (PFN_xrVoidFunction t = lookUp(kTrackers, name); t && inst->trackersEnabled) *function = t;
    else if (PFN_xrVoidFunction v = lookUp(kVulkan, name); v && inst->vulkanEnabled) *function = v;
    else if (PFN_xrVoidFunction v1 = lookUp(kVulkan1, name); v1 && inst->vulkan1Enabled) *function = v1;
    return *function ? XR_SUCCESS : XR_ERROR_FUNCTION_UNSUPPORTED;
}

namespace {

// The loader's and the runtime's structures are the ones this runtime was built against.
bool negotiationStructsMatch(const XrNegotiateLoaderInfo* loaderInfo, const XrNegotiateRuntimeRequest* runtimeRequest) {
    return loaderInfo && runtimeRequest && loaderInfo->structType == XR_LOADER_INTERFACE_STRUCT_LOADER_INFO &&
           loaderInfo->structVersion == XR_LOADER_INFO_STRUCT_VERSION &&
           loaderInfo->structSize == sizeof(XrNegotiateLoaderInfo) &&
           runtimeRequest->structType == XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST &&
           runtimeRequest->structVersion == XR_RUNTIME_INFO_STRUCT_VERSION &&
           runtimeRequest->structSize == sizeof(XrNegotiateRuntimeRequest);
}

// Interface version 1 and API 1.0 are all this runtime speaks.
bool loaderSpeaksOurVersions(const XrNegotiateLoaderInfo& loaderInfo) {
    return loaderInfo.minInterfaceVersion <= XR_CURRENT_LOADER_RUNTIME_VERSION &&
           loaderInfo.maxInterfaceVersion >= XR_CURRENT_LOADER_RUNTIME_VERSION &&
           XR_VERSION_MAJOR(loaderInfo.minApiVersion) <= 1 && XR_VERSION_MAJOR(loaderInfo.maxApiVersion) >= 1;
}

}  // namespace

}  // namespace fa::xrsim

extern "C" XrResult xrNegotiateLoaderRuntimeInterface(const XrNegotiateLoaderInfo* loaderInfo,
                                                      XrNegotiateRuntimeRequest* runtimeRequest) {
    if (!fa::xrsim::negotiationStructsMatch(loaderInfo, runtimeRequest) ||
        !fa::xrsim::loaderSpeaksOurVersions(*loaderInfo))
        return XR_ERROR_INITIALIZATION_FAILED;
    runtimeRequest->runtimeInterfaceVersion = XR_CURRENT_LOADER_RUNTIME_VERSION;
    runtimeRequest->runtimeApiVersion = XR_MAKE_VERSION(1, 0, XR_VERSION_PATCH(XR_CURRENT_API_VERSION));
    runtimeRequest->getInstanceProcAddr = &fa::xrsim::xrGetInstanceProcAddr;
    return XR_SUCCESS;
}
