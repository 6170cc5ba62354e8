#include "render_formats.h"

#include <initializer_list>

namespace fa::render {

bool supportsColourTarget(VkPhysicalDevice device) {
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(device, kColourFormat, &p);
    const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
    return (p.optimalTilingFeatures & need) == need;
}

VkFormat chooseDepthStencilFormat(VkPhysicalDevice device) {
    for (VkFormat f : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
        VkFormatProperties p;
        vkGetPhysicalDeviceFormatProperties(device, f, &p);
        if (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return f;
    }
    return VK_FORMAT_UNDEFINED;
}

}  // namespace fa::render
