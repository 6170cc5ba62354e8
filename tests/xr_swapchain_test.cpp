// The simulator runtime's XR_KHR_vulkan_enable2 by the raw API, through the real loader and the
// core validation layer: the runtime makes the Vulkan instance and device, swapchains on that
// device, and xrEndFrame checks projection layers as a runtime must; the eye images it writes
// (FITTED_AVATARS_SIM_FRAMES) are the images' own pixels.
#include <gtest/gtest.h>

#include <vulkan/vulkan.h>
#define XR_USE_GRAPHICS_API_VULKAN
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "atomic_file.h"
#include "command_support.h"
#include "recording_io.h"
#include "vk_barrier.h"
#include "xr_raw_api.h"
#include "xr_swapchain_info.h"
#include "xr_test_support.h"

namespace fa {
namespace {

using namespace testing_support;

#define VK_OK(call) ASSERT_EQ((call), VK_SUCCESS) << #call

class XrSwapchains : public ScratchDirTest {
protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        writeRecording(path("rec.csv"), standingRecording(8));
        useSimulatorRuntime(dir / "validation.txt", path("rec.csv"));
        const testing_support::ScopedEnv env{{"FITTED_AVATARS_SIM_VIEW", "64x48"},
                                             {"FITTED_AVATARS_SIM_FRAMES", path("frames")},
                                             {"FITTED_AVATARS_SIM_FRAMES_EVERY", "1"}};
        const char* extensions[] = {XR_KHR_VULKAN_ENABLE2_EXTENSION_NAME, XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME};
        XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
        std::snprintf(info.applicationInfo.applicationName, sizeof info.applicationInfo.applicationName, "xr_swapchain_test");
        info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
        info.enabledExtensionCount = 2;
        info.enabledExtensionNames = extensions;
        XR_OK(xrCreateInstance(&info, &instance));
        XrSystemGetInfo systemInfo{XR_TYPE_SYSTEM_GET_INFO};
        systemInfo.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
        XR_OK(xrGetSystem(instance, &systemInfo, &system));
        auto get = [&](const char* name, auto& f) {
            ASSERT_EQ(xrGetInstanceProcAddr(instance, name, reinterpret_cast<PFN_xrVoidFunction*>(&f)), XR_SUCCESS) << name;
        };
        get("xrGetVulkanGraphicsRequirements2KHR", requirements);
        get("xrCreateVulkanInstanceKHR", createVkInstance);
        get("xrGetVulkanGraphicsDevice2KHR", physicalDevice);
        get("xrCreateVulkanDeviceKHR", createVkDevice);
    }
    void TearDown() override {
        if (session) {
            EXPECT_EQ(xrDestroySession(session), XR_SUCCESS);  // its swapchains with it
        }
        if (device) vkDestroyDevice(device, nullptr);
        if (vk) vkDestroyInstance(vk, nullptr);
        if (instance) {
            EXPECT_EQ(xrDestroyInstance(instance), XR_SUCCESS);
        }
        if (checkValidation) {
            EXPECT_EQ(validationMessages(dir / "validation.txt"), "");
        }
        ScratchDirTest::TearDown();
    }
    // The Vulkan instance and device through the runtime, and a session bound to them.
    void createVulkanSession() {
        XrGraphicsRequirementsVulkan2KHR req{XR_TYPE_GRAPHICS_REQUIREMENTS_VULKAN2_KHR};
        XR_OK(requirements(instance, system, &req));
        EXPECT_LE(req.minApiVersionSupported, XR_MAKE_VERSION(1, 1, 0));
        VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
        app.apiVersion = VK_API_VERSION_1_1;
        VkInstanceCreateInfo vkInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
        vkInfo.pApplicationInfo = &app;
        XrVulkanInstanceCreateInfoKHR ci{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
        ci.systemId = system;
        ci.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
        ci.vulkanCreateInfo = &vkInfo;
        VkResult vr = VK_ERROR_UNKNOWN;
        XR_OK(createVkInstance(instance, &ci, &vk, &vr));
        ASSERT_EQ(vr, VK_SUCCESS);
        XrVulkanGraphicsDeviceGetInfoKHR gi{XR_TYPE_VULKAN_GRAPHICS_DEVICE_GET_INFO_KHR};
        gi.systemId = system;
        gi.vulkanInstance = vk;
        XR_OK(physicalDevice(instance, &gi, &pd));
        ASSERT_NE(pd, VK_NULL_HANDLE);
        const float priority = 1;
        VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        queue.queueFamilyIndex = 0;  // lavapipe's one family draws
        queue.queueCount = 1;
        queue.pQueuePriorities = &priority;
        VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        di.queueCreateInfoCount = 1;
        di.pQueueCreateInfos = &queue;
        XrVulkanDeviceCreateInfoKHR dci{XR_TYPE_VULKAN_DEVICE_CREATE_INFO_KHR};
        dci.systemId = system;
        dci.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
        dci.vulkanPhysicalDevice = pd;
        dci.vulkanCreateInfo = &di;
        XR_OK(createVkDevice(instance, &dci, &device, &vr));
        ASSERT_EQ(vr, VK_SUCCESS);
        binding.instance = vk;
        binding.physicalDevice = pd;
        binding.device = device;
        XR_OK(createSessionWithStage(instance, system, &binding, session, stage));
    }
    // IDLE, READY: begin; then the session is FOCUSED at once.
    void beginSession() {
        for (;;) {
            XrEventDataBuffer e{XR_TYPE_EVENT_DATA_BUFFER};
            if (xrPollEvent(instance, &e) != XR_SUCCESS) break;
            if (e.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED &&
                reinterpret_cast<XrEventDataSessionStateChanged&>(e).state == XR_SESSION_STATE_READY) {
                XrSessionBeginInfo begin{XR_TYPE_SESSION_BEGIN_INFO};
                begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
                XR_OK(xrBeginSession(session, &begin));
            }
        }
    }
    XrSwapchain makeSwapchain(int64_t format, XrSwapchainUsageFlags usage, uint32_t w = 64, uint32_t h = 48) {
        const XrSwapchainCreateInfo info = xr::swapchainCreateInfo(format, usage, w, h);
        XrSwapchain s = XR_NULL_HANDLE;
        EXPECT_EQ(xrCreateSwapchain(session, &info, &s), XR_SUCCESS);
        return s;
    }
    std::vector<VkImage> images(XrSwapchain s) {
        uint32_t n = 0;
        EXPECT_EQ(xrEnumerateSwapchainImages(s, 0, &n, nullptr), XR_SUCCESS);
        std::vector<XrSwapchainImageVulkan2KHR> imgs(n, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR});
        EXPECT_EQ(xrEnumerateSwapchainImages(s, n, &n, reinterpret_cast<XrSwapchainImageBaseHeader*>(imgs.data())),
                  XR_SUCCESS);
        std::vector<VkImage> out;
        for (const auto& i : imgs) out.push_back(i.image);
        return out;
    }
    uint32_t acquireAndWait(XrSwapchain s) {
        uint32_t i = 0;
        EXPECT_EQ(xrAcquireSwapchainImage(s, nullptr, &i), XR_SUCCESS);
        XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
        wait.timeout = XR_INFINITE_DURATION;
        EXPECT_EQ(xrWaitSwapchainImage(s, &wait), XR_SUCCESS);
        return i;
    }
    void release(XrSwapchain s) { EXPECT_EQ(xrReleaseSwapchainImage(s, nullptr), XR_SUCCESS); }
    XrFrameState frame() {
        XrFrameState state{XR_TYPE_FRAME_STATE};
        EXPECT_EQ(xrWaitFrame(session, nullptr, &state), XR_SUCCESS);
        EXPECT_EQ(xrBeginFrame(session, nullptr), XR_SUCCESS);
        return state;
    }
    XrResult endFrame(XrTime time, const XrCompositionLayerProjection* layer) {
        const XrCompositionLayerBaseHeader* layers[] = {reinterpret_cast<const XrCompositionLayerBaseHeader*>(layer)};
        XrFrameEndInfo end{XR_TYPE_FRAME_END_INFO};
        end.displayTime = time;
        end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
        end.layerCount = layer ? 1 : 0;
        end.layers = layer ? layers : nullptr;
        return xrEndFrame(session, &end);
    }
    // A projection layer of the two swapchains' whole images, from an upright pose.
    XrCompositionLayerProjection layerOf(XrSwapchain left, XrSwapchain right) {
        for (int e = 0; e < 2; ++e) {
            views[e] = {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW};
            views[e].pose.orientation.w = 1;
            views[e].fov = {-0.8f, 0.8f, 0.9f, -0.9f};
            views[e].subImage.swapchain = e == 0 ? left : right;
            views[e].subImage.imageRect = {{0, 0}, {64, 48}};
        }
        XrCompositionLayerProjection layer{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
        layer.space = stage;
        layer.viewCount = 2;
        layer.views = views.data();
        return layer;
    }
    // Clears an acquired colour image to `rgba`, leaving it as the extension wants it back.
    void clearImage(VkImage image, VkClearColorValue rgba) {
        VkQueue queue = VK_NULL_HANDLE;
        vkGetDeviceQueue(device, 0, 0, &queue);
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        VkCommandPool pool = VK_NULL_HANDLE;
        VK_OK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = pool;
        alloc.commandBufferCount = 1;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VK_OK(vkAllocateCommandBuffers(device, &alloc, &cmd));
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        VK_OK(vkBeginCommandBuffer(cmd, &begin));
        VkImageMemoryBarrier b =
            render::imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT);
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                             nullptr, 1, &b);
        vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &rgba, 1, &b.subresourceRange);
        std::swap(b.oldLayout, b.newLayout);
        b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        b.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                             nullptr, 1, &b);
        VK_OK(vkEndCommandBuffer(cmd));
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        VK_OK(vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE));
        VK_OK(vkQueueWaitIdle(queue));
        vkDestroyCommandPool(device, pool, nullptr);
    }

    XrInstance instance = XR_NULL_HANDLE;
    XrSystemId system = XR_NULL_SYSTEM_ID;
    PFN_xrGetVulkanGraphicsRequirements2KHR requirements = nullptr;
    PFN_xrCreateVulkanInstanceKHR createVkInstance = nullptr;
    PFN_xrGetVulkanGraphicsDevice2KHR physicalDevice = nullptr;
    PFN_xrCreateVulkanDeviceKHR createVkDevice = nullptr;
    VkInstance vk = VK_NULL_HANDLE;
    VkPhysicalDevice pd = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    XrGraphicsBindingVulkan2KHR binding{XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR};
    XrSession session = XR_NULL_HANDLE;
    XrSpace stage = XR_NULL_HANDLE;
    std::array<XrCompositionLayerProjectionView, 2> views{};
    bool checkValidation = true;
};

TEST_F(XrSwapchains, ASessionNeedsTheRequirementsAndTheRuntimesOwnDevice) {
    // Without xrGetVulkanGraphicsRequirements2KHR first, xrCreateVulkanInstanceKHR is refused.
    VkInstanceCreateInfo vkInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    XrVulkanInstanceCreateInfoKHR ci{XR_TYPE_VULKAN_INSTANCE_CREATE_INFO_KHR};
    ci.systemId = system;
    ci.pfnGetInstanceProcAddr = &vkGetInstanceProcAddr;
    ci.vulkanCreateInfo = &vkInfo;
    VkInstance other = VK_NULL_HANDLE;
    VkResult vr = VK_SUCCESS;
    EXPECT_EQ(createVkInstance(instance, &ci, &other, &vr), XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING);
    createVulkanSession();
    // A binding naming a device the runtime did not make is refused.
    EXPECT_EQ(xrDestroySession(session), XR_SUCCESS);
    session = XR_NULL_HANDLE;
    XrGraphicsBindingVulkan2KHR wrong = binding;
    wrong.device = reinterpret_cast<VkDevice>(&wrong);
    XrSessionCreateInfo si{XR_TYPE_SESSION_CREATE_INFO};
    si.next = &wrong;
    si.systemId = system;
    EXPECT_EQ(xrCreateSession(instance, &si, &session), XR_ERROR_GRAPHICS_DEVICE_INVALID);
    session = XR_NULL_HANDLE;
    checkValidation = false;  // the layer notes the refused calls
}

TEST_F(XrSwapchains, FormatsAndTheImageCycle) {
    createVulkanSession();
    uint32_t n = 0;
    XR_OK(xrEnumerateSwapchainFormats(session, 0, &n, nullptr));
    std::vector<int64_t> formats(n);
    XR_OK(xrEnumerateSwapchainFormats(session, n, &n, formats.data()));
    ASSERT_FALSE(formats.empty());
    EXPECT_EQ(formats.front(), VK_FORMAT_R8G8B8A8_SRGB);  // the runtime's preference first
    EXPECT_NE(std::find(formats.begin(), formats.end(), VK_FORMAT_D32_SFLOAT_S8_UINT), formats.end());
    const XrSwapchain colour = makeSwapchain(VK_FORMAT_R8G8B8A8_SRGB, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT);
    const XrSwapchain depth = makeSwapchain(VK_FORMAT_D32_SFLOAT_S8_UINT, XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    const std::vector<VkImage> imgs = images(colour);
    ASSERT_EQ(imgs.size(), 3u);
    EXPECT_EQ(images(depth).size(), 3u);
    // Acquired in turn, each waited on before it is released.
    for (uint32_t round = 0; round < 4; ++round) {
        EXPECT_EQ(acquireAndWait(colour), round % 3);
        release(colour);
    }
    XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
    wait.timeout = XR_INFINITE_DURATION;
    EXPECT_EQ(xrWaitSwapchainImage(colour, &wait), XR_ERROR_CALL_ORDER_INVALID);  // nothing acquired
    uint32_t i = 0;
    XR_OK(xrAcquireSwapchainImage(colour, nullptr, &i));
    EXPECT_EQ(xrReleaseSwapchainImage(colour, nullptr), XR_ERROR_CALL_ORDER_INVALID);  // not waited on
    // A depth format with colour usage, and a format not offered, are refused.
    XrSwapchainCreateInfo bad =
        xr::swapchainCreateInfo(VK_FORMAT_D32_SFLOAT_S8_UINT, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT, 16, 16);
    XrSwapchain s = XR_NULL_HANDLE;
    EXPECT_EQ(xrCreateSwapchain(session, &bad, &s), XR_ERROR_FEATURE_UNSUPPORTED);
    bad.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    EXPECT_EQ(xrCreateSwapchain(session, &bad, &s), XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED);
    checkValidation = false;  // the layer notes the out-of-order calls
}

// xrEndFrame checks its projection layer as the spec asks; a good one is shown, and what was
// shown is what FITTED_AVATARS_SIM_FRAMES writes: each eye's image, pixel for pixel.
TEST_F(XrSwapchains, EndFrameChecksTheLayerAndWritesWhatWasShown) {
    createVulkanSession();
    beginSession();
    const XrSwapchain left = makeSwapchain(VK_FORMAT_R8G8B8A8_SRGB, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT |
                                                                        XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT);
    // The right eye in BGRA, so that the readback's channel order is checked too.
    const XrSwapchain right = makeSwapchain(VK_FORMAT_B8G8R8A8_SRGB, XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT |
                                                                         XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT);
    const XrSwapchain depth = makeSwapchain(VK_FORMAT_D32_SFLOAT_S8_UINT, XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    const std::vector<VkImage> leftImages = images(left), rightImages = images(right);

    // Nothing released yet: no layer may show these swapchains.
    XrFrameState f = frame();
    XrCompositionLayerProjection layer = layerOf(left, right);
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_LAYER_INVALID);

    clearImage(leftImages[acquireAndWait(left)], {{1.0f, 0.0f, 0.0f, 1.0f}});
    clearImage(rightImages[acquireAndWait(right)], {{0.0f, 0.0f, 1.0f, 1.0f}});
    release(left);
    release(right);
    layer = layerOf(left, right);
    layer.viewCount = 1;  // stereo needs both views
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_VALIDATION_FAILURE);
    layer = layerOf(left, right);
    views[1].subImage.imageRect.extent.width = 65;  // past the image's edge
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_SWAPCHAIN_RECT_INVALID);
    layer = layerOf(left, depth);  // a depth swapchain cannot be shown
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_LAYER_INVALID);
    layer = layerOf(left, right);
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_SUCCESS);

    // Playback frame 0: red on the left, blue on the right, every pixel.
    for (const auto& [eye, rgb] : {std::pair{"left", std::array<int, 3>{255, 0, 0}}, {"right", {0, 0, 255}}}) {
        const std::string png = readWholeFile(path("frames") + "/frame_000000_" + eye + ".png");
        int w = 0, h = 0, channels = 0;
        unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), int(png.size()),
                                                    &w, &h, &channels, 3);
        ASSERT_NE(data, nullptr) << eye;
        EXPECT_EQ(w, 64);
        EXPECT_EQ(h, 48);
        int wrong = 0;
        for (int p = 0; p < w * h; ++p)
            for (int c = 0; c < 3; ++c) wrong += std::abs(data[p * 3 + c] - rgb[c]) > 1;
        stbi_image_free(data);
        EXPECT_EQ(wrong, 0) << eye;
    }
    checkValidation = false;  // the refused layers are noted by the layer too
}

// XR_KHR_composition_layer_depth: a projection view's depth image is checked as a runtime
// must (a released image of a depth swapchain, within it, a usable depth range) and counted.
TEST_F(XrSwapchains, EndFrameChecksTheDepthInfo) {
    createVulkanSession();
    beginSession();
    const XrSwapchainUsageFlags colour = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT;
    const XrSwapchain left = makeSwapchain(VK_FORMAT_R8G8B8A8_SRGB, colour);
    const XrSwapchain right = makeSwapchain(VK_FORMAT_R8G8B8A8_SRGB, colour);
    const XrSwapchainUsageFlags depthUsage = XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    const std::array<XrSwapchain, 2> depth = {makeSwapchain(VK_FORMAT_D32_SFLOAT_S8_UINT, depthUsage),
                                              makeSwapchain(VK_FORMAT_D32_SFLOAT_S8_UINT, depthUsage)};
    clearImage(images(left)[acquireAndWait(left)], {{1.0f, 0.0f, 0.0f, 1.0f}});
    clearImage(images(right)[acquireAndWait(right)], {{0.0f, 0.0f, 1.0f, 1.0f}});
    release(left);
    release(right);
    std::array<XrCompositionLayerDepthInfoKHR, 2> info{};
    auto withDepth = [&](std::array<XrSwapchain, 2> chains) {
        XrCompositionLayerProjection layer = layerOf(left, right);
        for (int e = 0; e < 2; ++e) {
            info[e] = {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR};
            info[e].subImage.swapchain = chains[e];
            info[e].subImage.imageRect = {{0, 0}, {64, 48}};
            info[e].minDepth = 0.0f;
            info[e].maxDepth = 1.0f;
            info[e].nearZ = 0.05f;
            info[e].farZ = 60.0f;
            views[e].next = &info[e];
        }
        return layer;
    };
    XrFrameState f = frame();
    XrCompositionLayerProjection layer = withDepth(depth);
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_LAYER_INVALID) << "no depth image released yet";
    for (XrSwapchain d : depth) {
        acquireAndWait(d);
        release(d);
    }
    layer = withDepth({left, depth[1]});
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_LAYER_INVALID) << "a colour swapchain as depth";
    layer = withDepth(depth);
    info[1].minDepth = 1.0f;
    info[1].maxDepth = 0.0f;
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_VALIDATION_FAILURE) << "an empty depth range";
    layer = withDepth(depth);
    info[0].farZ = info[0].nearZ;
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_VALIDATION_FAILURE) << "nearZ == farZ";
    layer = withDepth(depth);
    info[0].nearZ = -0.05f;
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_VALIDATION_FAILURE) << "a negative nearZ";
    layer = withDepth(depth);
    info[1].subImage.imageRect.extent = {32, 24};
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_ERROR_SWAPCHAIN_RECT_INVALID) << "smaller than the colour";
    layer = withDepth(depth);
    info[0].farZ = std::numeric_limits<float>::infinity();  // an infinite far plane is allowed
    EXPECT_EQ(endFrame(f.predictedDisplayTime, &layer), XR_SUCCESS);
    checkValidation = false;  // the refused layers are noted by the layer too
}

}  // namespace
}  // namespace fa
