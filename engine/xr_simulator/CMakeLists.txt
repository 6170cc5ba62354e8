# The simulator runtime: an OpenXR runtime in a shared library that Debian's Khronos loader
# loads through a runtime manifest (XR_RUNTIME_JSON), playing a recording or the built-in
# simulated user as a headset, two controllers and three VIVE trackers.
find_package(Vulkan REQUIRED)
add_subdirectory(user)
add_library(fitted-avatars-simulator SHARED
  runtime_entry.cpp
  sim_actions.cpp
  sim_environment.cpp
  sim_instance.cpp
  sim_layers.cpp
  sim_reserial.cpp
  sim_session.cpp
  sim_sources.cpp
  sim_spaces.cpp
  sim_swapchain.cpp
  sim_vulkan.cpp
)
# The runtime implements the API under its own names; the loader's prototypes stay out.
target_compile_definitions(fitted-avatars-simulator PRIVATE XR_NO_PROTOTYPES)
target_include_directories(fitted-avatars-simulator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Headers only: the runtime must not link the loader it is loaded by. Vulkan's loader it
# does link: XR_KHR_vulkan_enable2 has it make swapchain images on the application's device
# (the same loader, already in the process). fa_vk_util (the renderer's small Vulkan utility
# library, not the renderer) for vkResultName, the image barrier and encodePng; fa_avatar_make
# for the presets' names only (procedural_proportions.cpp, not the mesher).
target_link_libraries(fitted-avatars-simulator PRIVATE fa::openxr_headers fa_vk_util fa_sim_user fa_sim fa_exercises fa_io
                      fa_avatar_make fa_user_path fa_calibration Vulkan::Vulkan)
# Only xrNegotiateLoaderRuntimeInterface is exported: the application links the same engine
# code statically, and two copies must never bind to each other's symbols.
target_link_options(fitted-avatars-simulator PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,-Bsymbolic)
set_target_properties(fitted-avatars-simulator PROPERTIES
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app
  PREFIX lib)

# The runtime manifest beside the fitted-avatars executable, naming the library by a path
# relative to the manifest (the loader resolves it so), so the build folder can move.
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/app/fitted-avatars-simulator.json CONTENT
"{
    \"file_format_version\": \"1.0.0\",
    \"runtime\": {
        \"name\": \"fitted-avatars simulator\",
        \"library_path\": \"./$<TARGET_FILE_NAME:fitted-avatars-simulator>\"
    }
}
")
set(FA_XR_SIMULATOR_MANIFEST ${CMAKE_BINARY_DIR}/app/fitted-avatars-simulator.json
    CACHE INTERNAL "the simulator runtime's manifest")
# OpenXR structures are filled the way the spec's samples do, `XrFoo info{XR_TYPE_FOO};`,
# which value-initialises the rest; -Wextra would warn at every one.
target_compile_options(fitted-avatars-simulator PRIVATE -Wno-missing-field-initializers)
