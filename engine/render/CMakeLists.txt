# The Vulkan renderer (issue 5), on the Vulkan API itself: context and device selection, a
# small memory arena, the offscreen target with readback, GPU skinning, the room, the devices,
# the planar mirror, the cameras and PNG output.
find_package(Vulkan REQUIRED)
find_program(FA_GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_subdirectory(vk_util)

# GLSL in shaders/ to SPIR-V at build time, each as a C array in a generated header that
# pipelines.cpp includes: the executable carries its shaders, nothing is installed beside it.
# A shader that does not compile fails the build.
set(fa_shader_headers)
foreach(shader scene.vert skinned.vert lit.frag avatar.frag mirror.frag panel.vert panel.frag)
  string(REPLACE "." "_" symbol ${shader})
  set(source ${PROJECT_SOURCE_DIR}/shaders/${shader})
  set(header ${CMAKE_CURRENT_BINARY_DIR}/shaders/${symbol}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/shaders
    COMMAND ${FA_GLSLANG_VALIDATOR} -V --target-env vulkan1.1 --vn fa_spv_${symbol} -o ${header} ${source}
    # lighting.glsl is #included by the lit shaders: a change to it remakes them all.
    DEPENDS ${source} ${PROJECT_SOURCE_DIR}/shaders/lighting.glsl
    COMMENT "glslangValidator ${shader}"
    VERBATIM)
  list(APPEND fa_shader_headers ${header})
endforeach()

add_library(fa_render STATIC
  avatar_coarse.cpp
  avatar_parts.cpp
  first_person.cpp
  avatar_textures.cpp
  camera.cpp
  glass_on_screen.cpp
  exercise_props.cpp
  gpu_context.cpp
  gpu_memory.cpp
  pipelines.cpp
  render_formats.cpp
  render_target.cpp
  renderer.cpp
  renderer_avatar.cpp
  scene_geometry.cpp
  scene_pass.cpp
  stage_scene.cpp
  vk_builders.cpp
  ${fa_shader_headers}
)
target_include_directories(fa_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fa_render PUBLIC fa_vk_util fa_avatar fa_anim fa_exercises Vulkan::Vulkan)
# Vulkan's idiom `VkXInfo info{VK_STRUCTURE_TYPE_X}` zero-fills the rest on purpose.
target_compile_options(fa_render PRIVATE -Wno-missing-field-initializers)

# The window target (GLFW, Dear ImGui): a library of its own, so that headless programs and
# tests never link a window system.
# Dear ImGui's Vulkan backend set up in a render pass of ours: the window target's and the
# full-frame benchmark's (which draws headless, without GLFW).
add_library(fa_render_ui STATIC ui_backend.cpp)
target_link_libraries(fa_render_ui PUBLIC fa_render PRIVATE fa::imgui)
target_compile_options(fa_render_ui PRIVATE -Wno-missing-field-initializers)

add_library(fa_render_window STATIC window_target.cpp)
target_link_libraries(fa_render_window PUBLIC fa_render PRIVATE fa_render_ui fa::glfw fa::imgui)
target_compile_options(fa_render_window PRIVATE -Wno-missing-field-initializers)

# The renderer as the OpenXR program's graphics plugin (XR_KHR_vulkan_enable2): a library of its
# own, so that what draws without a headset never links the OpenXR loader.
# The headset's in-scene panel: ImGui drawn offscreen and shown as a quad in the eyes.
add_library(fa_render_panel STATIC scene_panel.cpp)
target_include_directories(fa_render_panel PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fa_render_panel PUBLIC fa_render PRIVATE fa::imgui)
target_compile_options(fa_render_panel PRIVATE -Wno-missing-field-initializers)
add_dependencies(fa_render_panel fa_render)  # its shaders' headers are made with fa_render

add_library(fa_render_xr STATIC xr_vulkan_plugin.cpp)
target_link_libraries(fa_render_xr PUBLIC fa_render fa_render_panel fa_xr)
target_compile_options(fa_render_xr PRIVATE -Wno-missing-field-initializers)
