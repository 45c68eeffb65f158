#!/usr/bin/env bash
# mission_determinism.sh ROOT DIGEST OUT WORLD SEED: sim, perception, planner and control
# in lockstep over LCM through tools/launch, twice; every MARBLE_EVENT and the final
# POSE_TRUTH (from the lcm-logger files) and the sim's final pose must be identical.
set -euo pipefail
root="$1"; digest="$2"; out="$3"; world="$4"; seed="$5"
rm -rf "$out"; mkdir -p "$out"
for run in 1 2; do
  "$root/tools/launch" --world "$world" --seed "$seed" --logs "$out/run$run" || true
  dir="$(ls -d "$out/run$run"/*/ | head -1)"
  "$digest" "$out/run$run"/*.lcmlog > "$out/digest$run.txt"
  grep -o '"final_pose":{[^}]*}' "$dir/sim.json" >> "$out/digest$run.txt"
  grep -o '"ticks":[0-9]*' "$dir/sim.json" >> "$out/digest$run.txt"
  echo "run $run:"; cat "$out/digest$run.txt"
done
events=$(grep -c '^MARBLE_EVENT' "$out/digest1.txt" || true)
[ "$events" -ge 1 ] || { echo "FAIL: no MARBLE_EVENT in run 1 (nothing to compare)"; exit 1; }
diff "$out/digest1.txt" "$out/digest2.txt" || { echo "FAIL: the two runs differ"; exit 1; }
echo "PASS: identical ($events marble events)"
