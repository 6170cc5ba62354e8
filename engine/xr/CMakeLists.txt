# The OpenXR program (hello_xr's split: no graphics API here) and the live runtime as a source
# of calibration's frames. It talks to whatever runtime the Khronos loader finds.
add_library(fa_xr STATIC
  device_continuity.cpp
  xr_check.cpp
  xr_device_source.cpp
  xr_input.cpp
  xr_program.cpp
  xr_runtime_probe.cpp
)
target_include_directories(fa_xr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_xr PUBLIC fa_calibration fa_user_path fa::openxr_loader)
# OpenXR structures are filled the way the spec's samples do, `XrFoo info{XR_TYPE_FOO};`,
# which value-initialises the rest; -Wextra would warn at every one.
target_compile_options(fa_xr PRIVATE -Wno-missing-field-initializers)
