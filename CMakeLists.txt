cmake_minimum_required(VERSION 3.25)
project(fitted_avatars VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(FA_BENCHMARKS "Build the benchmarks and accuracy evaluations" ON)

if(FA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FA_FUZZ)
  # ASan and UBSan on everything. libFuzzer's coverage only on the readers the fuzzers exercise
  # (FA_FUZZ_COVERAGE in engine/CMakeLists.txt): elsewhere it would only slow the tests down.
  # Only the targets in tests/fuzz link the fuzzer.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(FA_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

# LLVM's linker where there is one (Debian's lld, which third_party/setup.sh installs): about a
# hundred executables are linked, each a half to a third of the time GNU ld takes (0.3 against
# 0.8-1.2 s for a sanitizer build's test; tests/README.md, "CI time").
option(FA_LLD "Link with lld where the compiler can" ON)
if(FA_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld FA_HAVE_LLD)
  if(FA_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# Each library's sources compiled in batches of eight (CMake's unity build): the standard, GLM
# and Vulkan headers parsed once a batch instead of once a file, about half the compiler time of
# a clean build (tests/README.md, "CI time"). A file that includes a single-header library's
# implementation stays alone (SKIP_UNITY_BUILD_INCLUSION where it is listed). For editing one
# file at a time, -DFA_UNITY=OFF recompiles that file alone.
option(FA_UNITY "Compile the libraries' sources in batches (unity build)" ON)

add_subdirectory(third_party)
add_subdirectory(calibration)
add_subdirectory(engine)
add_subdirectory(app)

if(FA_UNITY)
  function(fa_unity_libraries dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      get_target_property(type ${t} TYPE)
      if(type MATCHES "^(STATIC|SHARED|MODULE|OBJECT)_LIBRARY$")
        set_target_properties(${t} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(d ${subdirs})
      fa_unity_libraries(${d})
    endforeach()
  endfunction()
  foreach(d calibration engine app)
    fa_unity_libraries(${CMAKE_CURRENT_SOURCE_DIR}/${d})
  endforeach()
endif()

enable_testing()
add_subdirectory(tests)
