#include "scene_pass.h"

#include "gpu_context.h"
#include "vk_builders.h"

namespace fa::render {

VkRenderPass makeScenePass(const GpuContext& context, VkFormat colour, VkSampleCountFlagBits samples, PictureUse use) {
    const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
    const bool readback = use == PictureUse::Readback, handed = use == PictureUse::Handed;
    if (handed && msaa) throw GpuError("a scene pass into handed-over images is single-sampled");
    VkAttachmentDescription attachments[3]{};
    attachments[0] = clearedColourAttachment(
        colour, readback ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    if (handed) attachments[0].initialLayout = attachments[0].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachments[1] = attachments[0];
    attachments[1].format = context.depthStencilFormat();
    attachments[1].samples = samples;
    // Handed over, the depth is the runtime's to use after the pass.
    attachments[1].storeOp = handed ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[1].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    if (handed) attachments[1].initialLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    if (msaa) {
        // Attachment 0 is then the multisampled colour, dropped after the pass; 2 the resolved
        // picture, which is kept.
        attachments[2] = attachments[0];
        attachments[2].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        attachments[0].samples = samples;
        attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        attachments[0].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkAttachmentReference colourRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkAttachmentReference resolveRef{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colourRef;
    subpass.pDepthStencilAttachment = &depthRef;
    if (msaa) subpass.pResolveAttachments = &resolveRef;

    VkSubpassDependency deps[2]{};
    uint32_t depCount = 1;
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT;
    deps[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    if (readback) {
        // Each picture reuses the attachments: its clears wait for the previous picture's
        // writes and copy; the copy after the pass waits for this pass's colour writes.
        deps[0].srcStageMask |= VK_PIPELINE_STAGE_TRANSFER_BIT;
        deps[0].srcAccessMask |= VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
        deps[1].srcSubpass = 0;
        deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
        deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
        deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        depCount = 2;
    } else if (handed) {
        // The clears wait for whatever last wrote or read the images (the previous frame, the
        // runtime's copy); after the pass, the runtime's reads wait on its own barrier.
        deps[0].srcStageMask |= VK_PIPELINE_STAGE_TRANSFER_BIT;
        deps[0].srcAccessMask |= VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        deps[0].dstAccessMask |= VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    } else if (msaa) {
        // A swapchain image is new to each frame (the clear waits for the acquire's semaphore,
        // signalled at the colour output stage, and for the last frame's depth writes), but the
        // multisampled colour is reused: its clear waits for the last frame's writes too.
        deps[0].srcAccessMask |= VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    }
    VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rp.attachmentCount = msaa ? 3 : 2;
    rp.pAttachments = attachments;
    rp.subpassCount = 1;
    rp.pSubpasses = &subpass;
    rp.dependencyCount = depCount;
    rp.pDependencies = deps;
    VkRenderPass pass = VK_NULL_HANDLE;
    vkCheck(vkCreateRenderPass(context.device(), &rp, nullptr, &pass), "vkCreateRenderPass");
    return pass;
}

SceneAttachments createSceneAttachments(const GpuContext& context, GpuArena& arena, VkExtent2D extent, VkFormat colour,
                                        VkSampleCountFlagBits samples) {
    SceneAttachments a;
    try {
        a.depth = createImage(context, arena, extent.width, extent.height, context.depthStencilFormat(),
                              VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, samples);
        if (samples != VK_SAMPLE_COUNT_1_BIT)
            a.multisampled = createImage(context, arena, extent.width, extent.height, colour,
                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                                         VK_IMAGE_ASPECT_COLOR_BIT, samples);
    } catch (...) {
        destroySceneAttachments(context, a);
        throw;
    }
    return a;
}

void destroySceneAttachments(const GpuContext& context, SceneAttachments& a) {
    destroyImage(context, a.multisampled);
    destroyImage(context, a.depth);
}

void beginScenePass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer, VkExtent2D extent,
                    const VkClearColorValue& background) {
    VkClearValue clears[2];
    clears[0].color = background;
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = pass;
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, extent};
    begin.clearValueCount = 2;  // a multisampled pass's resolved picture is not cleared
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
}

VkFramebuffer makeSceneFramebuffer(const GpuContext& context, VkRenderPass pass, const SceneAttachments& a,
                                   VkImageView picture, VkExtent2D extent) {
    const bool msaa = a.multisampled.view != VK_NULL_HANDLE;
    const VkImageView views[3] = {msaa ? a.multisampled.view : picture, a.depth.view, picture};
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.renderPass = pass;
    fb.attachmentCount = msaa ? 3 : 2;
    fb.pAttachments = views;
    fb.width = extent.width;
    fb.height = extent.height;
    fb.layers = 1;
    VkFramebuffer out = VK_NULL_HANDLE;
    vkCheck(vkCreateFramebuffer(context.device(), &fb, nullptr, &out), "vkCreateFramebuffer");
    return out;
}

}  // namespace fa::render
