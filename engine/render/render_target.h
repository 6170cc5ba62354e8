#pragma once
// The offscreen picture: a colour attachment (RGBA8 sRGB) and a depth-stencil attachment (the
// stencil marks the mirror's region), multisampled where the device allows (the context's
// pictureSamples) and resolved into a single-sample colour image at the end of the pass, the
// render pass and framebuffer that draw into them, and a host-visible buffer the resolved
// colour is copied into for the CPU. No window is needed, so the
// same target works headless on lavapipe and on a GPU.
#include <cstdint>
#include <vector>

#include "gpu_memory.h"
#include "scene_pass.h"

namespace fa::render {

// What the CPU gets back: row-major from the top-left pixel, 4 bytes a pixel (sRGB RGBA8).
struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;

    const std::uint8_t* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
};

class OffscreenTarget {
public:
    // Throws GpuError.
    OffscreenTarget(const GpuContext& context, GpuArena& arena, uint32_t width, uint32_t height);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    VkRenderPass renderPass() const { return renderPass_; }
    VkFramebuffer framebuffer() const { return framebuffer_; }

    // After the render pass (which leaves the colour in TRANSFER_SRC_OPTIMAL): copy it to the
    // readback buffer and make it visible to the host.
    void recordReadback(VkCommandBuffer cmd) const;
    // Once the commands have completed.
    RgbaImage read() const;

private:
    void destroy();

    const GpuContext& context_;
    uint32_t width_, height_;
    GpuImage colour_;               // the picture (resolved into when multisampling)
    SceneAttachments attachments_;  // depth-stencil, multisampled colour
    GpuBuffer readback_;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
};

}  // namespace fa::render
