#pragma once
// Pictures as PNG (stb_image_write, Debian's libstb-dev), bytes in memory so that the caller
// writes them atomically (atomic_file.h).
#include <string>

#include "rgba_image.h"

namespace fa::render {

std::string encodePng(const RgbaImage& image);

}  // namespace fa::render
