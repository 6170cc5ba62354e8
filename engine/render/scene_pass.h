#pragma once
// The render pass every target draws the scene in, and its attachments, made in one place for
// the offscreen target (render_target.h) and the window (window_target.h): one subpass with a
// colour and a depth-stencil attachment (the mirror needs the stencil), cleared; multisampled,
// the colour is drawn into a transient multisampled image and resolved into the picture at the
// end of the pass.
//
// Attachment order: single-sampled [picture, depth]; multisampled [multisampled colour, depth,
// picture (the resolve)].
#include <vulkan/vulkan.h>

#include "gpu_memory.h"

namespace fa::render {

class GpuContext;

enum class PictureUse {
    Readback,  // copied to a buffer after the pass (TRANSFER_SRC_OPTIMAL), the same image each picture
    Present,   // a swapchain image (PRESENT_SRC_KHR), acquired before the pass
    // Another's image, handed over and back in COLOR_ATTACHMENT_OPTIMAL, single-sampled, with a
    // depth-stencil image of theirs whose depth is kept (an OpenXR runtime's swapchains).
    Handed,
};

// Throws GpuError. Handed wants one sample.
VkRenderPass makeScenePass(const GpuContext& context, VkFormat colour, VkSampleCountFlagBits samples, PictureUse use);

// The depth-stencil and, when multisampled, the multisampled colour: what a target holds
// besides the picture itself.
struct SceneAttachments {
    GpuImage depth;
    GpuImage multisampled;  // empty when single-sampled
};
SceneAttachments createSceneAttachments(const GpuContext& context, GpuArena& arena, VkExtent2D extent, VkFormat colour,
                                        VkSampleCountFlagBits samples);
void destroySceneAttachments(const GpuContext& context, SceneAttachments& attachments);

// Begins the pass on `framebuffer` over the whole of `extent`: the colour cleared to
// `background`, the depth to 1 and the stencil to 0 (the state every scene's steps start from).
void beginScenePass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer, VkExtent2D extent,
                    const VkClearColorValue& background);

// A framebuffer of the pass, the picture's view in its place.
VkFramebuffer makeSceneFramebuffer(const GpuContext& context, VkRenderPass pass, const SceneAttachments& attachments,
                                   VkImageView picture, VkExtent2D extent);

}  // namespace fa::render
