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

# CI's run is the same run each time: a fixed seed and a fixed number of inputs (about 30 s on
# one core of the CI machine), from the seeds alone (the work folder emptied first), capped at
# 90 s where the machine is slow. tests/fuzz/explore.sh runs them with a random seed, for longer.
set(FA_FUZZ_FIXED -seed=1 -max_total_time=90)

# The fuzzer NAME (NAME.cpp) and its test NAME_fixed: RUNS inputs from the seeds in the folder
# SEEDS here, crashes written as PREFIX-* in the build tree; ARGN: more libFuzzer options.
# libFuzzer adds what it finds to the first corpus directory: give it one in the build tree
# (SEEDS there) and read the seeds from the source tree after it, so that a test run never
# dirties sources.
function(fa_fuzzer name runs seeds prefix)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fa_engine fa_calibration)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${seeds})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${name}_fixed
    COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && shift && exec \"$@\"" fuzz
            ${work} $<TARGET_FILE:${name}> ${FA_FUZZ_FIXED} -runs=${runs} ${ARGN}
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${prefix}-
            ${work} ${CMAKE_CURRENT_SOURCE_DIR}/${seeds})
  set_tests_properties(${name}_fixed PROPERTIES TIMEOUT 180 COST 100)
endfunction()

# The recording and profile readers, with their dictionary.
fa_fuzzer(fuzz_readers 250000 corpus readers -dict=${CMAKE_CURRENT_SOURCE_DIR}/readers.dict)
# The glTF avatar loader (engine/avatar/avatar_gltf.h), seeded with a tiny valid .glb and .gltf.
fa_fuzzer(fuzz_avatar 100000 avatar_corpus avatar)
