#!/usr/bin/env bash
# mission_run.sh ROOT OUT WORLD SEED [launch options...]: the whole stack through
# tools/launch (lockstep); the mission must end normally with every marble collected.
set -euo pipefail
root="$1"; out="$2"; world="$3"; seed="$4"; shift 4
rm -rf "$out"; mkdir -p "$out"
status=0
"$root/tools/launch" --world "$world" --seed "$seed" --logs "$out" "$@" || status=$?
dir="$(ls -d "$out"/*/ | head -1)"
cat "$dir/planner.log" | grep -E "room order|searched|given up|collected|mission" || true
echo "sim: $(cat "$dir/sim.json")"
echo "planner: $(cat "$dir/planner.json")"
[ $status -eq 0 ] || { echo "FAIL: tools/launch exited $status"; exit 1; }
# Every marble the world holds was collected (the sim says why it ended).
grep -q '"reason":"all_collected"' "$dir/sim.json" || { echo "FAIL: not every marble collected"; exit 1; }
echo "PASS"
