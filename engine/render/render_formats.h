#pragma once
// The formats of the offscreen target, in one place: the device selection checks them, the
// target and the pipelines use them.
#include <vulkan/vulkan.h>

namespace fa::render {

// sRGB so that the shaders light in linear space and the PNG holds display values.
constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_SRGB;

bool supportsColourTarget(VkPhysicalDevice device);
// D24_UNORM_S8_UINT, else D32_SFLOAT_S8_UINT (the mirror needs a stencil); UNDEFINED if neither.
VkFormat chooseDepthStencilFormat(VkPhysicalDevice device);

}  // namespace fa::render
