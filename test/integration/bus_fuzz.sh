#!/usr/bin/env bash
# bus_fuzz.sh ROOT FUZZ_TOOL OUT WORLD SEED SECONDS RATE [launch options...]
# Bad input on the bus (issue 13): the whole stack through tools/launch (lockstep, no
# logger) while marblebot-bus-fuzz sends RATE undecodable messages per second on every
# channel for SECONDS. Passes when every node's HEARTBEAT counted exactly the garbage sent
# on its channels (the tool checks), no process exited abnormally, and the mission still
# collected every marble.
set -euo pipefail
root="$1"; fuzz="$2"; out="$3"; world="$4"; seed="$5"; seconds="$6"; rate="$7"; shift 7
rm -rf "$out"; mkdir -p "$out"
"$root/tools/launch" --world "$world" --seed "$seed" --logs "$out" --without logger "$@" \
  > "$out/launch.out" 2>&1 & launch=$!
status=0
"$fuzz" --seconds "$seconds" --rate "$rate" --seed "$seed" \
  --expect sim,perception,control,planner,learner --timeout $((60 + ${seconds%.*} * 3)) \
  > "$out/fuzz.json" || status=$?
[ $status -eq 0 ] || kill -INT $launch 2>/dev/null || true
launch_status=0
wait $launch || launch_status=$?
cat "$out/launch.out"
echo "bus fuzz: $(cat "$out/fuzz.json")"
dir="$(ls -d "$out"/*/ | head -1)"
[ $status -eq 0 ] || { echo "FAIL: a node did not count the garbage it was sent"; exit 1; }
if grep -q "exited with" "$out/launch.out"; then echo "FAIL: a process exited abnormally"; exit 1; fi
[ $launch_status -eq 0 ] || { echo "FAIL: tools/launch exited $launch_status"; exit 1; }
grep -q '"reason":"all_collected"' "$dir/sim.json" || { echo "FAIL: not every marble collected"; exit 1; }
# The mission went on while the garbage came: it was still running when the fuzzing ended.
grep -q '"state":"stopping"' "$out/fuzz.json" && { echo "FAIL: the mission ended during the fuzzing (use a bigger world)"; exit 1; }
echo "PASS"
