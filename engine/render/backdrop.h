#pragma once
// Rectangles of flat colour cleared as a frame's render pass begins, before any view is drawn:
// the background of a UI panel that no view lies under. ImGui would otherwise blend its window
// background over the whole rectangle every frame, which on lavapipe is the dearest 2 ms of the
// desktop session's frame; a clear with nothing drawn yet costs it next to nothing.
#include <algorithm>
#include <vector>

#include <vulkan/vulkan.h>

namespace fa::render {

struct Backdrop {
    VkRect2D area{};
    VkClearColorValue colour{};  // linear, as a clear colour is
};

// Inside a render pass of `extent` whose attachment 0 is the colour; rectangles clamped to it.
inline void recordBackdrops(VkCommandBuffer cmd, const std::vector<Backdrop>& backdrops, VkExtent2D extent) {
    for (const Backdrop& b : backdrops) {
        VkRect2D area = b.area;
        area.offset.x = std::clamp<int32_t>(area.offset.x, 0, int32_t(extent.width));
        area.offset.y = std::clamp<int32_t>(area.offset.y, 0, int32_t(extent.height));
        area.extent.width = std::min(area.extent.width, extent.width - uint32_t(area.offset.x));
        area.extent.height = std::min(area.extent.height, extent.height - uint32_t(area.offset.y));
        if (area.extent.width == 0 || area.extent.height == 0) continue;
        VkClearAttachment clear{};
        clear.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
        clear.colorAttachment = 0;
        clear.clearValue.color = b.colour;
        const VkClearRect rect{area, 0, 1};
        vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
    }
}

}  // namespace fa::render
