#!/usr/bin/env bash
# Issue 5's frame-time goal, by hand (not part of ctest): the full mirror scene headless
# (full-frame-benchmark: mirror view, top-view screen, ImGui panel, 1280x720, single-sampled)
# beside vkcube (vulkan-tools) at the same size on the same device, alternately, several rounds.
#
#   tests/bench/frame_vs_vkcube.sh [BUILD_DIR] [ROUNDS]     (defaults: build, 5)
#
# vkcube's frame: vkcube runs to a frame count and exits, so each round times two runs,
# `vkcube --c 100` and `vkcube --c 600`, and takes the difference over 500 frames: start-up
# (instance, device, pipelines, window) cancels, what is left is its steady frame, presented to
# the X server. Without a display the script runs itself under xvfb-run (one Xvfb for all
# rounds). The scene's frame: full-frame-benchmark's mean over its timed frames (its warm-up
# frame not counted), timed to the fence, not presented; with FRAME_READBACK=1 the picture is
# also read back to host memory each frame, about what vkcube's present copies to the X server.
# Prints each round, the medians over the rounds and their ratio (the goal: at most 1.5), and
# the median of the rounds' own ratios (each round's two figures were taken back to back, so
# share the machine's load).
set -euo pipefail

build=${1:-build}
rounds=${2:-5}
bench="$build/tests/full-frame-benchmark"
[[ -x "$bench" ]] || { echo "frame_vs_vkcube: $bench not built (cmake --build $build --target full-frame-benchmark)" >&2; exit 1; }
command -v vkcube >/dev/null || { echo "frame_vs_vkcube: vkcube not installed (Debian's vulkan-tools)" >&2; exit 1; }
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "frame_vs_vkcube: ROUNDS '$rounds' is not a whole number over 0" >&2; exit 2; }

if [[ -z "${DISPLAY:-}" ]]; then
    command -v xvfb-run >/dev/null || { echo "frame_vs_vkcube: no DISPLAY and no xvfb-run (Debian's xvfb)" >&2; exit 1; }
    exec xvfb-run -a -s "-screen 0 1920x1080x24" "$0" "$build" "$rounds"
fi

readback=()
[[ "${FRAME_READBACK:-0}" == 1 ]] && readback=(--readback)

# A run of vkcube to N frames, start to exit: "WALL_MS CPU_MS" (processor time in all its
# threads, lavapipe's included; the X server's share of presenting is not in it).
vkcube_ms() {
    local TIMEFORMAT='%3R %3U %3S' t
    t=$( { time vkcube --c "$1" --width 1280 --height 720 --suppress_popups >/dev/null 2>&1; } 2>&1 ) ||
        { echo "frame_vs_vkcube: vkcube --c $1 failed" >&2; exit 1; }
    awk '{printf "%.1f %.1f\n", $1 * 1000, ($2 + $3) * 1000}' <<<"$t"
}

median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
divide() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", a / b}'; }

cubes=() scenes=() ratios=() cubeCpus=() sceneCpus=()
echo "frame_vs_vkcube: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%Y-%m-%d %H:%M UTC')"
for ((r = 1; r <= rounds; ++r)); do
    read -r shortWall shortCpu < <(vkcube_ms 100)
    read -r longWall longCpu < <(vkcube_ms 600)
    cube=$(divide "$(awk -v a="$longWall" -v b="$shortWall" 'BEGIN {print a - b}')" 500)
    cubeCpu=$(divide "$(awk -v a="$longCpu" -v b="$shortCpu" 'BEGIN {print a - b}')" 500)
    out=$("$bench" --frames 300 "${readback[@]}")
    scene=$(sed -n 's/.*mean \([0-9.]*\) ms a frame.*/\1/p' <<<"$out")
    sceneCpu=$(sed -n 's/.*processor time \([0-9.]*\) ms a frame.*/\1/p' <<<"$out")
    [[ -n "$scene" && -n "$sceneCpu" ]] || { echo "frame_vs_vkcube: no figure from $bench:" >&2; echo "$out" >&2; exit 1; }
    ratio=$(divide "$scene" "$cube")
    [[ $r == 1 ]] && head -1 <<<"$out"
    printf 'round %d: vkcube %.2f ms a frame (%.0f ms for 600, %.0f for 100; processor %.2f ms), scene %.2f ms (processor %.2f ms), ratio %.2f\n' \
        "$r" "$cube" "$longWall" "$shortWall" "$cubeCpu" "$scene" "$sceneCpu" "$ratio"
    cubes+=("$cube") scenes+=("$scene") ratios+=("$ratio") cubeCpus+=("$cubeCpu") sceneCpus+=("$sceneCpu")
done
mc=$(printf '%s\n' "${cubes[@]}" | median)
ms=$(printf '%s\n' "${scenes[@]}" | median)
mr=$(printf '%s\n' "${ratios[@]}" | median)
mcc=$(printf '%s\n' "${cubeCpus[@]}" | median)
msc=$(printf '%s\n' "${sceneCpus[@]}" | median)
printf 'medians over %d rounds, a frame: vkcube %.2f ms, full scene %.2f ms: ratio %.2f (median of the rounds'"'"' ratios %.2f); goal: at most 1.5\n' \
    "$rounds" "$mc" "$ms" "$(divide "$ms" "$mc")" "$mr"
printf 'processor time, a frame: vkcube %.2f ms, full scene %.2f ms: ratio %.2f\n' "$mcc" "$msc" "$(divide "$msc" "$mcc")"
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
