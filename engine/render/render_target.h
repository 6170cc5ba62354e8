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
#include "rgba_image.h"

namespace fa::render {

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

// Pictures drawn into images someone else owns: an OpenXR runtime's swapchain images
// (xr_vulkan_plugin.h). Single-sampled, as the images are what the display shows and a
// runtime's depth images have one sample; the depth image has a stencil (the mirror's mask).
// Both stay in COLOR_ATTACHMENT_OPTIMAL and DEPTH_STENCIL_ATTACHMENT_OPTIMAL before and after
// the pass, as XR_KHR_vulkan_enable2 hands them over and wants them back. One framebuffer per
// pair of a colour and a depth image, since the two swapchains are acquired independently.
// The images must outlive the target.
class ImageTarget {
public:
    // Throws GpuError.
    ImageTarget(const GpuContext& context, uint32_t width, uint32_t height, VkFormat colourFormat,
                const std::vector<VkImage>& colourImages, VkFormat depthStencilFormat,
                const std::vector<VkImage>& depthImages);
    ~ImageTarget();
    ImageTarget(const ImageTarget&) = delete;
    ImageTarget& operator=(const ImageTarget&) = delete;

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    VkRenderPass renderPass() const { return renderPass_; }
    VkFramebuffer framebuffer(size_t colourImage, size_t depthImage) const {
        return framebuffers_.at(colourImage * depthCount_ + depthImage);
    }

private:
    void destroy();

    const GpuContext& context_;
    uint32_t width_, height_;
    size_t depthCount_ = 0;
    std::vector<VkImageView> views_;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    std::vector<VkFramebuffer> framebuffers_;
};

}  // namespace fa::render
