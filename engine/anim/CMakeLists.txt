# What runs every frame between the devices and the pixels: the pose solve (two-bone IK and
# spine FK), skinning palettes and spring bones, with their processor-specific copies.
add_library(fa_anim STATIC affine_products.cpp cpu_dispatch.cpp pose_solver.cpp pose_solver_turns.cpp skinning.cpp
                           spring_bone_animator.cpp spring_bone_job.cpp two_bone_ik.cpp two_bone_ik_x4.cpp)
target_include_directories(fa_anim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_anim PUBLIC fa_avatar fa_calibration)
