#!/usr/bin/env bash
# Issue 19's end-to-end check of the VMC stream: a receiver showing the exported avatar shows
# the pose that was solved. For SA_male, cryptovoxels.vrm (VRM 0.x, its shoulders not level
# with X) and the tests' VRM 1.0 avatar (facing +Z in its file, its nodes off the bind pose),
# `animate --vmc` streams 2 s of free movement with the export fixture's profile to liblo's
# oscdump; then one headless Blender run imports each file `export` wrote from the same source
# and profile, poses its armature with every frame received (blender_check.py --vmc) and holds
# the bone heads to animate's JOINTS.csv within 1 mm.
# Usage: vmc_blender.sh FITTED_AVATARS OSCDUMP BLENDER EXPORT_DIR SHARED_DIR WORK_DIR
set -uo pipefail
fa=$1 oscdump=$2 blender=$3 exported=$4 shared=$5 work=$6
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "vmc_blender: $*" >&2; exit 1; }
[ -x "$oscdump" ] || fail "oscdump is not installed (Debian's liblo-tools); run third_party/setup.sh"
command -v "$blender" >/dev/null || fail "blender is not installed; run third_party/setup.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
. "$here/oscdump_support.sh"

# The export fixture's user is `simulate calibration --seed 3`: the same seed, another script.
"$fa" simulate free --seed 3 --out free.csv >/dev/null || fail "simulate free failed"
awk -F, '/^#/ || /^time,/ || $1 < 2' free.csv >short.csv
checks=()
for pair in "SA_male SA_male.glb" "$shared/avatars/cryptovoxels.vrm cryptovoxels.vrm" \
            "$exported/vrm1_source.vrm vrm1.vrm"; do
  set -- $pair
  name=${2%.*}
  listen "$name.dump"
  "$fa" animate short.csv --profile "$exported/profile.json" --avatar "$1" --out "$name.csv" \
    --vmc "127.0.0.1:$port" >"$name.out" 2>&1 || fail "animate --vmc --avatar $1 failed: $(cat "$name.out")"
  stop
  checks+=(--vmc "$exported/$2" "$name.dump" "$name.csv")
done
"$blender" -b --factory-startup --python-exit-code 1 --python "$here/blender_check.py" -- "${checks[@]}" \
  >blender.out 2>&1 || { grep -v '^$' blender.out | tail -20 >&2; fail "Blender's pose is not animate's (above)"; }
grep '^blender_check' blender.out
