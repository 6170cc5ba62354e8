#include "render_target.h"

#include <cstring>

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

}  // namespace fa::render
