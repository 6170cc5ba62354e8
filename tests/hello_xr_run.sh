#!/usr/bin/env bash
# Khronos's sample OpenXR application, hello_xr (Debian's libopenxr-utils), on the simulator
# runtime through the real loader with the core validation layer: an application not written
# here. It plays RECORDING in fast pacing, submits frames until the runtime ends the session,
# and must exit 0 with no message from either validation layer (OpenXR's core validation, and
# Vulkan's, which hello_xr enables itself and logs as "[Warning" / "[Error" lines).
# Usage: hello_xr_run.sh HELLO_XR RUNTIME_JSON RECORDING WORK_DIR GRAPHICS SPACE
#   GRAPHICS: Vulkan2 (XR_KHR_vulkan_enable2) or Vulkan (XR_KHR_vulkan_enable)
#   SPACE: Stage, Local or View
# FA_ASAN_RUNTIME, where set, is preloaded: the sanitizer build's runtime is instrumented and
# hello_xr is not.
set -uo pipefail
hello_xr=$1 manifest=$2 recording=$3 work=$4 graphics=$5 space=$6
if [ ! -x "$hello_xr" ]; then
  echo "hello_xr_run: hello_xr is not installed (Debian's libopenxr-utils); run third_party/setup.sh" >&2
  exit 1
fi
rm -rf "$work" && mkdir -p "$work"
log=$work/hello_xr.log validation=$work/core_validation.txt

# hello_xr quits when its standard input ends: a writer that never writes holds it open.
mkfifo "$work/stdin"
sleep 600 >"$work/stdin" 2>/dev/null &
holder=$!
trap 'kill $holder 2>/dev/null' EXIT

preload=() asan=()
if [ -n "${FA_ASAN_RUNTIME:-}" ]; then
  preload=(LD_PRELOAD="$FA_ASAN_RUNTIME${LD_PRELOAD:+:$LD_PRELOAD}")
  # Leaks are hello_xr's and the loader's to answer for; the runtime's own are checked by the
  # project's tests (tests/xr_runtime_test.cpp), whose executables are instrumented.
  asan=(ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0:verify_asan_link_order=0")
fi
timeout 300 env "${preload[@]}" "${asan[@]}" XR_RUNTIME_JSON="$manifest" \
  XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation \
  XR_CORE_VALIDATION_EXPORT_TYPE=text XR_CORE_VALIDATION_FILE_NAME="$validation" \
  FITTED_AVATARS_SIM_RECORDING="$recording" FITTED_AVATARS_SIM_PACE=fast \
  "$hello_xr" -g "$graphics" -s "$space" <"$work/stdin" >"$log" 2>&1
rc=$?

fail() {
  echo "hello_xr -g $graphics -s $space: $*" >&2
  grep -v 'Loader Message' "$log" | tail -n 40 >&2
  exit 1
}
[ "$rc" -eq 0 ] || fail "exited $rc"
if [ -s "$validation" ]; then
  cat "$validation" >&2
  fail "the core validation layer reported the above"
fi
if grep -E '^\[[0-9:.]+\]\[(Warning|Error) *\]' "$log" >&2; then fail "warnings or errors above"; fi
grep -q 'the recording has been played to its end; ending the session' "$log" ||
  fail "the runtime did not end the session at the recording's end"
grep -q 'XR_SESSION_STATE_IDLE->XR_SESSION_STATE_EXITING' "$log" || fail "the session never reached EXITING"
views=$(sed -n 's/.* of \([0-9][0-9]*\) projection views came with a depth image.*/\1/p' "$log" | tail -n 1)
[ -n "$views" ] && [ "$views" -gt 0 ] || fail "no frame was submitted"
echo "hello_xr -g $graphics -s $space: exit 0, $((views / 2)) frames submitted (two views each), no validation message"
