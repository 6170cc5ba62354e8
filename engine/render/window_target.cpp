#include "window_target.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "ui_backend.h"

namespace fa::render {
namespace {

VkSurfaceFormatKHR chooseSurfaceFormat(VkPhysicalDevice pd, VkSurfaceKHR surface) {
    uint32_t n = 0;
    vkCheck(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, nullptr), "vkGetPhysicalDeviceSurfaceFormatsKHR");
    std::vector<VkSurfaceFormatKHR> formats(n);
    vkCheck(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, formats.data()), "vkGetPhysicalDeviceSurfaceFormatsKHR");
    if (formats.empty()) throw GpuError("the window's surface offers no format");
    // sRGB, as the offscreen target, so the shaders' linear light looks the same in both.
    for (const auto& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
            return f;
    return formats[0];
}

}  // namespace

std::vector<std::string> windowInstanceExtensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    return std::vector<std::string>(names, names + n);
}

GpuContextBuilder::PresentSupport glfwPresentSupport() {
    return [](VkInstance instance, VkPhysicalDevice pd, uint32_t family) {
        return glfwGetPhysicalDevicePresentationSupport(instance, pd, family) == GLFW_TRUE;
    };
}

Built<std::unique_ptr<WindowTarget>> WindowTarget::build(const GpuContext& context, GLFWwindow* window, bool withUi,
                                                         VkSampleCountFlagBits samples) {
    using Result = Built<std::unique_ptr<WindowTarget>>;
    if (!context.canPresent()) return Result::fail("the GPU context was built without presentTo (no swapchain)");
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(context.physicalDevice(), &properties);
    const VkSampleCountFlags allowed = properties.limits.framebufferColorSampleCounts &
                                       properties.limits.framebufferDepthSampleCounts &
                                       properties.limits.framebufferStencilSampleCounts;
    if (!(allowed & samples))
        return Result::fail("this device cannot draw a window with " + std::to_string(int(samples)) + " samples a pixel");
    std::unique_ptr<WindowTarget> t(new WindowTarget(context));
    t->samples_ = samples;
    try {
        vkCheck(glfwCreateWindowSurface(context.instance(), window, nullptr, &t->surface_), "glfwCreateWindowSurface");
        VkBool32 supported = VK_FALSE;
        vkCheck(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.queueFamily(), t->surface_,
                                                     &supported),
                "vkGetPhysicalDeviceSurfaceSupportKHR");
        if (!supported) return Result::fail("the chosen queue cannot present to this window");
        t->surfaceFormat_ = chooseSurfaceFormat(context.physicalDevice(), t->surface_);

        // As the offscreen pass (scene_pass.h), but the picture ends ready to present.
        t->renderPass_ = makeScenePass(context, t->surfaceFormat_.format, samples, PictureUse::Present);
        t->pipelines_ = std::make_unique<Pipelines>(context, t->renderPass_, samples);

        VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        vkCheck(vkCreateSemaphore(context.device(), &semInfo, nullptr, &t->imageReady_), "vkCreateSemaphore");
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        vkCheck(vkCreateFence(context.device(), &fenceInfo, nullptr, &t->frameDone_), "vkCreateFence");
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = context.commandPool();
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        vkCheck(vkAllocateCommandBuffers(context.device(), &alloc, &t->cmd_), "vkAllocateCommandBuffers");

        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        t->makeSwapchain({uint32_t(std::max(w, 1)), uint32_t(std::max(h, 1))});

        if (withUi) {
            IMGUI_CHECKVERSION();
            ImGui::CreateContext();
            ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
            ImGui::StyleColorsDark();
            t->ui_ = true;  // from here the destructor shuts ImGui down
            ImGui_ImplGlfw_InitForVulkan(window, true);
            t->uiBackend_ = UiBackend::start(context, {t->renderPass_, samples, t->minImageCount_,
                                                       static_cast<uint32_t>(t->images_.size())});
        }
    } catch (const GpuError& e) {
        return Result::fail(e.what());
    }
    return Result::ok(std::move(t));
}

WindowTarget::WindowTarget(const GpuContext& context) : context_(context) {}

WindowTarget::~WindowTarget() {
    const VkDevice d = context_.device();
    context_.waitIdle();
    if (ui_) {
        if (uiFrameOpen_) ImGui::EndFrame();
        uiBackend_.reset();  // its pool with it
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    destroySwapchain();
    if (cmd_) vkFreeCommandBuffers(d, context_.commandPool(), 1, &cmd_);
    if (frameDone_) vkDestroyFence(d, frameDone_, nullptr);
    if (imageReady_) vkDestroySemaphore(d, imageReady_, nullptr);
    pipelines_.reset();
    if (renderPass_) vkDestroyRenderPass(d, renderPass_, nullptr);
    if (surface_) vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

void WindowTarget::destroySwapchain() {
    const VkDevice d = context_.device();
    for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(d, f, nullptr);
    for (VkImageView v : views_) vkDestroyImageView(d, v, nullptr);
    for (VkSemaphore s : renderDone_) vkDestroySemaphore(d, s, nullptr);
    framebuffers_.clear();
    views_.clear();
    renderDone_.clear();
    images_.clear();
    destroySceneAttachments(context_, attachments_);
    depthArena_.reset();
    if (swapchain_) vkDestroySwapchainKHR(d, swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

void WindowTarget::makeSwapchain(VkExtent2D wanted) {
    const VkDevice d = context_.device();
    context_.waitIdle();
    destroySwapchain();
    VkSurfaceCapabilitiesKHR caps;
    vkCheck(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(), surface_, &caps),
            "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    // The surface's own size where it has one (X11: the window's), else the framebuffer's.
    extent_ = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : wanted;
    extent_.width = std::clamp(extent_.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(extent_.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    minImageCount_ = std::max(2u, caps.minImageCount);
    uint32_t count = minImageCount_ + 1;
    if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = count;
    info.imageFormat = surfaceFormat_.format;
    info.imageColorSpace = surfaceFormat_.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always there; paced by the display
    info.clipped = VK_TRUE;
    vkCheck(vkCreateSwapchainKHR(d, &info, nullptr, &swapchain_), "vkCreateSwapchainKHR");
    uint32_t n = 0;
    vkCheck(vkGetSwapchainImagesKHR(d, swapchain_, &n, nullptr), "vkGetSwapchainImagesKHR");
    images_.resize(n);
    vkCheck(vkGetSwapchainImagesKHR(d, swapchain_, &n, images_.data()), "vkGetSwapchainImagesKHR");

    depthArena_ = std::make_unique<GpuArena>(context_, VkDeviceSize(1) << 20);
    attachments_ = createSceneAttachments(context_, *depthArena_, extent_, surfaceFormat_.format, samples_);
    VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkImage image : images_) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = surfaceFormat_.format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        views_.push_back(VK_NULL_HANDLE);
        vkCheck(vkCreateImageView(d, &view, nullptr, &views_.back()), "vkCreateImageView");
        framebuffers_.push_back(makeSceneFramebuffer(context_, renderPass_, attachments_, views_.back(), extent_));
        renderDone_.push_back(VK_NULL_HANDLE);
        vkCheck(vkCreateSemaphore(d, &semInfo, nullptr, &renderDone_.back()), "vkCreateSemaphore");
    }
    if (ui_) ImGui_ImplVulkan_SetMinImageCount(minImageCount_);
    stale_ = false;
    ++swapchainsMade_;
}

void WindowTarget::beginUi() { beginUi(nullptr); }

void WindowTarget::beginUi(const std::function<void(ImGuiIO&)>& input) {
    if (!ui_ || uiFrameOpen_) return;
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (input) input(ImGui::GetIO());  // after GLFW's backend has read the mouse, before ImGui does
    ImGui::NewFrame();
    uiFrameOpen_ = true;
}

bool WindowTarget::drawFrame(Renderer& renderer, const RenderScene& scene, const Camera& camera, VkExtent2D framebuffer) {
    return drawFrame({View{&renderer, &scene, camera, {{0, 0}, framebuffer}}}, framebuffer);
}

bool WindowTarget::drawFrame(const std::vector<View>& views, VkExtent2D framebuffer,
                             const std::vector<Backdrop>& backdrops) {
    for (size_t i = 0; i < views.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (views[i].renderer == views[j].renderer)
                throw std::logic_error("WindowTarget::drawFrame: two views share one renderer");
    const VkDevice d = context_.device();
    // The UI's frame ends whether or not this frame is drawn, so the next can begin.
    ImDrawData* ui = nullptr;
    if (uiFrameOpen_) {
        ImGui::Render();
        ui = ImGui::GetDrawData();
        uiFrameOpen_ = false;
    }
    if (framebuffer.width == 0 || framebuffer.height == 0) return false;  // minimised
    if (stale_ || framebuffer.width != extent_.width || framebuffer.height != extent_.height) makeSwapchain(framebuffer);

    // Through the context, so a lost or hung GPU is an error with a reason, never a wait forever.
    vkCheck(context_.waitFor(frameDone_), "vkWaitForFences");
    uint32_t image = 0;
    VkResult acquired =
        vkAcquireNextImageKHR(d, swapchain_, GpuContext::kGpuTimeoutNs, imageReady_, VK_NULL_HANDLE, &image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        stale_ = true;  // made again next frame; this one is skipped
        return false;
    }
    if (acquired == VK_SUBOPTIMAL_KHR) stale_ = true;
    else vkCheck(acquired, "vkAcquireNextImageKHR");

    std::vector<Renderer::Prepared> prepared;  // after the fence: nothing reads their buffers now
    for (const View& v : views) prepared.push_back(v.renderer->prepare(*v.scene, v.camera));
    vkCheck(vkResetCommandBuffer(cmd_, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkCheck(vkBeginCommandBuffer(cmd_, &begin), "vkBeginCommandBuffer");
    beginScenePass(cmd_, renderPass_, framebuffers_[image], extent_, kBackground);
    recordBackdrops(cmd_, backdrops, extent_);
    for (size_t i = 0; i < views.size(); ++i) {
        // The views' rectangles were given for `framebuffer`; the swapchain was just made at
        // that size, so they fit (clamped all the same: a rectangle outside is a validation error).
        VkRect2D area = views[i].area;
        area.offset.x = std::min<int32_t>(area.offset.x, int32_t(extent_.width));
        area.offset.y = std::min<int32_t>(area.offset.y, int32_t(extent_.height));
        area.extent.width = std::min(area.extent.width, extent_.width - uint32_t(area.offset.x));
        area.extent.height = std::min(area.extent.height, extent_.height - uint32_t(area.offset.y));
        if (area.extent.width == 0 || area.extent.height == 0) continue;
        if (i > 0) {
            VkClearAttachment clear[2]{};
            clear[0].aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
            clear[0].colorAttachment = 0;
            clear[0].clearValue.color = kPanelColour;
            clear[1].aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
            clear[1].clearValue.depthStencil = {1.0f, 0};
            const VkClearRect rect{area, 0, 1};
            vkCmdClearAttachments(cmd_, 2, clear, 1, &rect);
        }
        views[i].renderer->recordArea(cmd_, *pipelines_, prepared[i], area, views[i].extras);
    }
    if (ui) ImGui_ImplVulkan_RenderDrawData(ui, cmd_);
    vkCmdEndRenderPass(cmd_);
    vkCheck(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
    checkUiResult("ImGui_ImplVulkan_RenderDrawData");

    const VkPipelineStageFlags wait = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &imageReady_;
    submit.pWaitDstStageMask = &wait;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &renderDone_[image];
    // Reset only now: a frame whose recording threw (a pipeline that could not be made, a scene
    // refused) leaves the fence signalled, so the next frame does not wait on it forever.
    vkCheck(vkResetFences(d, 1, &frameDone_), "vkResetFences");
    vkCheck(context_.submit(submit, frameDone_), "vkQueueSubmit");

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &renderDone_[image];
    present.swapchainCount = 1;
    present.pSwapchains = &swapchain_;
    present.pImageIndices = &image;
    const VkResult presented = vkQueuePresentKHR(context_.queue(), &present);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) stale_ = true;
    else vkCheck(presented, "vkQueuePresentKHR");
    return true;
}

}  // namespace fa::render
