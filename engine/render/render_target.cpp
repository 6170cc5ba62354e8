#include "render_target.h"

#include <cstring>
#include <string>

#include "gpu_context.h"
#include "render_formats.h"

namespace fa::render {

OffscreenTarget::OffscreenTarget(const GpuContext& context, GpuArena& arena, uint32_t width, uint32_t height)
    : context_(context), width_(width), height_(height) {
    try {
        colour_ = createImage(context, arena, width, height, kColourFormat,
                              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT);
        const VkSampleCountFlagBits samples = context.pictureSamples();
        attachments_ = createSceneAttachments(context, arena, {width, height}, kColourFormat, samples);
        readback_ = createBuffer(context, arena, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 MemoryUse::HostVisible);
        renderPass_ = makeScenePass(context, kColourFormat, samples, PictureUse::Readback);
        framebuffer_ = makeSceneFramebuffer(context, renderPass_, attachments_, colour_.view, {width, height});
    } catch (...) {
        destroy();
        throw;
    }
}

OffscreenTarget::~OffscreenTarget() { destroy(); }

void OffscreenTarget::destroy() {
    const VkDevice d = context_.device();
    if (framebuffer_) vkDestroyFramebuffer(d, framebuffer_, nullptr);
    if (renderPass_) vkDestroyRenderPass(d, renderPass_, nullptr);
    framebuffer_ = VK_NULL_HANDLE;
    renderPass_ = VK_NULL_HANDLE;
    destroyBuffer(context_, readback_);
    destroySceneAttachments(context_, attachments_);
    destroyImage(context_, colour_);
}

void OffscreenTarget::recordReadback(VkCommandBuffer cmd) const {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width_, height_, 1};
    vkCmdCopyImageToBuffer(cmd, colour_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &region);
    VkBufferMemoryBarrier barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = readback_.buffer;
    barrier.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &barrier, 0,
                         nullptr);
}

RgbaImage OffscreenTarget::read() const {
    RgbaImage out;
    out.width = static_cast<int>(width_);
    out.height = static_cast<int>(height_);
    out.pixels.resize(static_cast<size_t>(width_) * height_ * 4);
    // Host-coherent memory (gpu_memory.h): no invalidate needed.
    std::memcpy(out.pixels.data(), readback_.memory.mapped, out.pixels.size());
    return out;
}

ImageTarget::ImageTarget(const GpuContext& context, uint32_t width, uint32_t height, VkFormat colourFormat,
                         const std::vector<VkImage>& colourImages, VkFormat depthStencilFormat,
                         const std::vector<VkImage>& depthImages)
    : context_(context), width_(width), height_(height), depthCount_(depthImages.size()) {
    const VkDevice d = context.device();
    try {
        auto view = [&](VkImage image, VkFormat format, VkImageAspectFlags aspect) {
            VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
            info.image = image;
            info.viewType = VK_IMAGE_VIEW_TYPE_2D;
            info.format = format;
            info.subresourceRange = {aspect, 0, 1, 0, 1};
            VkImageView v = VK_NULL_HANDLE;
            vkCheck(vkCreateImageView(d, &info, nullptr, &v), "vkCreateImageView");
            views_.push_back(v);
        };
        for (VkImage i : colourImages) view(i, colourFormat, VK_IMAGE_ASPECT_COLOR_BIT);
        for (VkImage i : depthImages) view(i, depthStencilFormat, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);

        // The pass the other targets draw in, over images handed over and back as they are.
        if (depthStencilFormat != context.depthStencilFormat())
            throw GpuError("the depth-stencil images' format " + std::to_string(depthStencilFormat) +
                           " is not the renderer's " + std::to_string(context.depthStencilFormat()));
        renderPass_ = makeScenePass(context, colourFormat, VK_SAMPLE_COUNT_1_BIT, PictureUse::Handed);

        for (size_t c = 0; c < colourImages.size(); ++c)
            for (size_t k = 0; k < depthImages.size(); ++k) {
                VkImageView pair[2] = {views_[c], views_[colourImages.size() + k]};
                VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
                fb.renderPass = renderPass_;
                fb.attachmentCount = 2;
                fb.pAttachments = pair;
                fb.width = width;
                fb.height = height;
                fb.layers = 1;
                VkFramebuffer f = VK_NULL_HANDLE;
                vkCheck(vkCreateFramebuffer(d, &fb, nullptr, &f), "vkCreateFramebuffer");
                framebuffers_.push_back(f);
            }
    } catch (...) {
        destroy();
        throw;
    }
}

ImageTarget::~ImageTarget() { destroy(); }

void ImageTarget::destroy() {
    const VkDevice d = context_.device();
    for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(d, f, nullptr);
    framebuffers_.clear();
    if (renderPass_) vkDestroyRenderPass(d, renderPass_, nullptr);
    renderPass_ = VK_NULL_HANDLE;
    for (VkImageView v : views_) vkDestroyImageView(d, v, nullptr);
    views_.clear();
}

}  // namespace fa::render
