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
# Every marble the world holds was collected (the sim's count: in realtime the planner's
# quit may reach the sim before it ends by itself with "all_collected").
collected="$(grep -o '"marbles_collected":[0-9]*' "$dir/sim.json" | cut -d: -f2)"
total="$(grep -o '"marbles_total":[0-9]*' "$dir/sim.json" | cut -d: -f2)"
[ -n "$total" ] && [ "$collected" = "$total" ] || { echo "FAIL: $collected of $total marbles collected"; exit 1; }
echo "PASS"
