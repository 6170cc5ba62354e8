// XR_KHR_vulkan_enable2 and XR_KHR_vulkan_enable in the simulator runtime. With _enable2 the
// runtime creates the Vulkan instance and device the application describes (adding nothing: it
// composites nothing, it only reads the submitted images back on the application's own
// device); with _enable the application creates them, with the extensions the runtime names
// (none). Either way the runtime chooses the physical device, and checks a session's
// XrGraphicsBindingVulkanKHR against what it handed out.
#include <algorithm>
#include <cstring>

#include "sim_functions.h"

namespace fa::xrsim {
namespace {

enum class VulkanExtension { Enable, Enable2 };

Instance* vulkanInstance(XrInstance handle, XrResult& out_result, VulkanExtension which = VulkanExtension::Enable2) {
    Instance* instance = runtime().instances.find(handle);
    const bool enabled = instance && (which == VulkanExtension::Enable2 ? instance->vulkanEnabled : instance->vulkan1Enabled);
    out_result = !instance ? XR_ERROR_HANDLE_INVALID : !enabled ? XR_ERROR_FUNCTION_UNSUPPORTED : XR_SUCCESS;
    return XR_SUCCEEDED(out_result) ? instance : nullptr;
}

// Both extensions' requirements: Vulkan 1.0 is all the readback needs; lavapipe in Debian 12
// speaks 1.3. (The structure and its type value are the same for both.)
XrResult fillRequirements(Instance& instance, XrSystemId systemId, XrGraphicsRequirementsVulkanKHR* requirements) {
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (!requirements || requirements->type != XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN_KHR)
        return XR_ERROR_VALIDATION_FAILURE;
    requirements->minApiVersionSupported = XR_MAKE_VERSION(1, 0, 0);
    requirements->maxApiVersionSupported = XR_MAKE_VERSION(1, 3, 0);
    instance.vulkanRequirementsQueried = true;
    return XR_SUCCESS;
}

// XR_KHR_vulkan_enable's extension lists: the runtime needs no Vulkan extension, so the list
// is the empty string (one byte, its terminator), by the two-call idiom.
XrResult noExtensions(XrInstance handle, XrSystemId systemId, uint32_t capacity, uint32_t* count, char* buffer) {
    std::lock_guard guard(runtime().lock);
    XrResult result;
    if (!vulkanInstance(handle, result, VulkanExtension::Enable)) return result;
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    *count = 1;
    if (capacity == 0) return XR_SUCCESS;
    if (!buffer) return XR_ERROR_VALIDATION_FAILURE;
    buffer[0] = '\0';
    return XR_SUCCESS;
}

// lavapipe where it is there: the simulator's eye images then come out the same on every
// machine, a GPU or none. Otherwise the first device that draws.
VkPhysicalDevice choosePhysicalDevice(VkInstance vk) {
    uint32_t n = 0;
    if (VkResult r = vkEnumeratePhysicalDevices(vk, &n, nullptr); r != VK_SUCCESS) {
        vulkanFailure(r, "vkEnumeratePhysicalDevices");
        return VK_NULL_HANDLE;
    }
    std::vector<VkPhysicalDevice> devices(n);
    if (VkResult r = vkEnumeratePhysicalDevices(vk, &n, devices.data()); r != VK_SUCCESS && r != VK_INCOMPLETE) {
        vulkanFailure(r, "vkEnumeratePhysicalDevices");
        return VK_NULL_HANDLE;
    }
    VkPhysicalDevice chosen = VK_NULL_HANDLE;
    for (VkPhysicalDevice pd : devices) {
        uint32_t families = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &families, nullptr);
        std::vector<VkQueueFamilyProperties> props(families);
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &families, props.data());
        const bool draws = std::any_of(props.begin(), props.end(),
                                       [](const VkQueueFamilyProperties& f) { return f.queueFlags & VK_QUEUE_GRAPHICS_BIT; });
        if (!draws) continue;
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(pd, &p);
        if (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) return pd;
        if (!chosen) chosen = pd;
    }
    return chosen;
}

}  // namespace

XrResult XRAPI_CALL xrGetVulkanGraphicsRequirements2KHR(XrInstance handle, XrSystemId systemId,
                                                        XrGraphicsRequirementsVulkanKHR* requirements) {
    std::lock_guard guard(runtime().lock);
    XrResult result;
    Instance* instance = vulkanInstance(handle, result);
    if (!instance) return result;
    return fillRequirements(*instance, systemId, requirements);
}

XrResult XRAPI_CALL xrGetVulkanGraphicsRequirementsKHR(XrInstance handle, XrSystemId systemId,
                                                       XrGraphicsRequirementsVulkanKHR* requirements) {
    std::lock_guard guard(runtime().lock);
    XrResult result;
    Instance* instance = vulkanInstance(handle, result, VulkanExtension::Enable);
    if (!instance) return result;
    return fillRequirements(*instance, systemId, requirements);
}

XrResult XRAPI_CALL xrGetVulkanInstanceExtensionsKHR(XrInstance handle, XrSystemId systemId, uint32_t capacity,
                                                     uint32_t* count, char* buffer) {
    return noExtensions(handle, systemId, capacity, count, buffer);
}

XrResult XRAPI_CALL xrGetVulkanDeviceExtensionsKHR(XrInstance handle, XrSystemId systemId, uint32_t capacity,
                                                   uint32_t* count, char* buffer) {
    return noExtensions(handle, systemId, capacity, count, buffer);
}

// The application's own VkInstance: any, since it made it (the runtime cannot tell it from
// another); the device chosen is remembered for the session's binding.
XrResult XRAPI_CALL xrGetVulkanGraphicsDeviceKHR(XrInstance handle, XrSystemId systemId, VkInstance vulkanInstance,
                                                 VkPhysicalDevice* out) {
    std::lock_guard guard(runtime().lock);
    XrResult result;
    Instance* instance = ::fa::xrsim::vulkanInstance(handle, result, VulkanExtension::Enable);
    if (!instance) return result;
    if (systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (!out || vulkanInstance == VK_NULL_HANDLE) return XR_ERROR_VALIDATION_FAILURE;
    if (!instance->vulkanRequirementsQueried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
    *out = choosePhysicalDevice(vulkanInstance);
    if (!*out) {
        logLine("no Vulkan physical device with a graphics queue");
        return XR_ERROR_RUNTIME_FAILURE;
    }
    instance->vulkanPhysicalDevices.emplace_back(vulkanInstance, *out);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrCreateVulkanInstanceKHR(XrInstance handle, const XrVulkanInstanceCreateInfoKHR* info,
                                              VkInstance* out, VkResult* out_result) {
    std::lock_guard guard(runtime().lock);
    XrResult result;
    Instance* instance = vulkanInstance(handle, result);
    if (!instance) return result;
    if (!info || !out || !out_result || info->type != XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR ||
        !info->pfnGetInstanceProcAddr || !info->vulkanCreateInfo)
        return XR_ERROR_VALIDATION_FAILURE;
    if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (info->createFlags != 0) return XR_ERROR_VALIDATION_FAILURE;  // no flags are defined
    if (!instance->vulkanRequirementsQueried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
    // Through the application's loader entry, as the extension asks.
    auto create = reinterpret_cast<PFN_vkCreateInstance>(info->pfnGetInstanceProcAddr(VK_NULL_HANDLE, "vkCreateInstance"));
    if (!create) return XR_ERROR_VALIDATION_FAILURE;
    *out_result = create(info->vulkanCreateInfo, info->vulkanAllocator, out);
    // A Vulkan failure is the application's to read in vulkanResult; the call itself succeeds.
    if (*out_result == VK_SUCCESS) instance->vulkanInstances.push_back(*out);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrGetVulkanGraphicsDevice2KHR(XrInstance handle, const XrVulkanGraphicsDeviceGetInfoKHR* info,
                                                  VkPhysicalDevice* out) {
    std::lock_guard guard(runtime().lock);
    XrResult result;
    Instance* instance = vulkanInstance(handle, result);
    if (!instance) return result;
    if (!info || !out || info->type != XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR) return XR_ERROR_VALIDATION_FAILURE;
    if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    const auto& made = instance->vulkanInstances;
    if (std::find(made.begin(), made.end(), info->vulkanInstance) == made.end()) {
        logLine("xrGetVulkanGraphicsDevice2KHR: the VkInstance was not made by xrCreateVulkanInstanceKHR");
        return XR_ERROR_VALIDATION_FAILURE;
    }
    *out = choosePhysicalDevice(info->vulkanInstance);
    if (!*out) {
        logLine("no Vulkan physical device with a graphics queue");
        return XR_ERROR_RUNTIME_FAILURE;
    }
    instance->vulkanPhysicalDevices.emplace_back(info->vulkanInstance, *out);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrCreateVulkanDeviceKHR(XrInstance handle, const XrVulkanDeviceCreateInfoKHR* info, VkDevice* out,
                                            VkResult* out_result) {
    std::lock_guard guard(runtime().lock);
    XrResult result;
    Instance* instance = vulkanInstance(handle, result);
    if (!instance) return result;
    if (!info || !out || !out_result || info->type != XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR ||
        !info->pfnGetInstanceProcAddr || !info->vulkanCreateInfo)
        return XR_ERROR_VALIDATION_FAILURE;
    if (info->systemId != kSystemId) return XR_ERROR_SYSTEM_INVALID;
    if (info->createFlags != 0) return XR_ERROR_VALIDATION_FAILURE;
    const auto& handed = instance->vulkanPhysicalDevices;
    const auto it = std::find_if(handed.begin(), handed.end(),
                                 [&](const auto& p) { return p.second == info->vulkanPhysicalDevice; });
    // The device must be on the physical device xrGetVulkanGraphicsDevice2KHR chose.
    if (it == handed.end()) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    auto create = reinterpret_cast<PFN_vkCreateDevice>(info->pfnGetInstanceProcAddr(it->first, "vkCreateDevice"));
    if (!create) return XR_ERROR_VALIDATION_FAILURE;
    *out_result = create(info->vulkanPhysicalDevice, info->vulkanCreateInfo, info->vulkanAllocator, out);
    if (*out_result == VK_SUCCESS) instance->vulkanDevices.emplace_back(info->vulkanPhysicalDevice, *out);
    return XR_SUCCESS;
}

XrResult bindVulkan(Instance& instance, const void* next, Session& out_session) {
    const XrGraphicsBindingVulkanKHR* binding = nullptr;
    for (auto* n = static_cast<const XrBaseInStructure*>(next); n; n = n->next)
        if (n->type == XR_TYPE_GRAPHICS_BINDING_VULKAN_KHR) binding = reinterpret_cast<const XrGraphicsBindingVulkanKHR*>(n);
    if (!binding) return XR_EVENT_UNAVAILABLE;
    if (!instance.vulkanEnabled && !instance.vulkan1Enabled) return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    if (!instance.vulkanRequirementsQueried) return XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING;
    const auto& devices = instance.vulkanDevices;
    const auto& handed = instance.vulkanPhysicalDevices;
    const bool made = std::find(instance.vulkanInstances.begin(), instance.vulkanInstances.end(), binding->instance) !=
                          instance.vulkanInstances.end() &&
                      std::find(devices.begin(), devices.end(), std::pair(binding->physicalDevice, binding->device)) !=
                          devices.end();
    // XR_KHR_vulkan_enable: the application's own instance and device, on the physical device
    // xrGetVulkanGraphicsDeviceKHR chose for that instance.
    const bool chosen = instance.vulkan1Enabled && binding->device != VK_NULL_HANDLE &&
                        std::find(handed.begin(), handed.end(), std::pair(binding->instance, binding->physicalDevice)) !=
                            handed.end();
    if (!made && !chosen) {
        logLine(instance.vulkan1Enabled
                    ? "xrCreateSession: the binding's VkPhysicalDevice must be the one xrGetVulkanGraphicsDeviceKHR "
                      "gave for its VkInstance"
                    : "xrCreateSession: the binding's VkInstance, VkPhysicalDevice and VkDevice must be the ones "
                      "xrCreateVulkanInstanceKHR, xrGetVulkanGraphicsDevice2KHR and xrCreateVulkanDeviceKHR gave");
        return XR_ERROR_GRAPHICS_DEVICE_INVALID;
    }
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(binding->physicalDevice, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(binding->physicalDevice, &n, families.data());
    if (binding->queueFamilyIndex >= n || binding->queueIndex >= families[binding->queueFamilyIndex].queueCount) {
        logLine("xrCreateSession: the binding names a queue the device does not have");
        return XR_ERROR_VALIDATION_FAILURE;
    }
    out_session.graphics = *binding;
    out_session.graphics.next = nullptr;
    vkGetDeviceQueue(binding->device, binding->queueFamilyIndex, binding->queueIndex, &out_session.queue);
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pool.queueFamilyIndex = binding->queueFamilyIndex;
    if (const VkResult r = vkCreateCommandPool(binding->device, &pool, nullptr, &out_session.commandPool); r != VK_SUCCESS) {
        out_session.graphics = {};
        return vulkanFailure(r, "vkCreateCommandPool");
    }
    return XR_SUCCESS;
}

void unbindVulkan(Session& session) {
    if (session.commandPool) vkDestroyCommandPool(session.graphics.device, session.commandPool, nullptr);
    session.commandPool = VK_NULL_HANDLE;
    session.graphics = {};
}

}  // namespace fa::xrsim
