#pragma once
// The perspective cameras' clip planes (camera.cpp), metres from the eye: depth 0 at the near
// plane, 1 at the far one. The OpenXR depth layer tells the runtime these (xr_vulkan_plugin.cpp).
namespace fa::render {

constexpr double kPerspectiveNear = 0.05, kPerspectiveFar = 60.0;

}  // namespace fa::render
