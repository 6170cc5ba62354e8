#pragma once
// One way to describe an eye's swapchain to xrCreateSwapchain, for the graphics plugin and the
// tests that drive the runtime's swapchains by the raw API: a plain 2D image, single-sampled,
// one face, one array layer, one mip level. The format is the graphics API's (a VkFormat for
// XR_KHR_vulkan_enable2), so nothing here knows which API that is.
#include <openxr/openxr.h>

#include <cstdint>

namespace fa::xr {

inline XrSwapchainCreateInfo swapchainCreateInfo(int64_t format, XrSwapchainUsageFlags usage, uint32_t width,
                                                 uint32_t height) {
    XrSwapchainCreateInfo info{XR_TYPE_SWAPCHAIN_CREATE_INFO};
    info.usageFlags = usage;
    info.format = format;
    info.sampleCount = 1;
    info.width = width;
    info.height = height;
    info.faceCount = 1;
    info.arraySize = 1;
    info.mipCount = 1;
    return info;
}

}  // namespace fa::xr
