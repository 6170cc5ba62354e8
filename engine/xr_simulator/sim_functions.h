#pragma once
// Every OpenXR function the simulator implements, under the API's own names in this namespace
// (the target defines XR_NO_PROTOTYPES, so nothing clashes with the loader's). runtime_entry.cpp
// hands them to the loader through xrGetInstanceProcAddr.
#include <openxr/openxr.h>

#include <functional>
#include <vector>

#include "sim_runtime.h"
#include "vk_barrier.h"

namespace fa::xrsim {

// sim_instance.cpp
XrResult XRAPI_CALL xrGetInstanceProcAddr(XrInstance instance, const char* name, PFN_xrVoidFunction* function);
XrResult XRAPI_CALL xrEnumerateInstanceExtensionProperties(const char* layerName, uint32_t capacity, uint32_t* count,
                                                           XrExtensionProperties* properties);
XrResult XRAPI_CALL xrEnumerateApiLayerProperties(uint32_t capacity, uint32_t* count, XrApiLayerProperties* properties);
XrResult XRAPI_CALL xrCreateInstance(const XrInstanceCreateInfo* info, XrInstance* instance);
XrResult XRAPI_CALL xrDestroyInstance(XrInstance instance);
XrResult XRAPI_CALL xrGetInstanceProperties(XrInstance instance, XrInstanceProperties* properties);
XrResult XRAPI_CALL xrResultToString(XrInstance instance, XrResult value, char buffer[XR_MAX_RESULT_STRING_SIZE]);
XrResult XRAPI_CALL xrStructureTypeToString(XrInstance instance, XrStructureType value,
                                            char buffer[XR_MAX_STRUCTURE_NAME_SIZE]);
XrResult XRAPI_CALL xrPollEvent(XrInstance instance, XrEventDataBuffer* event);
XrResult XRAPI_CALL xrStringToPath(XrInstance instance, const char* text, XrPath* path);
XrResult XRAPI_CALL xrPathToString(XrInstance instance, XrPath path, uint32_t capacity, uint32_t* count, char* buffer);
XrResult XRAPI_CALL xrGetSystem(XrInstance instance, const XrSystemGetInfo* info, XrSystemId* systemId);
XrResult XRAPI_CALL xrGetSystemProperties(XrInstance instance, XrSystemId systemId, XrSystemProperties* properties);
XrResult XRAPI_CALL xrEnumerateEnvironmentBlendModes(XrInstance instance, XrSystemId systemId,
                                                     XrViewConfigurationType type, uint32_t capacity,
                                                     uint32_t* count, XrEnvironmentBlendMode* modes);
XrResult XRAPI_CALL xrEnumerateViewConfigurations(XrInstance instance, XrSystemId systemId, uint32_t capacity,
                                                  uint32_t* count, XrViewConfigurationType* types);
XrResult XRAPI_CALL xrGetViewConfigurationProperties(XrInstance instance, XrSystemId systemId,
                                                     XrViewConfigurationType type,
                                                     XrViewConfigurationProperties* properties);
XrResult XRAPI_CALL xrEnumerateViewConfigurationViews(XrInstance instance, XrSystemId systemId,
                                                      XrViewConfigurationType type, uint32_t capacity,
                                                      uint32_t* count, XrViewConfigurationView* views);
XrResult XRAPI_CALL xrEnumerateViveTrackerPathsHTCX(XrInstance instance, uint32_t capacity, uint32_t* count,
                                                    XrViveTrackerPathsHTCX* paths);

// sim_session.cpp
XrResult XRAPI_CALL xrCreateSession(XrInstance instance, const XrSessionCreateInfo* info, XrSession* session);
XrResult XRAPI_CALL xrDestroySession(XrSession session);
XrResult XRAPI_CALL xrBeginSession(XrSession session, const XrSessionBeginInfo* info);
XrResult XRAPI_CALL xrEndSession(XrSession session);
XrResult XRAPI_CALL xrRequestExitSession(XrSession session);
XrResult XRAPI_CALL xrWaitFrame(XrSession session, const XrFrameWaitInfo* info, XrFrameState* state);
XrResult XRAPI_CALL xrBeginFrame(XrSession session, const XrFrameBeginInfo* info);
XrResult XRAPI_CALL xrEndFrame(XrSession session, const XrFrameEndInfo* info);
XrResult XRAPI_CALL xrEnumerateSwapchainFormats(XrSession session, uint32_t capacity, uint32_t* count, int64_t* formats);

// sim_vulkan.cpp (XR_KHR_vulkan_enable2)
XrResult XRAPI_CALL xrGetVulkanGraphicsRequirements2KHR(XrInstance instance, XrSystemId systemId,
                                                        XrGraphicsRequirementsVulkanKHR* requirements);
XrResult XRAPI_CALL xrCreateVulkanInstanceKHR(XrInstance instance, const XrVulkanInstanceCreateInfoKHR* info,
                                              VkInstance* vulkanInstance, VkResult* vulkanResult);
XrResult XRAPI_CALL xrGetVulkanGraphicsDevice2KHR(XrInstance instance, const XrVulkanGraphicsDeviceGetInfoKHR* info,
                                                  VkPhysicalDevice* physicalDevice);
XrResult XRAPI_CALL xrCreateVulkanDeviceKHR(XrInstance instance, const XrVulkanDeviceCreateInfoKHR* info,
                                            VkDevice* vulkanDevice, VkResult* vulkanResult);
// sim_vulkan.cpp (XR_KHR_vulkan_enable: the application creates its Vulkan objects itself)
XrResult XRAPI_CALL xrGetVulkanGraphicsRequirementsKHR(XrInstance instance, XrSystemId systemId,
                                                       XrGraphicsRequirementsVulkanKHR* requirements);
XrResult XRAPI_CALL xrGetVulkanInstanceExtensionsKHR(XrInstance instance, XrSystemId systemId, uint32_t capacity,
                                                     uint32_t* count, char* buffer);
XrResult XRAPI_CALL xrGetVulkanDeviceExtensionsKHR(XrInstance instance, XrSystemId systemId, uint32_t capacity,
                                                   uint32_t* count, char* buffer);
XrResult XRAPI_CALL xrGetVulkanGraphicsDeviceKHR(XrInstance instance, XrSystemId systemId, VkInstance vulkanInstance,
                                                 VkPhysicalDevice* physicalDevice);
// xrCreateSession's graphics binding: XR_SUCCESS and `out_session.graphics` filled when the
// chain holds a valid XrGraphicsBindingVulkanKHR (the same structure for both extensions),
// XR_EVENT_UNAVAILABLE when it holds none.
XrResult bindVulkan(Instance& instance, const void* next, Session& out_session);
// Destroys what bindVulkan made (the swapchains are gone by then).
void unbindVulkan(Session& session);

// sim_swapchain.cpp
XrResult XRAPI_CALL xrCreateSwapchain(XrSession session, const XrSwapchainCreateInfo* info, XrSwapchain* swapchain);
XrResult XRAPI_CALL xrDestroySwapchain(XrSwapchain swapchain);
XrResult XRAPI_CALL xrEnumerateSwapchainImages(XrSwapchain swapchain, uint32_t capacity, uint32_t* count,
                                               XrSwapchainImageBaseHeader* images);
XrResult XRAPI_CALL xrAcquireSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageAcquireInfo* info,
                                            uint32_t* index);
XrResult XRAPI_CALL xrWaitSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageWaitInfo* info);
XrResult XRAPI_CALL xrReleaseSwapchainImage(XrSwapchain swapchain, const XrSwapchainImageReleaseInfo* info);

// xrEndFrame's layers, checked as the spec asks of a runtime (§10.5); then, when
// FITTED_AVATARS_SIM_FRAMES is set and the frame is one to keep, the eye images as PNG.
XrResult submitLayers(Session& session, const XrFrameEndInfo& info);
// Every swapchain of the session, with its images (xrDestroySession, xrDestroyInstance).
void destroySwapchains(Session& session);
Swapchain* findSwapchain(XrSwapchain handle);
// Records commands into a one-time command buffer on the session's queue (the application's:
// it calls the runtime from the thread that submits to it) and waits for them.
XrResult submitAndWait(Session& session, const std::function<void(VkCommandBuffer)>& record);
using render::imageBarrier;  // vk_barrier.h: the renderer's, one way to write a barrier
// A memory type of the device allowed by `allowed` with the `want` properties; UINT32_MAX: none.
uint32_t memoryType(VkPhysicalDevice device, uint32_t allowed, VkMemoryPropertyFlags want);

// sim_layers.cpp

// sim_spaces.cpp
XrResult XRAPI_CALL xrEnumerateReferenceSpaces(XrSession session, uint32_t capacity, uint32_t* count,
                                               XrReferenceSpaceType* spaces);
XrResult XRAPI_CALL xrCreateReferenceSpace(XrSession session, const XrReferenceSpaceCreateInfo* info, XrSpace* space);
XrResult XRAPI_CALL xrGetReferenceSpaceBoundsRect(XrSession session, XrReferenceSpaceType type, XrExtent2Df* bounds);
XrResult XRAPI_CALL xrCreateActionSpace(XrSession session, const XrActionSpaceCreateInfo* info, XrSpace* space);
XrResult XRAPI_CALL xrDestroySpace(XrSpace space);
XrResult XRAPI_CALL xrLocateSpace(XrSpace space, XrSpace baseSpace, XrTime time, XrSpaceLocation* location);
XrResult XRAPI_CALL xrLocateViews(XrSession session, const XrViewLocateInfo* info, XrViewState* state,
                                  uint32_t capacity, uint32_t* count, XrView* views);

// sim_actions.cpp
XrResult XRAPI_CALL xrCreateActionSet(XrInstance instance, const XrActionSetCreateInfo* info, XrActionSet* set);
XrResult XRAPI_CALL xrDestroyActionSet(XrActionSet set);
XrResult XRAPI_CALL xrCreateAction(XrActionSet set, const XrActionCreateInfo* info, XrAction* action);
XrResult XRAPI_CALL xrDestroyAction(XrAction action);
XrResult XRAPI_CALL xrSuggestInteractionProfileBindings(XrInstance instance,
                                                        const XrInteractionProfileSuggestedBinding* suggested);
XrResult XRAPI_CALL xrAttachSessionActionSets(XrSession session, const XrSessionActionSetsAttachInfo* info);
XrResult XRAPI_CALL xrGetCurrentInteractionProfile(XrSession session, XrPath topLevelUserPath,
                                                   XrInteractionProfileState* profile);
XrResult XRAPI_CALL xrSyncActions(XrSession session, const XrActionsSyncInfo* info);
XrResult XRAPI_CALL xrGetActionStateBoolean(XrSession session, const XrActionStateGetInfo* info,
                                            XrActionStateBoolean* state);
XrResult XRAPI_CALL xrGetActionStateFloat(XrSession session, const XrActionStateGetInfo* info,
                                          XrActionStateFloat* state);
XrResult XRAPI_CALL xrGetActionStatePose(XrSession session, const XrActionStateGetInfo* info,
                                         XrActionStatePose* state);
XrResult XRAPI_CALL xrApplyHapticFeedback(XrSession session, const XrHapticActionInfo* info,
                                          const XrHapticBaseHeader* feedback);
XrResult XRAPI_CALL xrStopHapticFeedback(XrSession session, const XrHapticActionInfo* info);
XrResult XRAPI_CALL xrGetActionStateVector2f(XrSession session, const XrActionStateGetInfo* info,
                                             XrActionStateVector2f* state);
// sim_sources.cpp
XrResult XRAPI_CALL xrEnumerateBoundSourcesForAction(XrSession session, const XrBoundSourcesForActionEnumerateInfo* info,
                                                     uint32_t capacity, uint32_t* count, XrPath* sources);
XrResult XRAPI_CALL xrGetInputSourceLocalizedName(XrSession session, const XrInputSourceLocalizedNameGetInfo* info,
                                                  uint32_t capacity, uint32_t* count, char* buffer);

// sim_reserial.cpp: the trackers found again under a new serial by the session's current
// frame, each said once by an XrEventDataViveTrackerConnectedHTCX.
void announceReconnects(Session& session);
// Whether the path names one of the hand controllers' interaction profiles the runtime knows.
bool isHandProfile(std::string_view path);
// What an action with this binding reads in this session; sim_spaces.cpp locates action spaces.
const std::vector<Binding>* bindingsOf(const Session& session, const Action* action);

}  // namespace fa::xrsim
