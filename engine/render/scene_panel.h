#pragma once
// The headset's in-scene panel (issue 7): a Dear ImGui context of its own drawn offscreen
// into a colour image (ImGui 1.86's Vulkan backend, one sample, R8G8B8A8_UNORM, as ImGui's
// colours are sRGB-encoded values), and that picture drawn into the eyes' images as the
// scene's PanelQuad, with the scene's PointerRays as thin ribbons, in a pass of its own after
// the scene's, depth tested against it and writing depth (so the runtime's depth layer has the
// panel too). The panel knows nothing of what it shows: the caller builds the ImGui frame
// between beginUi and endUi with ordinary ImGui calls, in panel pixels (panel_layout.h).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <optional>

#include <glm/glm.hpp>

#include "camera.h"
#include "gpu_context.h"
#include "gpu_memory.h"
#include "scene.h"

struct ImGuiContext;
struct ImDrawData;

namespace fa::render {

class ScenePanel {
public:
    // A width x height pixel picture; eye images of `colourFormat` with `depthFormat` depth,
    // one sample, in COLOR_ATTACHMENT_OPTIMAL and DEPTH_STENCIL_ATTACHMENT_OPTIMAL before and
    // after (render_target.h's ImageTarget). Fails with the reason.
    static Built<std::unique_ptr<ScenePanel>> build(const GpuContext& context, uint32_t width, uint32_t height,
                                                    VkFormat colourFormat, VkFormat depthFormat);
    ~ScenePanel();
    ScenePanel(const ScenePanel&) = delete;
    ScenePanel& operator=(const ScenePanel&) = delete;

    // An ImGui frame in the panel's context (made current; the one before is current again
    // after endUi). mouse: the pointer in panel pixels, none where nothing points at it;
    // mouseDown: the pointing controller's trigger, taken as the left button. dt: seconds since
    // the last frame.
    void beginUi(std::optional<glm::vec2> mouse, bool mouseDown, double dt);
    // Ends the frame; its draw data is drawn into the picture by the next recordPicture, unless
    // it would draw the same picture as the one there.
    void endUi();
    // Whether a picture has been drawn, so that the quad has something to show.
    bool hasPicture() const { return pictureDrawn_; }
    // How many times the picture was drawn (it is drawn again only when it changes).
    int picturesDrawn() const { return picturesDrawn_; }

    // Into `cmd`, outside any render pass: the last ended ImGui frame into the picture (nothing
    // when no new frame was ended since the last call). The picture is then ready to sample.
    void recordPicture(VkCommandBuffer cmd);
    // Into `cmd`, outside any render pass: the scene's panel and pointer rays over what the
    // scene's pass left in `framebuffer` (an ImageTarget's, `extent` its size), seen by
    // `camera`. Nothing for a scene without a panel or before the first picture.
    void recordInto(VkCommandBuffer cmd, VkFramebuffer framebuffer, VkExtent2D extent, const RenderScene& scene,
                    const Camera& camera) const;

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }

private:
    explicit ScenePanel(const GpuContext& context) : context_(context) {}
    void destroy();

    const GpuContext& context_;
    uint32_t width_ = 0, height_ = 0;
    std::unique_ptr<GpuArena> arena_;
    GpuImage picture_;
    VkRenderPass picturePass_ = VK_NULL_HANDLE, overlayPass_ = VK_NULL_HANDLE;
    VkFramebuffer pictureFramebuffer_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;  // ImGui's font set and the picture's set
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorSet pictureSet_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    ImGuiContext* ui_ = nullptr;
    ImGuiContext* previous_ = nullptr;  // current before beginUi
    bool backend_ = false;              // ImGui's Vulkan backend initialised
    bool frameOpen_ = false, frameEnded_ = false, pictureDrawn_ = false;
    std::uint64_t drawnHash_ = 0, pendingHash_ = 0;  // of the draw data drawn, and of the last ended
    int picturesDrawn_ = 0;
};

}  // namespace fa::render
