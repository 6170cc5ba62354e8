#!/usr/bin/env bash
# The README's test command: installs what is missing (Debian packages), builds, and runs
#   1. every test in a Release build (GCC), then
#   2. every test again in a clang build with AddressSanitizer and UndefinedBehaviorSanitizer,
#      plus both libFuzzer targets, from a fixed seed for a fixed number of inputs.
# Usage: tests/run.sh        (FA_TESTS_QUICK=1 skips the sanitizer build)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"

# Each stage's wall time, for CI's log.
stage_start=$(date +%s)
stage() { echo "== $1 took $(( $(date +%s) - stage_start )) s"; stage_start=$(date +%s); }

bash third_party/setup.sh build
stage "setup and the Release build"
echo "== tests (Release)"
ctest --test-dir build --output-on-failure -j "$(nproc)"
stage "the Release tests"

if [ "${FA_TESTS_QUICK:-0}" != 1 ]; then
  echo "== tests (clang, ASan + UBSan, libFuzzer)"
  # The preset avatars are made by the Release build's program, not again under ASan
  # (app/CMakeLists.txt, FA_PRESET_MAKER); the sanitizer tests still run the maker.
  # Line tables are all a sanitizer's report needs (file, line, inlined frames); full debug
  # information took a seventh more compile time and a third larger objects (profile_io.cpp).
  CXX=clang++-14 cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
    -DFA_FUZZ=ON -DFA_BENCHMARKS=OFF -DFA_PRESET_MAKER="$here/build/app/fitted-avatars" >/dev/null
  cmake --build build-sanitize -j "$(nproc)"
  stage "the sanitizer build"
  # Leaks inside system libraries are suppressed (tests/lsan.supp: Debian's OpenXR loader leaks
  # of its own per instance); the project's own code has none.
  # verify_asan_link_order=0: the Vulkan tests preload lavapipe so that LeakSanitizer does not
  # report the driver's blocks once the loader has unloaded it (tests/CMakeLists.txt says why).
  # FITTED_AVATARS_SIM_RENDER_EVERY=3: the drawn headset sessions are asked to draw one frame in
  # three (shouldRender, as a throttling runtime says), every frame still read and judged. Under
  # ASan each drawn frame costs lavapipe's fresh mmaps (tests/README.md, "CI time"); the Release
  # stage draws every frame.
  FITTED_AVATARS_SIM_RENDER_EVERY=3 \
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:verify_asan_link_order=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions="$here/tests/lsan.supp" \
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"
  stage "the sanitizer tests"
fi
