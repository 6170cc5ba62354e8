#!/usr/bin/env bash
# The fuzzers with a random seed, for as long as you give them (CI runs them from a fixed seed
# for a fixed number of inputs: tests/fuzz/CMakeLists.txt). Needs the sanitizer build that
# tests/run.sh makes (build-sanitize). Crashes go to build-sanitize/tests/fuzz/<target>-crash-*;
# copy one into the target's corpus folder once it is mended, so CI keeps trying it.
# Usage: tests/fuzz/explore.sh [SECONDS_EACH]   (default 300)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-300}
fuzz="$here/build-sanitize/tests/fuzz"
[ -x "$fuzz/fuzz_avatar" ] || { echo "explore: no $fuzz/fuzz_avatar; run bash tests/run.sh first" >&2; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
"$fuzz/fuzz_readers" -max_total_time="$seconds" -dict="$here/tests/fuzz/readers.dict" \
  -artifact_prefix="$fuzz/readers-" "$fuzz/corpus" "$here/tests/fuzz/corpus" || status=1
"$fuzz/fuzz_avatar" -max_total_time="$seconds" -artifact_prefix="$fuzz/avatar-" \
  "$fuzz/avatar_corpus" "$here/tests/fuzz/avatar_corpus" || status=1
exit $status
