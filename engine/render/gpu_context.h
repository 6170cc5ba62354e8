#pragma once
// The Vulkan instance, the chosen physical device, its logical device and one graphics queue:
// what every other part of the renderer is built on. Built by GpuContextBuilder, which returns
// the context or the reason there is none (no Vulkan driver, no usable device), so a headless
// program can say so and exit rather than crash.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk_check.h"

namespace fa::render {

// What the debug-utils messenger reported. Every warning and error is counted: a test that ran
// with validation fails on any of them.
class ValidationLog {
public:
    void record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message);
    int warningsAndErrors() const;
    std::vector<std::string> messages() const;  // "warning: ..." / "error: ..."

private:
    mutable std::mutex mutex_;
    int count_ = 0;
    std::vector<std::string> messages_;
};

// One physical device as the selection sees it; a plain struct so the choice can be tested
// against made-up devices (vk-bootstrap's fake-device tests).
struct DeviceCandidate {
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    bool hasGraphicsQueue = false;
    bool hasClipDistance = false;   // the mirror's clip plane needs it
    bool hasFormats = false;        // the colour and depth-stencil formats of render_target.h
    bool canPresent = true;         // a window was asked for: VK_KHR_swapchain and a queue that presents
};

// Index of the best usable candidate: a discrete GPU, else integrated, else virtual, else a
// CPU implementation (lavapipe). -1 when none is usable; out_reason then says why.
int chooseDevice(const std::vector<DeviceCandidate>& candidates, std::string& out_reason);

class GpuContext {
public:
    ~GpuContext();
    GpuContext(const GpuContext&) = delete;
    GpuContext& operator=(const GpuContext&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    VkCommandPool commandPool() const { return commandPool_; }
    const std::string& deviceName() const { return deviceName_; }
    VkPhysicalDeviceType deviceType() const { return deviceType_; }
    VkFormat depthStencilFormat() const { return depthStencilFormat_; }
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
    bool canPresent() const { return canPresent_; }
    // The offscreen pictures' multisampling: 4 where colour, depth and stencil all allow it
    // (lavapipe and every desktop GPU do), else 1.
    VkSampleCountFlagBits pictureSamples() const { return pictureSamples_; }
    // Empty unless validation was requested.
    const ValidationLog& validation() const { return log_; }

    // Every submission goes through these two, so a lost device is noticed in one place and
    // never waited on forever. submit: vkQueueSubmit, or VK_ERROR_DEVICE_LOST at once once the
    // device was lost. waitFor: vkWaitForFences for at most kGpuTimeoutNs; a fence still not
    // signalled then is a hung GPU, answered VK_ERROR_DEVICE_LOST as a lost device is. Either
    // loss marks the context lost() for good.
    static constexpr uint64_t kGpuTimeoutNs = 30'000'000'000;  // a picture takes milliseconds
    VkResult submit(const VkSubmitInfo& info, VkFence fence) const;
    VkResult waitFor(VkFence fence) const;
    bool lost() const { return lost_.load(); }
    // vkDeviceWaitIdle, except on a lost device (a hung one would never be idle): for the
    // destructors and whatever must wait for all work before it changes resources.
    void waitIdle() const;
    // Tests only: from now on the device behaves as a lost one (submissions and waits answer
    // VK_ERROR_DEVICE_LOST). A real device cannot be lost on demand.
    void simulateDeviceLoss() const { simulatedLoss_ = true; }

    // Records commands into a fresh command buffer, submits them and waits for the queue.
    template <class Record>
    void submitAndWait(Record record) const {
        VkCommandBuffer cmd = beginOneShot();
        record(cmd);
        endOneShotAndWait(cmd);
    }

private:
    friend class GpuContextBuilder;
    GpuContext() = default;
    VkCommandBuffer beginOneShot() const;
    void endOneShotAndWait(VkCommandBuffer cmd) const;

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    std::string deviceName_;
    VkPhysicalDeviceType deviceType_ = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    VkFormat depthStencilFormat_ = VK_FORMAT_UNDEFINED;
    bool canPresent_ = false;
    VkSampleCountFlagBits pictureSamples_ = VK_SAMPLE_COUNT_1_BIT;
    ValidationLog log_;  // the messenger's user data: the context never moves (unique_ptr)
    mutable std::atomic<bool> lost_{false}, simulatedLoss_{false};
};

class GpuContextBuilder {
public:
    // VK_LAYER_KHRONOS_validation and a debug-utils messenger counting warnings and errors.
    // When the layer is not installed, build() fails saying so.
    GpuContextBuilder& requestValidation(bool on) {
        validation_ = on;
        return *this;
    }
    // For a window (window_target.h): the instance extensions its surface needs, VK_KHR_swapchain
    // on the device, and a graphics queue family that can present, as the window system says
    // (GLFW can answer before any surface exists). Keeps the window system out of this library.
    using PresentSupport = std::function<bool(VkInstance, VkPhysicalDevice, uint32_t family)>;
    GpuContextBuilder& presentTo(std::vector<std::string> instanceExtensions, PresentSupport support) {
        windowExtensions_ = std::move(instanceExtensions);
        presentSupport_ = std::move(support);
        return *this;
    }
    // Off: single-sampled pictures (pictureSamples 1), for comparing the cost.
    GpuContextBuilder& multisampling(bool on) {
        multisampling_ = on;
        return *this;
    }
    // When another party makes the instance and the device (an OpenXR runtime through
    // XR_KHR_vulkan_enable2, xr_vulkan_plugin.h): it is handed the create infos this builder
    // made and returns the handles, and it names the physical device, which must still be
    // usable (chooseDevice's rules). Each throws GpuError with its reason. The context owns and
    // destroys what they made.
    struct Creator {
        std::function<VkInstance(const VkInstanceCreateInfo&)> createInstance;
        std::function<VkPhysicalDevice(VkInstance)> physicalDevice;
        std::function<VkDevice(VkPhysicalDevice, const VkDeviceCreateInfo&)> createDevice;
    };
    GpuContextBuilder& createThrough(Creator creator) {
        creator_ = std::move(creator);
        return *this;
    }
    Built<std::unique_ptr<GpuContext>> build() const;

private:
    // build()'s steps, in order (gpu_context.cpp).
    std::string createInstance(GpuContext& ctx) const;
    std::string pickPhysicalDevice(GpuContext& ctx) const;
    void createDevice(GpuContext& ctx) const;
    Creator creator_;
    bool validation_ = false;
    bool multisampling_ = true;
    std::vector<std::string> windowExtensions_;
    PresentSupport presentSupport_;
};

}  // namespace fa::render
