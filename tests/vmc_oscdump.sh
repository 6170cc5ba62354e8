#!/usr/bin/env bash
# `animate --vmc` checked by a receiver not written here: liblo's oscdump (Debian's liblo-tools)
# listens on a free UDP port while animate streams a 2 s recording to it, bundled at the default
# 60 Hz and then unbundled at 30 Hz. From what oscdump printed, every frame (Root/Pos to T) must
# hold Root/Pos and a Bone/Pos for each of JOINTS.csv's bones with the type tags sfffffff, OK
# (iiii: loaded, calibrated) and T; the frames must come at the rate cap, paced in real time; and
# every frame's Hips must be JOINTS.csv's hips at that time with z negated, within 1 mm.
# Usage: vmc_oscdump.sh FITTED_AVATARS OSCDUMP WORK_DIR
set -uo pipefail
fa=$1 oscdump=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "vmc_oscdump: $*" >&2; exit 1; }
# A test dependency (third_party/setup.sh installs it): missing is a failure, not a skip.
[ -x "$oscdump" ] || fail "oscdump is not installed (Debian's liblo-tools); run third_party/setup.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

"$fa" simulate calibration --seed 3 --out cal.csv >/dev/null || fail "simulate calibration failed"
"$fa" calibrate cal.csv --out p.json >/dev/null || fail "calibrate failed"
"$fa" simulate legs --seed 3 --out legs.csv >/dev/null || fail "simulate legs failed"
awk -F, '/^#/ || /^time,/ || $1 < 2' legs.csv >short.csv

. "$here/oscdump_support.sh"

# check DUMP JOINTS RATE: the frames in oscdump's lines ("TIMETAG ADDRESS TYPES ARGS...").
check() {
  awk -v rate="$3" -v dump="$1" "$joints_awk"'
    function bad(what) { printf "vmc_oscdump: %s: frame %d: %s\n", dump, frames, what > "/dev/stderr"; errors++ }
    file == 2 && $2 == "/VMC/Ext/Root/Pos" {
      if (open) bad("Root/Pos before the last frame'"'"'s T")
      open = 1; frames++; delete seen; hips = ""
      if ($3 != "sfffffff" || $4 != "\"root\"") bad("Root/Pos is " $3 " " $4)
      next
    }
    file == 2 && $2 == "/VMC/Ext/Bone/Pos" {
      if ($3 != "sfffffff") bad("Bone/Pos " $4 " has type tags " $3)
      n = $4; gsub(/"/, "", n); seen[n] = 1
      if (n == "Hips") hips = $5 " " $6 " " $7
      next
    }
    file == 2 && $2 == "/VMC/Ext/OK" { ok = ($3 == "iiii" && $4 == 1 && $5 == 3); if (!ok) bad("OK is " $0); next }
    file == 2 && $2 == "/VMC/Ext/T" {
      if (!open) bad("T without Root/Pos")
      if ($3 != "f") bad("T has type tags " $3)
      for (b in bones) if (!(b in seen)) bad("no Bone/Pos " b)
      if (!ok) bad("no OK")
      t = $4 + 0; s = sampleAt(t)
      if (s < 0) bad("T " t " is no sample time of JOINTS.csv")
      else if (hips == "" || hipsOff(hips, s) > 0.001)
        bad(sprintf("Hips (%s) is %.4f m from JOINTS.csv'"'"'s hips (x, y, -z)", hips, hipsOff(hips, s)))
      if (first == "") first = t
      last = t; open = 0; ok = 0
      next
    }
    file == 2 { bad("unexpected line: " $0) }
    END {
      span = last - first
      expected = span * rate + 1
      if (frames < 20 || frames < expected - 2 || frames > expected + 2)
        bad(sprintf("%d frames over %.2f s: not %g Hz", frames, span, rate))
      if (errors) exit 1
      printf "vmc_oscdump: %s: %d frames over %.2f s, each with Root/Pos, %d bones, OK and T; Hips within 1 mm\n", dump, frames, span, length(bones)
    }' "$2" "$1"
}

listen bundled.txt
start=$(date +%s.%N)
"$fa" animate short.csv --profile p.json --out j.csv --vmc "127.0.0.1:$port" >animate.out 2>&1 \
  || fail "animate --vmc failed: $(cat animate.out)"
took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
stop
# Paced by the recording's times: its 2 s take nearly 2 s (1.7 s of them at least after the
# first sample, where the solver's joints start).
awk -v t="$took" 'BEGIN { exit !(t > 1.7) }' || fail "animate --vmc took $took s for a 2 s recording: not paced"
check bundled.txt j.csv 60 || fail "the bundled stream is wrong (above)"

listen unbundled.txt
"$fa" animate short.csv --profile p.json --out j2.csv --vmc "127.0.0.1:$port" --vmc-unbundled --vmc-rate 30 \
  >animate2.out 2>&1 || fail "animate --vmc --vmc-unbundled failed: $(cat animate2.out)"
stop
cmp -s j.csv j2.csv || fail "JOINTS.csv differs between the two runs"
check unbundled.txt j2.csv 30 || fail "the unbundled stream is wrong (above)"
echo "vmc_oscdump: passed"
