# What the renderer and the simulator runtime share of Vulkan and pictures, and nothing more:
# a VkResult's name and the failure check, an image barrier, a CPU picture and its PNG. The
# simulator runtime links this, not the renderer.
find_package(Vulkan REQUIRED)
add_library(fa_vk_util STATIC vk_check.cpp png_file.cpp)
target_include_directories(fa_vk_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# stb's implementation: alone (engine/avatar/CMakeLists.txt says why).
set_source_files_properties(png_file.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(fa_vk_util PUBLIC Vulkan::Vulkan)
set_target_properties(fa_vk_util PROPERTIES POSITION_INDEPENDENT_CODE ON)
