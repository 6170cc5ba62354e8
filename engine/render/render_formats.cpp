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
    // D24S8 first: four bytes a pixel where D32S8 takes eight (lavapipe stores it as 32-bit
    // float depth beside a padded stencil), so every depth and stencil test and clear reads and
    // writes half the memory; 24 bits hold the depth of a 0.05 to 60 m frustum (camera.cpp) to
    // well under a millimetre at the mirror's few metres. Not every GPU has it (AMD's lack it).
    for (VkFormat f : {VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT}) {
        VkFormatProperties p;
        vkGetPhysicalDeviceFormatProperties(device, f, &p);
        if (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return f;
    }
    return VK_FORMAT_UNDEFINED;
}

}  // namespace fa::render
