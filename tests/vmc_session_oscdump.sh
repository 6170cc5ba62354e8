#!/usr/bin/env bash
# `session --vmc` checked by a receiver not written here: liblo's oscdump (Debian's liblo-tools)
# listens on a free UDP port while a session streams to it, first the headless session with the
# simulated user, then the headset session through the simulator runtime (headless OpenXR), both
# at the tests' fast pace (FITTED_AVATARS_SIM_PACE=fast): a minute of the session in a second or
# two. The rate caps are low (20 Hz, 2 Hz) so that what a fast session sends in a burst fits
# oscdump's socket buffer (net.core.rmem_default, 208 KiB here): a posed frame is two datagrams
# of up to 1400 bytes, which the kernel counts at about 2.3 KiB each. From what oscdump printed:
#   - every frame ends with T; a frame is either OK alone (loaded 0, mode 0, the calibration
#     state 1 waiting, 2 calibrating, or 3 calibrated in the frames before the exercises first
#     pose the avatar) or Root/Pos, a Bone/Pos (sfffffff) for every bone of JOINTS.csv and OK
#     (loaded 1, calibrated 3, mode 0);
#   - the state never goes back: it begins at 1, passes 2 and ends at 3 with bones, and no
#     frame without bones comes after the first with them;
#   - every frame the session says it sent arrived, at the rate cap of the session's clock;
#   - each posed frame's Hips is the hips of `animate` on what the session recorded with the
#     profile it saved (x, y, -z), within 1 mm: the stream's pose is the fitted avatar's.
# Then the bad values: a port out of range and a host that does not resolve are exit 2 naming
# the value, and a target every send to fails (the broadcast address, unbundled) warns once and
# the session still ends calibrated.
# Usage: vmc_session_oscdump.sh FITTED_AVATARS OSCDUMP SIMULATOR_MANIFEST WORK_DIR XVFB_RUN
set -uo pipefail
fa=$1 oscdump=$2 manifest=$3 work=$4 xvfb=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "vmc_session_oscdump: $*" >&2; exit 1; }
[ -x "$oscdump" ] || fail "oscdump is not installed (Debian's liblo-tools); run third_party/setup.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
. "$here/oscdump_support.sh"

# check DUMP JOINTS RATE SENT [nohips [FROM]]: SENT is the frame count the session printed;
# nohips for the window, whose posed frames are of exercises no file recorded (JOINTS.csv gives
# the bones only); FROM the first frame's calibration state (default 1; the window's 0, before
# its avatar chooser; the --profile session's 3).
check() {
  awk -v rate="$3" -v sent="$4" -v dump="$1" -v nohips="${5:-}" -v from="${6:-1}" "$joints_awk"'
    function bad(what) { printf "vmc_session_oscdump: %s: frame %d: %s\n", dump, frames + 1, what > "/dev/stderr"; errors++ }
    file == 2 && $2 == "/VMC/Ext/Root/Pos" {
      if (posed || okSeen) bad("Root/Pos inside a frame")
      posed = 1; delete seen; hips = ""
      if ($3 != "sfffffff" || $4 != "\"root\"") bad("Root/Pos is " $3 " " $4)
      next
    }
    file == 2 && $2 == "/VMC/Ext/Bone/Pos" {
      if (!posed) bad("Bone/Pos without Root/Pos")
      if ($3 != "sfffffff") bad("Bone/Pos " $4 " has type tags " $3)
      n = $4; gsub(/"/, "", n); seen[n] = 1
      if (n == "Hips") hips = $5 " " $6 " " $7
      next
    }
    file == 2 && $2 == "/VMC/Ext/OK" {
      okSeen = 1
      if ($3 != "iiii" || $6 != 0) bad("OK is " $0)
      if (posed && ($4 != 1 || $5 != 3)) bad("a frame with bones is not loaded and calibrated: " $0)
      if (!posed && ($4 != 0 || $5 < from)) bad("a frame without bones is not loaded 0 and calibrating or calibrated: " $0)
      if ($5 < state) bad("the calibration state went back from " state " to " $5)
      if (frames == 0) first_state = $5
      state = $5
      next
    }
    file == 2 && $2 == "/VMC/Ext/T" {
      if (!okSeen) bad("T without OK")
      if ($3 != "f") bad("T has type tags " $3)
      t = $4 + 0
      if (frames == 0) first = t
      if (posed) {
        posedFrames++
        for (b in bones) if (!(b in seen)) bad("no Bone/Pos " b)
        s = nohips ? 0 : sampleAt(t)
        if (nohips) { if (hips == "") bad("no Hips") }
        else if (s < 0) bad("T " t " is no sample time of JOINTS.csv")
        else if (hips == "" || hipsOff(hips, s) > 0.001)
          bad(sprintf("Hips (%s) is %.4f m from JOINTS.csv'"'"'s hips (x, y, -z) at %.4f s", hips, hipsOff(hips, s), s))
      } else if (posedFrames) bad("a frame without bones after one with them")
      frames++; last = t; posed = 0; okSeen = 0
      next
    }
    file == 2 { bad("unexpected line: " $0) }
    END {
      if (posed || okSeen) bad("the last frame has no T")
      if (frames != sent) bad(sprintf("%d frames arrived, the session sent %d", frames, sent))
      span = last - first; expected = span * rate + 1
      if (frames < expected - 2 || frames > expected + 2) bad(sprintf("%d frames over %.2f s: not %g Hz", frames, span, rate))
      if (first_state != from || state != 3) bad("the state went from " first_state " to " state ", not from " from " to 3")
      if (posedFrames < 20) bad((posedFrames + 0) " frames with bones, fewer than 20")
      if (errors) exit 1
      printf "vmc_session_oscdump: %s: %d frames over %.2f s, %d of them with Root/Pos, %d bones%s; OK from %d to 3\n", dump, frames, span, posedFrames, length(bones), nohips ? "" : " and Hips within 1 mm", first_state
    }' "$2" "$1"
}
sentIn() { sed -n 's/^session: VMC, \([0-9]*\) frames sent to .*, 0 datagrams failed$/\1/p' "$1"; }

# streamed LABEL RATE RECORDED DIR ARGS...: oscdump listens while `session ARGS` streams to it,
# bundled at RATE Hz of the session's clock, into DIR; then `animate` on DIR/RECORDED with the
# profile the session saved gives the joints the check compares the stream with. $run, where
# set, runs the session (xvfb-run for the window); $nohips as check's.
streamed() {
  local label=$1 rate=$2 recorded=$3 dir=$4 sent
  shift 4
  listen "$label.txt"
  # The session at the lowest priority: at the fast pace it sends a burst, and on a loaded machine
  # oscdump must get the processor to drain its socket before the buffer overflows (at nice 0 two
  # datagrams of 420 were once lost so). What is checked is unchanged: every frame sent arrives.
  ${run:-} nice -n 19 "$fa" session "$@" --out "$dir" --vmc "127.0.0.1:$port" --vmc-rate "$rate" >"$label.out" 2>&1 \
    || fail "session $* --vmc failed: $(cat "$label.out")"
  stop
  sent=$(sentIn "$label.out")
  [ -n "$sent" ] || fail "the $label session did not say it sent its frames without a failure: $(grep VMC "$label.out")"
  "$fa" animate "$dir/$recorded" --profile "$dir/profile.json" --out "$dir/joints.csv" >/dev/null \
    || fail "animate on the $label session's $recorded failed"
  check "$label.txt" "$dir/joints.csv" "$rate" "$sent" "${nohips:-}" "${from:-1}" || fail "the $label session's stream is wrong (above)"
}

# The headless session, at 20 Hz.
FITTED_AVATARS_SIM_PACE=fast streamed headless 20 recording.csv s --headless
# The headset session through the simulator runtime, headless, no panel: calibration, then the
# exercises (their devices in exercises.csv, which animate replays with the saved profile).
XR_RUNTIME_JSON=$manifest FITTED_AVATARS_SIM_PACE=fast FITTED_AVATARS_XR_PANEL=off FITTED_AVATARS_SIM_EXERCISES=play \
  streamed headset 2 exercises.csv x --xr --headless

# --redo 2a of that session's profile (rewritten in place, so a copy in the redo's folder): the
# step, then the walk-in's pose. And the headless --profile session: the simulated user's
# exercises, recorded whole, posed from the first frame (state 3), at 0.6 Hz: the fast pace sends
# them in one burst of two datagrams a frame, which must fit oscdump's socket buffer even when
# a loaded machine keeps oscdump from reading (at 2 Hz, 156 datagrams, one was lost so).
mkdir -p rd pr && cp s/profile.json rd/profile.json && cp s/profile.json pr/profile.json
FITTED_AVATARS_SIM_PACE=fast streamed redo 20 recording.csv rd --headless --profile rd/profile.json --redo 2a
from=3 FITTED_AVATARS_SIM_PACE=fast streamed profile 0.6 recording.csv pr --headless --profile pr/profile.json

# The window session under Xvfb (xvfb-run), validation on: calibration, then the exercises,
# which the window's simulated user does without recording them, so their Hips are not compared;
# the state begins at 0, before the avatar chooser.
onXvfb() { "$xvfb" -a -s "-screen 0 1024x768x24" "$@"; }
if [ -n "$xvfb" ] && [ -x "$xvfb" ]; then
  run=onXvfb nohips=1 from=0 FITTED_AVATARS_SIM_PACE=fast FITTED_AVATARS_DESKTOP_EXIT=exercises \
    FITTED_AVATARS_WINDOW=480x270 FA_VULKAN_VALIDATION=1 streamed window 5 recording.csv w --desktop
  grep -qi "validation" window.out && fail "the window session's validation layer spoke: $(grep -i validation window.out)"
else
  fail "xvfb-run is not installed (Debian's xvfb); run third_party/setup.sh"
fi

# Bad values: exit 2 naming the value, before anything is written.
for bad in 127.0.0.1:70000 no-such-host.invalid:39539; do
  "$fa" session --headless --out bad --vmc "$bad" >bad.out 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "--vmc $bad: exit $rc, not 2: $(cat bad.out)"
  grep -q "$bad" bad.out || fail "--vmc $bad: the error does not name it: $(cat bad.out)"
  [ ! -e bad ] || fail "--vmc $bad: something was written"
done
# Every send refused (the broadcast address without SO_BROADCAST): one warning, the session goes on.
FITTED_AVATARS_SIM_PACE=fast "$fa" session --headless --out b --vmc 255.255.255.255:39539 --vmc-unbundled >broadcast.out 2>&1 \
  || fail "a session whose sends all fail did not end well: $(cat broadcast.out)"
[ "$(grep -c 'warning: VMC: sending to 255.255.255.255:39539 failed' broadcast.out)" -eq 1 ] \
  || fail "not one warning for the failed sends: $(grep -i vmc broadcast.out)"
[ -s b/profile.json ] || fail "the session whose sends failed saved no profile"
echo "vmc_session_oscdump: passed"
