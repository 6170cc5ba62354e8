# The file formats: recordings, profiles, JOINTS.csv, BVH, and the file writer they share.
add_library(fa_io STATIC atomic_file.cpp bvh_writer.cpp joints_csv.cpp profile_io.cpp recording_io.cpp role_samples.cpp)
target_include_directories(fa_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_io PUBLIC fa_calibration PRIVATE fa::json)
# The fuzzers' readers (tests/fuzz): coverage for libFuzzer here only.
if(FA_FUZZ)
  set_source_files_properties(recording_io.cpp profile_io.cpp joints_csv.cpp
                              PROPERTIES COMPILE_OPTIONS "${FA_FUZZ_COVERAGE}")
endif()
