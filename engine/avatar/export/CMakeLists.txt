# export (issue 19), offline: the source avatar's own glTF document edited to the fitted
# skeleton (joints moved, skinned meshes baked with the animation's own palette, inverse binds
# recomputed, VRM lengths scaled, the licence checked, the calibration in extras).
add_library(fa_avatar_export STATIC avatar_export.cpp avatar_export_bake.cpp avatar_export_extras.cpp
                                    avatar_export_vrm.cpp)
target_include_directories(fa_avatar_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_avatar_export PUBLIC fa_avatar fa_calibration PRIVATE fa_anim fa::json)
