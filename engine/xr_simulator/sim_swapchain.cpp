// Swapchains of the simulator runtime (spec §10.1), made on the application's VkDevice; what
// xrEndFrame does with the layers naming them is sim_layers.cpp's.
//
// XR_KHR_vulkan_enable2's contract for the image layout: acquired images are in
// COLOR_ATTACHMENT_OPTIMAL (colour) or DEPTH_STENCIL_ATTACHMENT_OPTIMAL (depth), and the
// application hands them back so. The runtime puts new images there, and the readback returns
// them there.
#include "sim_functions.h"

namespace fa::xrsim {
namespace {

constexpr int kImagesPerSwapchain = 3;

struct FormatOffer {
    VkFormat format;
    bool depth;
};
// In the order the runtime prefers them (spec: the first is the runtime's preference).
constexpr FormatOffer kFormats[] = {
    {VK_FORMAT_R8G8B8A8_SRGB, false}, {VK_FORMAT_B8G8R8A8_SRGB, false},     {VK_FORMAT_R8G8B8A8_UNORM, false},
    {VK_FORMAT_B8G8R8A8_UNORM, false}, {VK_FORMAT_D32_SFLOAT_S8_UINT, true}, {VK_FORMAT_D24_UNORM_S8_UINT, true},
    {VK_FORMAT_D32_SFLOAT, true},      {VK_FORMAT_D16_UNORM, true},
};

// The formats this device can give as swapchain images: colour ones it can also read back.
std::vector<FormatOffer> offeredFormats(VkPhysicalDevice pd) {
    std::vector<FormatOffer> out;
    for (const FormatOffer& f : kFormats) {
        VkFormatProperties p;
        vkGetPhysicalDeviceFormatProperties(pd, f.format, &p);
        const VkFormatFeatureFlags need = f.depth ? VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT
                                                  : VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
        if ((p.optimalTilingFeatures & need) == need) out.push_back(f);
    }
    return out;
}

VkImageAspectFlags aspectOf(VkFormat format) {
    switch (format) {
        case VK_FORMAT_D32_SFLOAT_S8_UINT:
        case VK_FORMAT_D24_UNORM_S8_UINT: return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
        case VK_FORMAT_D32_SFLOAT:
        case VK_FORMAT_D16_UNORM: return VK_IMAGE_ASPECT_DEPTH_BIT;
        default: return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

// The layout an image is in whenever the application does not hold it (see the top).
VkImageLayout restingLayout(const Swapchain& s) {
    return s.colour() ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
}

void destroyImages(Swapchain& s) {
    const VkDevice d = s.session->graphics.device;
    for (VkImage image : s.images) vkDestroyImage(d, image, nullptr);
    for (VkDeviceMemory m : s.memory) vkFreeMemory(d, m, nullptr);
    s.images.clear();
    s.memory.clear();
}

XrResult createImages(Swapchain& s) {
    const VkDevice d = s.session->graphics.device;
    const XrSwapchainCreateInfo& info = s.info;
    VkImageCreateInfo image{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    image.imageType = VK_IMAGE_TYPE_2D;
    image.format = static_cast<VkFormat>(info.format);
    image.extent = {info.width, info.height, 1};
    image.mipLevels = 1;
    image.arrayLayers = 1;
    image.samples = VK_SAMPLE_COUNT_1_BIT;
    image.tiling = VK_IMAGE_TILING_OPTIMAL;
    image.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    const XrSwapchainUsageFlags u = info.usageFlags;
    if (u & XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT) image.usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (u & XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT) image.usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (u & XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT) image.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if (u & XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT) image.usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (u & XR_SWAPCHAIN_USAGE_SAMPLED_BIT) image.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
    if (u & XR_SWAPCHAIN_USAGE_UNORDERED_ACCESS_BIT) image.usage |= VK_IMAGE_USAGE_STORAGE_BIT;
    if (u & XR_SWAPCHAIN_USAGE_INPUT_ATTACHMENT_BIT_KHR) image.usage |= VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
    // The runtime's own use: colour images are copied out for FITTED_AVATARS_SIM_FRAMES.
    if (s.colour()) image.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    for (int i = 0; i < kImagesPerSwapchain; ++i) {
        VkImage handle = VK_NULL_HANDLE;
        if (VkResult r = vkCreateImage(d, &image, nullptr, &handle); r != VK_SUCCESS) return vulkanFailure(r, "vkCreateImage");
        s.images.push_back(handle);
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(d, handle, &req);
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = memoryType(s.session->graphics.physicalDevice, req.memoryTypeBits, 0);
        VkDeviceMemory memory = VK_NULL_HANDLE;
        if (VkResult r = vkAllocateMemory(d, &alloc, nullptr, &memory); r != VK_SUCCESS)
            return vulkanFailure(r, "vkAllocateMemory");
        s.memory.push_back(memory);
        if (VkResult r = vkBindImageMemory(d, handle, memory, 0); r != VK_SUCCESS)
            return vulkanFailure(r, "vkBindImageMemory");
    }
    return submitAndWait(*s.session, [&](VkCommandBuffer cmd) {
        std::vector<VkImageMemoryBarrier> barriers;
        for (VkImage i : s.images)
            barriers.push_back(imageBarrier(i, aspectOf(image.format), VK_IMAGE_LAYOUT_UNDEFINED, restingLayout(s), 0, 0));
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0,
                             nullptr, static_cast<uint32_t>(barriers.size()), barriers.data());
    });
}

}  // namespace

// Records commands into a one-time buffer on the session's queue and waits for them. The
// queue is the application's: it calls the runtime from the thread that submits to it.
XrResult submitAndWait(Session& s, const std::function<void(VkCommandBuffer)>& record) {
    const VkDevice d = s.graphics.device;
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = s.commandPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateCommandBuffers(d, &alloc, &cmd); r != VK_SUCCESS)
        return vulkanFailure(r, "vkAllocateCommandBuffers");
    VkFence fence = VK_NULL_HANDLE;
    const char* origin = "vkBeginCommandBuffer";
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VkResult r = vkBeginCommandBuffer(cmd, &begin);
    if (r == VK_SUCCESS) {
        record(cmd);
        origin = "vkEndCommandBuffer";
        r = vkEndCommandBuffer(cmd);
    }
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if (r == VK_SUCCESS) origin = "vkCreateFence", r = vkCreateFence(d, &fenceInfo, nullptr, &fence);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    if (r == VK_SUCCESS) origin = "vkQueueSubmit", r = vkQueueSubmit(s.queue, 1, &submit, fence);
    if (r == VK_SUCCESS) origin = "vkWaitForFences", r = vkWaitForFences(d, 1, &fence, VK_TRUE, UINT64_MAX);
    if (fence) vkDestroyFence(d, fence, nullptr);
    vkFreeCommandBuffers(d, s.commandPool, 1, &cmd);
    return r == VK_SUCCESS ? XR_SUCCESS : vulkanFailure(r, origin);
}

uint32_t memoryType(VkPhysicalDevice pd, uint32_t allowed, VkMemoryPropertyFlags want) {
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(pd, &props);
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & want) == want) return i;
    return UINT32_MAX;
}

Swapchain* findSwapchain(XrSwapchain handle) { return runtime().swapchains.find(handle); }

XrResult XRAPI_CALL xrCreateSwapchain(XrSession handle, const XrSwapchainCreateInfo* info, XrSwapchain* out) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || !out || info->type != XR_TYPE_SWAPCHAIN_CREATE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    // A headless session has nothing to show a swapchain on (XR_MND_headless).
    if (s->headless()) return XR_ERROR_FEATURE_UNSUPPORTED;
    if (info->createFlags & XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT) return XR_ERROR_FEATURE_UNSUPPORTED;
    if (info->createFlags & ~XrSwapchainCreateFlags(XR_SWAPCHAIN_CREATE_PROTECTED_CONTENT_BIT |
                                                    XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT))
        return XR_ERROR_VALIDATION_FAILURE;
    bool known = false, depth = false;
    for (const FormatOffer& f : offeredFormats(s->graphics.physicalDevice))
        if (f.format == info->format) known = true, depth = f.depth;
    if (!known) return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
    const XrSwapchainUsageFlags attach = depth ? XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT
                                               : XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT;
    const XrSwapchainUsageFlags wrong = depth ? XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT
                                              : XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (!(info->usageFlags & attach) || (info->usageFlags & wrong)) {
        logLine("xrCreateSwapchain: the usage flags do not fit a " + std::string(depth ? "depth" : "colour") + " format");
        return XR_ERROR_FEATURE_UNSUPPORTED;
    }
    // One sample, one face, one layer, one mip level: what this runtime makes.
    if (info->sampleCount != 1 || info->faceCount != 1 || info->arraySize != 1 || info->mipCount != 1) {
        logLine("xrCreateSwapchain: only 1 sample, 1 face, 1 array layer and 1 mip level are supported");
        return XR_ERROR_FEATURE_UNSUPPORTED;
    }
    if (info->width == 0 || info->height == 0 || info->width > 2048 || info->height > 2048)
        return XR_ERROR_SIZE_INSUFFICIENT;  // over xrGetSystemProperties' maxSwapchainImage sizes
    auto chain = std::make_unique<Swapchain>();
    chain->session = s;
    chain->info = *info;
    chain->info.next = nullptr;
    if (const XrResult r = createImages(*chain); XR_FAILED(r)) {
        destroyImages(*chain);
        return r;
    }
    *out = toHandle<XrSwapchain>(runtime().swapchains.add(std::move(chain)));
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrDestroySwapchain(XrSwapchain handle) {
    std::lock_guard guard(runtime().lock);
    Swapchain* chain = findSwapchain(handle);
    if (!chain) return XR_ERROR_HANDLE_INVALID;
    // The application may still be drawing into an image it released.
    if (VkResult r = vkQueueWaitIdle(chain->session->queue); r != VK_SUCCESS) vulkanFailure(r, "vkQueueWaitIdle");
    destroyImages(*chain);
    runtime().swapchains.remove(handle);
    return XR_SUCCESS;
}

void destroySwapchains(Session& s) {
    auto& all = runtime().swapchains.objects;
    if (s.queue)
        if (VkResult r = vkQueueWaitIdle(s.queue); r != VK_SUCCESS) vulkanFailure(r, "vkQueueWaitIdle");
    for (auto it = all.begin(); it != all.end();) {
        if (it->second->session != &s) {
            ++it;
            continue;
        }
        destroyImages(*it->second);
        it = all.erase(it);
    }
}

XrResult XRAPI_CALL xrEnumerateSwapchainFormats(XrSession handle, uint32_t capacity, uint32_t* count, int64_t* formats) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    std::vector<FormatOffer> offers = s->headless() ? std::vector<FormatOffer>{}  // nothing to render into
                                                    : offeredFormats(s->graphics.physicalDevice);
    if (s->instance->formatsReversed) std::reverse(offers.begin(), offers.end());
    *count = static_cast<uint32_t>(offers.size());
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < offers.size()) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!formats) return XR_ERROR_VALIDATION_FAILURE;
    for (size_t i = 0; i < offers.size(); ++i) formats[i] = offers[i].format;
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrEnumerateSwapchainImages(XrSwapchain handle, uint32_t capacity, uint32_t* count,
                                               XrSwapchainImageBaseHeader* images) {
    std::lock_guard guard(runtime().lock);
    Swapchain* chain = findSwapchain(handle);
    if (!chain) return XR_ERROR_HANDLE_INVALID;
    if (!count) return XR_ERROR_VALIDATION_FAILURE;
    const uint32_t n = static_cast<uint32_t>(chain->images.size());
    *count = n;
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < n) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!images) return XR_ERROR_VALIDATION_FAILURE;
    auto* vulkan = reinterpret_cast<XrSwapchainImageVulkan2KHR*>(images);
    for (uint32_t i = 0; i < n; ++i) {
        if (vulkan[i].type != XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR) return XR_ERROR_VALIDATION_FAILURE;
        vulkan[i].image = chain->images[i];
    }
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrAcquireSwapchainImage(XrSwapchain handle, const XrSwapchainImageAcquireInfo* info, uint32_t* index) {
    std::lock_guard guard(runtime().lock);
    Swapchain* chain = findSwapchain(handle);
    if (!chain) return XR_ERROR_HANDLE_INVALID;
    if ((info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO) || !index) return XR_ERROR_VALIDATION_FAILURE;
    // Every image held by the application, or the one image of a static swapchain shown once.
    if (chain->acquired.size() == chain->images.size()) return XR_ERROR_CALL_ORDER_INVALID;
    if ((chain->info.createFlags & XR_SWAPCHAIN_CREATE_STATIC_IMAGE_BIT) && chain->lastReleased >= 0)
        return XR_ERROR_CALL_ORDER_INVALID;
    *index = chain->nextImage;
    chain->acquired.push_back(chain->nextImage);
    chain->nextImage = (chain->nextImage + 1) % chain->images.size();
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrWaitSwapchainImage(XrSwapchain handle, const XrSwapchainImageWaitInfo* info) {
    std::lock_guard guard(runtime().lock);
    Swapchain* chain = findSwapchain(handle);
    if (!chain) return XR_ERROR_HANDLE_INVALID;
    if (!info || info->type != XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (chain->acquired.empty() || chain->oldestWaited) return XR_ERROR_CALL_ORDER_INVALID;
    // Nothing of the runtime's reads an image after xrEndFrame returns (the readback waits), so
    // the image is ready at once.
    chain->oldestWaited = true;
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrReleaseSwapchainImage(XrSwapchain handle, const XrSwapchainImageReleaseInfo* info) {
    std::lock_guard guard(runtime().lock);
    Swapchain* chain = findSwapchain(handle);
    if (!chain) return XR_ERROR_HANDLE_INVALID;
    if (info && info->type != XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO) return XR_ERROR_VALIDATION_FAILURE;
    if (!chain->oldestWaited) return XR_ERROR_CALL_ORDER_INVALID;
    chain->lastReleased = static_cast<int>(chain->acquired.front());
    chain->acquired.pop_front();
    chain->oldestWaited = false;
    return XR_SUCCESS;
}

}  // namespace fa::xrsim
