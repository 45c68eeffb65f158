#!/usr/bin/env bash
# fault_kill.sh ROOT CHECK OUT WORLD NODE KILL_AT CHANNEL MAX_STOP
# The whole stack through tools/launch in realtime at 4x (MARBLEBOT_TEST_RTF) with --respawn 2; once the run
# reaches KILL_AT s of simulation time with the robot driving at >= 0.3 m/s (a POSE_TRUTH
# says so), NODE gets SIGKILL. Then:
#  - launch restarts it (its log says so) and the mission still collects every marble;
#  - in the silence of CHANNEL (NODE's output the robot depends on: DRIVE for control,
#    MARBLES for perception), the robot was at rest within MAX_STOP s of simulation time
#    after the channel's last message plus the time the drive's ramp needs to stop it from
#    the fastest it went meanwhile (the command in force drives on until the stop: 2 m/s²
#    and 6 rad/s², sim.yaml drive.max_*_accel) plus a tick (log_check gap,
#    from the lcm-logger file; the log is deleted afterwards). So the stop was in force
#    within MAX_STOP s.
set -uo pipefail
. "$(dirname "$0")/all_collected.sh"
root="$1"; check="$2"; out="$3"; world="$4"; node="$5"; kill_at="$6"; channel="$7"
max_stop="$8"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
"$root/tools/launch" --world "$world" --seed 1 --mode realtime --sim-args "--rtf ${MARBLEBOT_TEST_RTF:-4}" \
  --respawn 2 --respawn-delay 1 --logs "$out" --max-sim-time 400 > "$out/launch.txt" 2>&1 &
launch=$!
trap 'kill -TERM $launch 2> /dev/null; wait $launch 2> /dev/null' EXIT
"$check" wait-sim-time "$kill_at" --min-speed 0.3 --timeout 120 || fail "the run never reached t = $kill_at s"
dir="$(ls -d "$out"/*/ | head -1)"
victim="$(awk -v n="$node" '$1 == n { p = $2 } END { print p }' "$dir/pids")"
[ -n "$victim" ] || fail "no pid of $node in $dir/pids"
kill -KILL "$victim"
echo "killed $node (pid $victim) at t >= $kill_at s"
wait $launch
status=$?
trap 'rm -f "$out"/*.lcmlog' EXIT  # a failed run leaves no 40 MB log behind either
cat "$out/launch.txt"
grep -q "launch: $node died (exit 137): restart 1 of 2" "$out/launch.txt" || fail "launch did not restart $node"
[ $status -eq 0 ] || fail "tools/launch exited $status"
all_collected "$dir/sim.json" || fail "not every marble collected"
log="$(ls "$out"/*.lcmlog)"
gap="$("$check" gap "$log" --channel "$channel")" || fail "log_check gap failed"
rm -f "$log"
echo "gap: $gap"
python3 - "$gap" "$max_stop" << 'EOF' || exit 1
import json, sys
g, max_stop = json.loads(sys.argv[1]), float(sys.argv[2])
if g["rest_after"] is None:
    sys.exit(f"FAIL: the robot never came to rest in the {g['gap']:.2f} s without {g['channel']}")
# the drive's 2 m/s², 6 rad/s² deceleration from the fastest it went in the silence
ramp = max(g["v_peak"] / 2.0, g["w_peak"] / 6.0)
bound = max_stop + ramp + 0.1
print(f"{g['channel']} silent {g['gap']:.2f} s from t = {g['last_before']:.2f} s at "
      f"{g['v_at_last']:.2f} m/s (then up to {g['v_peak']:.2f} m/s, {g['w_peak']:.2f} rad/s): at rest after {g['rest_after']:.2f} s (bound {bound:.2f} = "
      f"{max_stop} + ramp {ramp:.2f} + tick 0.1), so the stop was in force after "
      f"<= {g['rest_after'] - ramp:.2f} s")
if abs(g["v_at_last"]) < 0.1:
    sys.exit("FAIL: the robot was not moving when the node went silent: nothing to stop")
if g["gap"] < 1.0:
    sys.exit("FAIL: the silence is shorter than a restart's delay: was the node killed?")
if g["rest_after"] > bound:
    sys.exit("FAIL: the robot did not stop in time")
EOF
echo PASS
