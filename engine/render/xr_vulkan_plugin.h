#pragma once
// The renderer as the OpenXR program's graphics plugin (xr_graphics.h), with
// XR_KHR_vulkan_enable2: the runtime creates the Vulkan instance and device the renderer
// describes and chooses the physical device; the plugin makes one colour and one depth-stencil
// swapchain per eye at the runtime's recommended size, and each frame draws the scene it was
// last given (room, mirror, devices, avatar) from each located eye into them, handing back one
// projection layer; where the runtime offers XR_KHR_composition_layer_depth, each view carries
// its depth image too (XrCompositionLayerDepthInfoKHR), for the runtime's reprojection. It
// knows no session logic: when to render and what the scene holds are the
// caller's.
#include <vulkan/vulkan.h>
// XR_KHR_vulkan_enable2's structures (openxr_platform.h) need Vulkan's types first.
#ifndef XR_USE_GRAPHICS_API_VULKAN
#define XR_USE_GRAPHICS_API_VULKAN
#endif
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "avatar.h"
#include "gpu_context.h"
#include "renderer.h"
#include "scene.h"
#include "scene_panel.h"
#include "xr_graphics.h"

namespace fa::render {

struct XrVulkanPluginOptions {
    const Avatar* avatar = nullptr;  // drawn where a scene's palette asks for it; must outlive the plugin
    bool validation = false;         // VK_LAYER_KHRONOS_validation on the runtime-made instance
    // Where a window will draw on the same device (the spectator view): the window system's
    // instance extensions and present support, for GpuContextBuilder::presentTo, so that the
    // runtime makes the instance and the device with the surface and swapchain extensions.
    // No presentSupport: no window.
    std::vector<std::string> windowExtensions;
    GpuContextBuilder::PresentSupport presentSupport;
};

class XrVulkanPlugin : public xr::GraphicsPlugin {
public:
    explicit XrVulkanPlugin(XrVulkanPluginOptions options);
    ~XrVulkanPlugin() override;

    std::vector<std::string> instanceExtensions() const override;
    std::vector<std::string> optionalInstanceExtensions() const override;
    void instanceCreated(const std::set<std::string>& enabled) override;
    // Asks the runtime for its Vulkan requirements, has it create the instance and device,
    // builds the renderer on them. Throws XrFailure, GpuError, or std::runtime_error when the
    // runtime's Vulkan versions exclude the renderer's 1.1.
    const void* sessionBinding(XrInstance instance, XrSystemId system) override;
    // Nothing when the views are not located (no layer is then the right answer). Throws
    // XrFailure or GpuError.
    std::vector<const XrCompositionLayerBaseHeader*> renderFrame(XrSession session, const XrFrameState& frame,
                                                                 XrSpace stage) override;
    void releaseSession() override;

    // The avatar the scenes' palettes skin from the next frame on, in place of the options'
    // (the study's conditions switch it, `study --xr`); it must outlive the plugin. Only after
    // sessionBinding (std::logic_error before); throws as Renderer::setAvatar does.
    void setAvatar(const Avatar& avatar);
    // What the next frames show, in stage space. Its palette must match the avatar's joints.
    void setScene(RenderScene scene) { scene_ = std::move(scene); }
    const RenderScene& scene() const { return scene_; }
    // The in-scene panel (scene_panel.h), drawn where the scene has a PanelQuad, and in the
    // mirror: the caller builds its ImGui frame before endFrame. Null until sessionBinding.
    ScenePanel* panel() { return panel_.get(); }
    // Null until sessionBinding. The validation log is read from here.
    const GpuContext* context() const { return context_.get(); }
    int framesRendered() const { return framesRendered_; }
    // Frames not drawn because the runtime located the eyes at views that are not usable (a
    // pose or a field of view not finite, a quaternion far from unit length): no layer is
    // submitted for them, as for views not located.
    int unusableViews() const { return unusableViews_; }
    // Why the context was made without the window's extensions though they were asked for
    // (XrVulkanPluginOptions::presentSupport); empty when it has them or none were asked.
    const std::string& windowRefusal() const { return windowRefusal_; }
    // Whether the layers carry the eyes' depth (the runtime offered XR_KHR_composition_layer_depth).
    bool submitsDepth() const { return depthLayer_; }

private:
    struct Eye {
        XrSwapchain colour = XR_NULL_HANDLE, depth = XR_NULL_HANDLE;
        std::vector<VkImage> colourImages, depthImages;
        std::unique_ptr<ImageTarget> target;
    };
    void createSwapchains(XrSession session);

    XrVulkanPluginOptions options_;
    XrInstance instance_ = XR_NULL_HANDLE;
    XrSystemId system_ = XR_NULL_SYSTEM_ID;
    std::unique_ptr<GpuContext> context_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<Pipelines> pipelines_;  // for the eyes' single-sampled render passes
    std::unique_ptr<ScenePanel> panel_;
    std::unique_ptr<PanelPipelines> panelPipelines_;  // for the eyes' render passes
    XrGraphicsBindingVulkan2KHR binding_{XR_TYPE_GRAPHICS_BINDING_VULKAN2_KHR};
    std::array<Eye, 2> eyes_;
    uint32_t width_ = 0, height_ = 0;
    VkFormat colourFormat_ = VK_FORMAT_UNDEFINED;
    RenderScene scene_;
    std::array<XrCompositionLayerProjectionView, 2> views_{};
    std::array<XrCompositionLayerDepthInfoKHR, 2> depthInfo_{};  // chained to views_ when depthLayer_
    bool depthLayer_ = false;
    std::string windowRefusal_;
    XrCompositionLayerProjection layer_{XR_TYPE_COMPOSITION_LAYER_PROJECTION};
    int framesRendered_ = 0;
    int unusableViews_ = 0;
};

}  // namespace fa::render
