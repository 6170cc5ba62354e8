# Avatars from glTF and VRM: the skeleton, the skinned mesh, textures and spring bones.
add_library(fa_avatar STATIC avatar_gltf.cpp avatar_gltf_file.cpp avatar_gltf_mesh.cpp humanoid_mapping.cpp
                             image_decode.cpp spring_bones_gltf.cpp)
target_include_directories(fa_avatar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# tinygltf's implementation: alone, not in a unity batch whose other files include its header first.
set_source_files_properties(avatar_gltf_file.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(fa_avatar PUBLIC fa_calibration PRIVATE fa_io fa::json fa::images)
# The fuzzers' readers (tests/fuzz): glTF and VRM avatars with their images.
if(FA_FUZZ)
  set_source_files_properties(avatar_gltf.cpp avatar_gltf_file.cpp avatar_gltf_mesh.cpp humanoid_mapping.cpp
                              spring_bones_gltf.cpp image_decode.cpp PROPERTIES COMPILE_OPTIONS "${FA_FUZZ_COVERAGE}")
endif()
add_subdirectory(make)
add_subdirectory(export)
