# libFuzzer target for the file readers: `CXX=clang++-14 cmake -DFA_FUZZ=ON ...`. The top-level
# CMakeLists then builds every library with ASan and UBSan, and the readers the fuzzers call
# (engine/CMakeLists.txt) with -fsanitize=fuzzer-no-link as well, so that the fuzzer sees
# coverage inside them; only these targets link the fuzzer itself.
if(NOT FA_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FA_FUZZ needs clang (libFuzzer), e.g. CXX=clang++-14")
endif()

add_executable(fuzz_readers fuzz_readers.cpp)
target_link_libraries(fuzz_readers PRIVATE fa_engine fa_calibration)
target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_readers PRIVATE -fsanitize=fuzzer,address,undefined)

# libFuzzer adds what it finds to the first corpus directory: give it one in the build tree
# and read the seeds from the source tree after it, so that a test run never dirties sources.
set(FA_FUZZ_WORK_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(MAKE_DIRECTORY ${FA_FUZZ_WORK_CORPUS})
# CI's run is the same run each time: a fixed seed and a fixed number of inputs (about 30 s on
# one core of the CI machine), from the seeds alone (the work folder emptied first), capped at
# 90 s where the machine is slow. tests/fuzz/explore.sh runs them with a random seed, for longer.
set(FA_FUZZ_FIXED -seed=1 -max_total_time=90)
add_test(NAME fuzz_readers_fixed
  COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && shift && exec \"$@\"" fuzz
          ${FA_FUZZ_WORK_CORPUS} $<TARGET_FILE:fuzz_readers> ${FA_FUZZ_FIXED} -runs=250000
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/readers.dict
          -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/readers-
          ${FA_FUZZ_WORK_CORPUS} ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz_readers_fixed PROPERTIES TIMEOUT 180 COST 100)

# The glTF avatar loader (engine/avatar/avatar_gltf.h), seeded with a tiny valid .glb and .gltf.
add_executable(fuzz_avatar fuzz_avatar.cpp)
target_link_libraries(fuzz_avatar PRIVATE fa_engine fa_calibration)
target_compile_options(fuzz_avatar PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_avatar PRIVATE -fsanitize=fuzzer,address,undefined)
set(FA_FUZZ_AVATAR_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/avatar_corpus)
file(MAKE_DIRECTORY ${FA_FUZZ_AVATAR_CORPUS})
add_test(NAME fuzz_avatar_fixed
  COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && shift && exec \"$@\"" fuzz
          ${FA_FUZZ_AVATAR_CORPUS} $<TARGET_FILE:fuzz_avatar> ${FA_FUZZ_FIXED} -runs=100000
          -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/avatar-
          ${FA_FUZZ_AVATAR_CORPUS} ${CMAKE_CURRENT_SOURCE_DIR}/avatar_corpus)
set_tests_properties(fuzz_avatar_fixed PROPERTIES TIMEOUT 180 COST 100)
