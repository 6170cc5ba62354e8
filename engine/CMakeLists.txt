# What runs every frame and talks to the outside: file formats, tracking sources (the
# simulated user).
add_library(fa_engine STATIC
  accuracy_evaluation.cpp
  affine_products.cpp
  cpu_dispatch.cpp
  atomic_file.cpp
  avatar_source.cpp
  avatar_gltf.cpp
  avatar_export.cpp
  avatar_export_bake.cpp
  avatar_export_extras.cpp
  avatar_export_vrm.cpp
  basketball_game.cpp
  bvh_writer.cpp
  osc_packet.cpp
  vmc_pose.cpp
  vmc_sender.cpp
  avatar_gltf_file.cpp
  avatar_gltf_mesh.cpp
  calibration_truth.cpp
  glb_writer.cpp
  headset_exercises.cpp
  humanoid_mapping.cpp
  image_decode.cpp
  joints_csv.cpp
  mesh_simplify.cpp
  panel_layout.cpp
  pose_solver.cpp
  pose_solver_turns.cpp
  procedural_avatar.cpp
  procedural_body.cpp
  procedural_field.cpp
  procedural_mesh.cpp
  procedural_proportions.cpp
  profile_io.cpp
  recording_io.cpp
  role_samples.cpp
  simulated_body.cpp
  simulated_user.cpp
  simulation.cpp
  simulation_outages.cpp
  simulation_scripts.cpp
  simulation_prompted.cpp
  simulation_prompted_exercises.cpp
  skinning.cpp
  spring_bone_job.cpp
  spring_bone_animator.cpp
  spring_bones_gltf.cpp
  svg_plot.cpp
  touch_prompts.cpp
  two_bone_ik.cpp
  two_bone_ik_x4.cpp
)
target_include_directories(fa_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The fuzzers' readers (tests/fuzz): recordings, profiles, JOINTS.csv, glTF and VRM avatars
# with their images. Coverage for libFuzzer here only.
if(FA_FUZZ)
  set_source_files_properties(recording_io.cpp profile_io.cpp joints_csv.cpp avatar_gltf.cpp avatar_gltf_file.cpp
                              avatar_gltf_mesh.cpp humanoid_mapping.cpp spring_bones_gltf.cpp image_decode.cpp
                              PROPERTIES COMPILE_OPTIONS "${FA_FUZZ_COVERAGE}")
endif()
target_link_libraries(fa_engine PUBLIC fa_calibration PRIVATE fa::json fa::images)
# The six user paths' one vocabulary (user_path.h), header only, for engine/xr and the simulator.
add_library(fa_user_path INTERFACE)
target_include_directories(fa_user_path INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_user_path INTERFACE fa_calibration)
# The Vulkan renderer, a library of its own: what needs no GPU does not link Vulkan.
add_subdirectory(cohort)
add_subdirectory(render)

# The simulator runtime (a shared library) links this code too.
set_target_properties(fa_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(fa_calibration PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(fa_render PROPERTIES POSITION_INDEPENDENT_CODE ON)  # for encodePng, vkResultName

add_subdirectory(xr)
add_subdirectory(xr_simulator)
