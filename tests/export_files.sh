#!/usr/bin/env bash
# The files the export tests share (CTest fixture export_files): one simulated calibration and
# its profile, animate's JOINTS.csv and BVH over its first 20 s, and `export` of the ten presets,
# ../shared/avatars/cryptovoxels.vrm (VRM 0.x) and a VRM 1.0 avatar written by the tests
# (write-vrm1-avatar: no VRM 1.0 file is at hand).
# usage: export_files.sh FITTED_AVATARS WRITE_VRM1_AVATAR SHARED_DIR OUT_DIR
set -euo pipefail
exe=$1 vrm1=$2 shared=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
"$exe" simulate calibration --seed 3 --out "$out/cal.csv" >/dev/null
"$exe" calibrate "$out/cal.csv" --out "$out/profile.json" >/dev/null
awk -F, '/^#/ || /^time,/ || $1 < 20' "$out/cal.csv" >"$out/20s.csv"
"$exe" animate "$out/20s.csv" --profile "$out/profile.json" --out "$out/joints.csv" --bvh "$out/motion.bvh" >/dev/null
"$vrm1" "$out/vrm1_source.vrm"
for preset in SA_male SA_female N_SA_male N_SA_female W_SA_male W_SA_female L_LA_male L_LA_female S_LA_male S_LA_female; do
  "$exe" export "$out/profile.json" --avatar "$preset" --out "$out/$preset.glb"
done
"$exe" export "$out/profile.json" --avatar "$shared/avatars/cryptovoxels.vrm" --out "$out/cryptovoxels.vrm"
"$exe" export "$out/profile.json" --avatar "$out/vrm1_source.vrm" --out "$out/vrm1.vrm"
