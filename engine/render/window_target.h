#pragma once
// A GLFW window as a target for the renderer: its surface, a swapchain made again whenever the
// window's size changes or the swapchain goes out of date, one frame in flight, and Dear ImGui
// (1.86, Debian's) drawn over the scene. A minimised window (a framebuffer of zero size) draws
// nothing until it comes back.
//
// The context must be built with presentTo(windowInstanceExtensions(), glfwPresentSupport()).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "backdrop.h"
#include "gpu_context.h"
#include "gpu_memory.h"
#include "pipelines.h"
#include "renderer.h"
#include "scene_pass.h"

struct GLFWwindow;
struct ImDrawData;
struct ImGuiIO;

namespace fa::render {

class UiBackend;

// What GpuContextBuilder::presentTo needs, from GLFW (glfwInit must have succeeded).
std::vector<std::string> windowInstanceExtensions();
GpuContextBuilder::PresentSupport glfwPresentSupport();

class WindowTarget {
public:
    // withUi: set up Dear ImGui on the window (its context, the GLFW and Vulkan backends).
    // samples: multisampling, resolved into the swapchain's image (the UI is multisampled
    // too); single-sampled by default, since lavapipe's multisampling is costly (README).
    static Built<std::unique_ptr<WindowTarget>> build(const GpuContext& context, GLFWwindow* window, bool withUi,
                                                      VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    ~WindowTarget();
    WindowTarget(const WindowTarget&) = delete;
    WindowTarget& operator=(const WindowTarget&) = delete;

    // With the UI: starts ImGui's frame; the caller then adds its widgets before drawFrame.
    void beginUi();
    // The same, with the mouse and keys GLFW gave ImGui replaced by `input` before the frame
    // starts: a test's clicks, through the same ImGui input a person's go through.
    void beginUi(const std::function<void(ImGuiIO&)>& input);
    // One frame: the scene from the camera, then the UI. framebuffer: the window's framebuffer
    // size now (glfwGetFramebufferSize); zero in either means minimised, and nothing is drawn.
    // Returns whether a frame was presented. Throws GpuError.
    bool drawFrame(Renderer& renderer, const RenderScene& scene, const Camera& camera, VkExtent2D framebuffer);

    // Several views in one frame, each in its own rectangle of the window, drawn in order: a
    // later view's rectangle is cleared first (colour to `panelColour`, depth and stencil), so a
    // panel can sit over the main view. Each view needs a renderer of its own (a renderer's
    // buffers hold one scene at a time). The rectangles must lie inside the framebuffer.
    struct View {
        Renderer* renderer = nullptr;
        const RenderScene* scene = nullptr;
        Camera camera;
        VkRect2D area{};
        const SceneExtras* extras = nullptr;  // made for renderPass() with samples(); none for none
    };
    // backdrops: cleared before the views (backdrop.h).
    bool drawFrame(const std::vector<View>& views, VkExtent2D framebuffer, const std::vector<Backdrop>& backdrops = {});

    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return surfaceFormat_.format; }
    int swapchainsMade() const { return swapchainsMade_; }
    VkSampleCountFlagBits samples() const { return samples_; }
    VkRenderPass renderPass() const { return renderPass_; }  // the same for every swapchain

private:
    explicit WindowTarget(const GpuContext& context);  // in the .cpp, where UiBackend is whole
    void makeSwapchain(VkExtent2D wanted);
    void destroySwapchain();

    const GpuContext& context_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSurfaceFormatKHR surfaceFormat_{};
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    std::unique_ptr<Pipelines> pipelines_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{0, 0};
    uint32_t minImageCount_ = 2;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkFramebuffer> framebuffers_;
    std::vector<VkSemaphore> renderDone_;   // one per swapchain image: presentation waits on it
    std::unique_ptr<GpuArena> depthArena_;  // one per swapchain, so a resize frees the old attachments
    SceneAttachments attachments_;          // depth-stencil, and the multisampled colour
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    VkSemaphore imageReady_ = VK_NULL_HANDLE;
    VkFence frameDone_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    std::unique_ptr<UiBackend> uiBackend_;  // ImGui's Vulkan backend, with the UI
    bool ui_ = false, uiFrameOpen_ = false, stale_ = false;
    int swapchainsMade_ = 0;
};

}  // namespace fa::render
