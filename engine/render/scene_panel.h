#pragma once
// The headset's in-scene panel (issue 7): a Dear ImGui context of its own drawn offscreen
// into a colour image (ImGui 1.86's Vulkan backend, one sample, R8G8B8A8_UNORM, as ImGui's
// colours are sRGB-encoded values), and that picture drawn as the scene's PanelQuad, with the
// scene's PointerRays as thin ribbons, among the scene's own draws (the renderer's SceneExtras),
// depth tested and writing depth (so the runtime's depth layer has the panel too). Like any
// object in the room it is seen in the mirror: its quad is drawn again through the mirror's
// reflection inside the glass, its text reading backwards there (panel_layout.h stands it
// beside the glass and a little in front of its plane, so the reflection shows from the side
// or close to the glass). The rays are a pointer's aid, not objects: they are not reflected.
// The panel knows nothing of what it shows: the caller builds the ImGui frame between beginUi
// and endUi with ordinary ImGui calls, in panel pixels (panel_layout.h).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <optional>

#include <glm/glm.hpp>

#include "camera.h"
#include "gpu_context.h"
#include "gpu_memory.h"
#include "renderer.h"
#include "scene.h"

struct ImGuiContext;
struct ImDrawData;

namespace fa::render {

// The panel's pipelines for one render pass the scene is drawn in (scene_pass.h's: subpass 0,
// a depth-stencil attachment whose stencil marks the mirror's glass): the quad and the rays
// directly, and the quad through the reflection, inside the glass. ScenePanel::pipelinesFor
// makes them; they must not outlive the panel.
class PanelPipelines {
public:
    ~PanelPipelines();
    PanelPipelines(const PanelPipelines&) = delete;
    PanelPipelines& operator=(const PanelPipelines&) = delete;

private:
    friend class ScenePanel;
    explicit PanelPipelines(VkDevice device) : device_(device) {}
    VkDevice device_;
    VkPipeline direct_ = VK_NULL_HANDLE, reflected_ = VK_NULL_HANDLE;
};

class ScenePanel {
public:
    // A width x height pixel picture. Fails with the reason.
    static Built<std::unique_ptr<ScenePanel>> build(const GpuContext& context, uint32_t width, uint32_t height);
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
    // The pipelines for `renderPass` (`samples` its attachments'). Throws GpuError.
    std::unique_ptr<PanelPipelines> pipelinesFor(VkRenderPass renderPass, VkSampleCountFlagBits samples) const;
    // The scene's panel and pointer rays seen by `camera`, as the renderer's extras for a picture
    // of `scene` drawn in the pass `pipelines` were made for: the quad through the reflection
    // where the scene has a mirror, clipped to the user's side of the glass's plane as the
    // reflected room is (renderer.h); the quad and the rays directly. Nothing for a scene without
    // a panel or before the first picture. The draws keep references to all four arguments.
    SceneExtras extras(const PanelPipelines& pipelines, const RenderScene& scene, const Camera& camera) const;

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }

private:
    explicit ScenePanel(const GpuContext& context) : context_(context) {}
    void destroy();

    const GpuContext& context_;
    uint32_t width_ = 0, height_ = 0;
    std::unique_ptr<GpuArena> arena_;
    GpuImage picture_;
    VkRenderPass picturePass_ = VK_NULL_HANDLE;
    VkFramebuffer pictureFramebuffer_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;  // ImGui's font set and the picture's set
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorSet pictureSet_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    ImGuiContext* ui_ = nullptr;
    ImGuiContext* previous_ = nullptr;  // current before beginUi
    bool backend_ = false;              // ImGui's Vulkan backend initialised
    bool frameOpen_ = false, frameEnded_ = false, pictureDrawn_ = false;
    std::uint64_t drawnHash_ = 0, pendingHash_ = 0;  // of the draw data drawn, and of the last ended
    int picturesDrawn_ = 0;
};

}  // namespace fa::render
