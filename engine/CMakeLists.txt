# The engine, one library per domain (engine/README.md, "Layout"); each links only the
# domains it uses. fa_engine is all of them, for the program and the tests.
add_subdirectory(io)
add_subdirectory(avatar)
add_subdirectory(anim)
add_subdirectory(sim)
add_subdirectory(exercises)
add_subdirectory(eval)
add_subdirectory(vmc)
add_subdirectory(replay)
add_library(fa_engine INTERFACE)
target_link_libraries(fa_engine INTERFACE fa_io fa_avatar fa_avatar_make fa_avatar_export fa_anim fa_sim fa_exercises fa_eval fa_vmc
                                           fa_replay fa_calibration)
# The six user paths' one vocabulary (user_path.h), header only, for engine/xr and the simulator.
add_library(fa_user_path INTERFACE)
target_include_directories(fa_user_path INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_user_path INTERFACE fa_calibration)
# The Vulkan renderer, a library of its own: what needs no GPU does not link Vulkan.
add_subdirectory(cohort)
add_subdirectory(render)

# The simulator runtime (a shared library) links this code too.
set_target_properties(fa_io fa_avatar fa_avatar_make fa_avatar_export fa_anim fa_sim fa_exercises fa_eval fa_vmc fa_replay
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(fa_calibration PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(xr)
add_subdirectory(xr_simulator)
