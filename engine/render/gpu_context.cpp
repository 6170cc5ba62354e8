#include "gpu_context.h"

#include <cstring>

#include "render_formats.h"

namespace fa::render {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    static_cast<ValidationLog*>(user)->record(severity, data && data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;  // never abort the call: the count is what fails a test
}

bool hasLayer(const char* name) {
    uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool hasInstanceExtension(const char* name) {
    uint32_t n = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> exts(n);
    vkEnumerateInstanceExtensionProperties(nullptr, &n, exts.data());
    for (const auto& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
    }
}

bool hasDeviceExtension(VkPhysicalDevice pd, const char* name) {
    uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> exts(n);
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data());
    for (const auto& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

// The first queue family that draws (and presents, when asked to).
int graphicsFamily(VkInstance instance, VkPhysicalDevice pd, const GpuContextBuilder::PresentSupport& present) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    for (uint32_t i = 0; i < n; ++i)
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && (!present || present(instance, pd, i)))
            return static_cast<int>(i);
    return -1;
}

}  // namespace

void ValidationLog::record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message) {
    const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    const bool warning = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
    if (!error && !warning) return;
    std::lock_guard lock(mutex_);
    ++count_;
    messages_.push_back(std::string(error ? "error: " : "warning: ") + message);
}

int ValidationLog::warningsAndErrors() const {
    std::lock_guard lock(mutex_);
    return count_;
}

std::vector<std::string> ValidationLog::messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
}

int chooseDevice(const std::vector<DeviceCandidate>& candidates, std::string& out_reason) {
    int best = -1;
    out_reason.clear();
    for (size_t i = 0; i < candidates.size(); ++i) {
        const DeviceCandidate& c = candidates[i];
        const char* missing = !c.hasGraphicsQueue ? "no graphics queue"
                              : !c.hasClipDistance ? "no shaderClipDistance"
                              : !c.hasFormats      ? "no RGBA8 sRGB colour or depth-stencil attachment format"
                              : !c.canPresent      ? "cannot present to the window"
                                                   : nullptr;
        if (missing) {
            out_reason += (out_reason.empty() ? "" : "; ") + c.name + ": " + missing;
            continue;
        }
        if (best < 0 || typeRank(c.type) > typeRank(candidates[best].type)) best = static_cast<int>(i);
    }
    if (best < 0 && candidates.empty()) out_reason = "the Vulkan loader found no physical device";
    return best;
}

GpuContext::~GpuContext() {
    if (device_) {
        waitIdle();
        if (commandPool_) vkDestroyCommandPool(device_, commandPool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

VkCommandBuffer GpuContext::beginOneShot() const {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = commandPool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    vkCheck(vkAllocateCommandBuffers(device_, &alloc, &cmd), "vkAllocateCommandBuffers");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkCheck(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    return cmd;
}

void GpuContext::endOneShotAndWait(VkCommandBuffer cmd) const {
    struct Free {
        const GpuContext* c;
        VkCommandBuffer cmd;
        ~Free() {
            if (cmd) vkFreeCommandBuffers(c->device_, c->commandPool_, 1, &cmd);
        }
    } free{this, cmd};
    vkCheck(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    vkCheck(vkCreateFence(device_, &fenceInfo, nullptr, &fence), "vkCreateFence");
    VkSubmitInfo info{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    info.commandBufferCount = 1;
    info.pCommandBuffers = &cmd;
    VkResult r = submit(info, fence);
    if (r == VK_SUCCESS) {
        r = waitFor(fence);
        if (r != VK_SUCCESS && !simulatedLoss_) {
            // Still pending on a hung GPU: freeing the command buffer or the fence now would be
            // invalid, so both are left to the device's end.
            free.cmd = VK_NULL_HANDLE;
            vkCheck(r, "vkWaitForFences");
        }
    }
    vkDestroyFence(device_, fence, nullptr);
    vkCheck(r, "vkQueueSubmit / vkWaitForFences");
}

VkResult GpuContext::submit(const VkSubmitInfo& info, VkFence fence) const {
    if (lost_ || simulatedLoss_) {
        lost_ = true;
        return VK_ERROR_DEVICE_LOST;
    }
    const VkResult r = vkQueueSubmit(queue_, 1, &info, fence);
    if (r == VK_ERROR_DEVICE_LOST) lost_ = true;
    return r;
}

VkResult GpuContext::waitFor(VkFence fence) const {
    if (lost_ || simulatedLoss_) {
        lost_ = true;
        return VK_ERROR_DEVICE_LOST;
    }
    VkResult r = vkWaitForFences(device_, 1, &fence, VK_TRUE, kGpuTimeoutNs);
    if (r == VK_TIMEOUT) r = VK_ERROR_DEVICE_LOST;  // a hang: what a driver's watchdog would say
    if (r == VK_ERROR_DEVICE_LOST) lost_ = true;
    return r;
}

void GpuContext::waitIdle() const {
    // A simulated loss still waits for the real, healthy device's work, so that what follows
    // (destroying what that work used) stays valid usage for the validation layer to pass.
    if (simulatedLoss_) {
        vkDeviceWaitIdle(device_);
        return;
    }
    if (!lost_ && vkDeviceWaitIdle(device_) == VK_ERROR_DEVICE_LOST) lost_ = true;
}

// The instance, with the validation layer and its messenger where asked: "" or why not.
std::string GpuContextBuilder::createInstance(GpuContext& ctx) const {
    std::vector<const char*> layers, extensions;
    if (validation_) {
        if (!hasLayer("VK_LAYER_KHRONOS_validation"))
            return "validation requested but VK_LAYER_KHRONOS_validation is not installed "
                   "(Debian: vulkan-validationlayers)";
        if (!hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
            return std::string("validation requested but " VK_EXT_DEBUG_UTILS_EXTENSION_NAME " is missing");
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    for (const std::string& e : windowExtensions_) {
        if (!hasInstanceExtension(e.c_str()))
            return std::string("no Vulkan device: the window needs " + e + ", which the loader lacks");
        extensions.push_back(e.c_str());
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "fitted-avatars";
    app.pEngineName = "fitted-avatars";
    app.apiVersion = VK_API_VERSION_1_1;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onDebugMessage;
    messengerInfo.pUserData = &ctx.log_;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    // Chained so that instance creation and destruction are validated too.
    if (validation_) info.pNext = &messengerInfo;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    const VkResult created = creator_.createInstance ? (ctx.instance_ = creator_.createInstance(info), VK_SUCCESS)
                                                     : vkCreateInstance(&info, nullptr, &ctx.instance_);
    if (created != VK_SUCCESS) {
        ctx.instance_ = VK_NULL_HANDLE;
        return std::string("no Vulkan device: vkCreateInstance failed [") + vkResultName(created) +
               "] (no Vulkan driver installed, or VK_ICD_FILENAMES names none)";
    }
    if (validation_) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) return std::string("vkCreateDebugUtilsMessengerEXT is not available");
        vkCheck(create(ctx.instance_, &messengerInfo, nullptr, &ctx.messenger_), "vkCreateDebugUtilsMessengerEXT");
    }
    return "";
}

// The physical device to draw on (ours to choose, or the creator's), its formats, samples and
// queue family: "" or why none.
std::string GpuContextBuilder::pickPhysicalDevice(GpuContext& ctx) const {
    uint32_t n = 0;
    const VkResult listed = vkEnumeratePhysicalDevices(ctx.instance_, &n, nullptr);
    if (listed != VK_SUCCESS && listed != VK_INCOMPLETE)
        return std::string("no Vulkan device: vkEnumeratePhysicalDevices failed [") +
               vkResultName(listed) + "]";
    std::vector<VkPhysicalDevice> devices(n);
    if (n) vkCheck(vkEnumeratePhysicalDevices(ctx.instance_, &n, devices.data()), "vkEnumeratePhysicalDevices");
    std::vector<DeviceCandidate> candidates;
    for (VkPhysicalDevice pd : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(pd, &props);
        VkPhysicalDeviceFeatures features;
        vkGetPhysicalDeviceFeatures(pd, &features);
        DeviceCandidate c;
        c.name = props.deviceName;
        c.type = props.deviceType;
        c.hasGraphicsQueue = graphicsFamily(ctx.instance_, pd, nullptr) >= 0;
        if (presentSupport_)
            c.canPresent = hasDeviceExtension(pd, VK_KHR_SWAPCHAIN_EXTENSION_NAME) &&
                           graphicsFamily(ctx.instance_, pd, presentSupport_) >= 0;
        c.hasClipDistance = features.shaderClipDistance;
        c.hasFormats = supportsColourTarget(pd) && chooseDepthStencilFormat(pd) != VK_FORMAT_UNDEFINED;
        candidates.push_back(c);
    }
    std::string reason;
    int chosen = chooseDevice(candidates, reason);
    if (creator_.physicalDevice) {
        // Theirs, not ours to choose; but it must be one the renderer can draw on.
        const VkPhysicalDevice theirs = creator_.physicalDevice(ctx.instance_);
        chosen = -1;
        for (size_t i = 0; i < devices.size(); ++i)
            if (devices[i] == theirs) chosen = chooseDevice({candidates[i]}, reason) == 0 ? int(i) : -1;
        if (chosen < 0 && reason.empty()) reason = "the physical device named is not one of the instance's";
    }
    if (chosen < 0) return std::string("no Vulkan device: " + reason);
    ctx.physical_ = devices[chosen];
    ctx.deviceName_ = candidates[chosen].name;
    ctx.deviceType_ = candidates[chosen].type;
    ctx.depthStencilFormat_ = chooseDepthStencilFormat(ctx.physical_);
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(ctx.physical_, &props);
    const VkSampleCountFlags counts = props.limits.framebufferColorSampleCounts &
                                      props.limits.framebufferDepthSampleCounts &
                                      props.limits.framebufferStencilSampleCounts;
    if (multisampling_ && (counts & VK_SAMPLE_COUNT_4_BIT)) ctx.pictureSamples_ = VK_SAMPLE_COUNT_4_BIT;
    ctx.queueFamily_ = static_cast<uint32_t>(graphicsFamily(ctx.instance_, ctx.physical_, presentSupport_));
    ctx.canPresent_ = static_cast<bool>(presentSupport_);
    return "";
}

// The logical device on the chosen one, its queue and the command pool.
void GpuContextBuilder::createDevice(GpuContext& ctx) const {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = ctx.queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkPhysicalDeviceFeatures enabled{};
    enabled.shaderClipDistance = VK_TRUE;
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.pEnabledFeatures = &enabled;
    const char* swapchain = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
    if (presentSupport_) {
        deviceInfo.enabledExtensionCount = 1;
        deviceInfo.ppEnabledExtensionNames = &swapchain;
    }
    if (creator_.createDevice) ctx.device_ = creator_.createDevice(ctx.physical_, deviceInfo);
    else vkCheck(vkCreateDevice(ctx.physical_, &deviceInfo, nullptr, &ctx.device_), "vkCreateDevice");
    vkGetDeviceQueue(ctx.device_, ctx.queueFamily_, 0, &ctx.queue_);
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = ctx.queueFamily_;
    vkCheck(vkCreateCommandPool(ctx.device_, &poolInfo, nullptr, &ctx.commandPool_), "vkCreateCommandPool");
}

Built<std::unique_ptr<GpuContext>> GpuContextBuilder::build() const {
    using Result = Built<std::unique_ptr<GpuContext>>;
    std::unique_ptr<GpuContext> ctx(new GpuContext());
    try {
        if (const std::string why = createInstance(*ctx); !why.empty()) return Result::fail(why);
        if (const std::string why = pickPhysicalDevice(*ctx); !why.empty()) return Result::fail(why);
        createDevice(*ctx);
    } catch (const GpuError& e) {
        return Result::fail(e.what());
    }
    return Result::ok(std::move(ctx));
}

}  // namespace fa::render
