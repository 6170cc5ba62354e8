# Sourced by the VMC tests (vmc_oscdump.sh, vmc_session_oscdump.sh): liblo's oscdump listening
# on a UDP port of its own. Needs $oscdump and a fail function; sets $port and $dumper.
dumper=
trap '[ -n "$dumper" ] && kill $dumper 2>/dev/null' EXIT
# listen OUT: oscdump on a port from a range chosen by this shell's pid, the next one where
# oscdump cannot bind it (it exits at once); everything it prints goes to OUT.
listen() {
  local out=$1
  for try in 0 1 2 3 4 5 6 7 8 9; do
    port=$(( 20000 + ($$ * 7 + try * 131 + RANDOM) % 40000 ))
    "$oscdump" -L "$port" >"$out" 2>"$out.err" &
    dumper=$!
    sleep 0.3
    kill -0 $dumper 2>/dev/null && return 0
    dumper=
  done
  fail "oscdump could not listen on any of ten ports; last: $(cat "$out.err")"
}
# stop: the last datagrams read, then oscdump ended.
stop() { sleep 0.3; kill $dumper 2>/dev/null; wait $dumper 2>/dev/null; dumper=; }

# The awk that both checks begin with: JOINTS.csv, the first file, read into its bones (named
# as Unity names them: bones[]) and its hips at each sample time; then two functions on it.
joints_awk='
    FNR == 1 { file++ }
    file == 1 && FNR > 1 {
      split($0, f, ",")
      name = toupper(substr(f[2], 1, 1)) substr(f[2], 2)
      bones[name] = 1
      if (f[2] == "hips") { hx[f[1] + 0] = f[3]; hy[f[1] + 0] = f[4]; hz[f[1] + 0] = f[5]; times[++nt] = f[1] + 0 }
      next
    }
    # The sample time of JOINTS.csv nearest t; -1 where none is within 0.1 ms of it.
    function sampleAt(t,   i, best) {
      best = -1
      for (i = 1; i <= nt; i++) if (best < 0 || (times[i] - t) ^ 2 < (times[best] - t) ^ 2) best = i
      return (best < 0 || (times[best] - t) ^ 2 > 1e-8) ? -1 : times[best]
    }
    # Metres from "x y z" (the Hips of a Bone/Pos, in the Unity frame) to the hips at sample s
    # with z negated.
    function hipsOff(hips, s,   h) {
      split(hips, h, " ")
      return sqrt((h[1] - hx[s]) ^ 2 + (h[2] - hy[s]) ^ 2 + (h[3] + hz[s]) ^ 2)
    }
'
