#!/usr/bin/env bash
# launch_sigint.sh ROOT OUT WORLD: tools/launch interrupted with SIGINT once the mission
# runs (the planner has logged its room order) stops every process it started: exit 130,
# no PID of its pids file left, and the LCM log written.
set -euo pipefail
set -m  # job control: a background job keeps SIGINT (else bash starts it ignored)
root="$1"; out="$2"; world="$3"
rm -rf "$out"; mkdir -p "$out"
"$root/tools/launch" --world "$world" --seed 1 --logs "$out" > "$out/launch.out" 2>&1 &
launch=$!
# Wait (bounded) for the mission to be under way: the planner's first decision.
for ((i = 0; i < 600; i++)); do
  planner_log=$(ls "$out"/*/planner.log 2> /dev/null | head -1 || true)
  [ -n "$planner_log" ] && grep -q "room order" "$planner_log" && break
  kill -0 $launch 2> /dev/null || { cat "$out/launch.out"; echo "FAIL: launch ended early"; exit 1; }
  sleep 0.1
done
grep -q "room order" "$planner_log" || { echo "FAIL: the mission never started"; exit 1; }
dir="$(dirname "$planner_log")"
cat "$dir/pids"
kill -INT $launch
status=0
wait $launch || status=$?
cat "$out/launch.out"
[ $status -eq 130 ] || { echo "FAIL: launch exited $status, not 130"; exit 1; }
left=0
while read -r name pid; do
  if kill -0 "$pid" 2> /dev/null; then echo "FAIL: $name (pid $pid) still running"; left=1; fi
done < "$dir/pids"
[ $left -eq 0 ] || exit 1
[ "$(wc -l < "$dir/pids")" -ge 5 ] || { echo "FAIL: expected 5 processes in the pids file"; exit 1; }
[ -s "$out"/*.lcmlog ] || { echo "FAIL: no LCM log"; exit 1; }
echo "PASS: every process stopped"
