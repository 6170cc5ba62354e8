#pragma once
// A picture on the CPU: what the renderer reads back and the simulator runtime copies out of a
// swapchain, row-major from the top-left pixel, 4 bytes a pixel (sRGB RGBA8).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fa::render {

struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;

    const std::uint8_t* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
};

}  // namespace fa::render
