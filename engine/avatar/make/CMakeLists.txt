# Making avatars, offline: the procedural presets, the mesh simplifier, the .glb writer, and
# finding an avatar by preset name or file.
add_library(fa_avatar_make STATIC avatar_source.cpp glb_writer.cpp mesh_simplify.cpp procedural_avatar.cpp
                                  procedural_body.cpp procedural_field.cpp procedural_mesh.cpp procedural_proportions.cpp)
target_include_directories(fa_avatar_make PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# stb_image_write's implementation: alone (../CMakeLists.txt says why).
set_source_files_properties(glb_writer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(fa_avatar_make PUBLIC fa_avatar PRIVATE fa_io fa::json)
