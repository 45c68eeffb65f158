#!/usr/bin/env bash
# mission_determinism.sh ROOT DIGEST OUT WORLD SEED CHECK: the whole stack in lockstep over
# LCM through tools/launch, twice. The two lcm-logger files must be identical, channel by
# channel and message for message, byte for byte, apart from the wall-clock messages
# (HEARTBEAT, SIM_STATUS: `CHECK compare`); every MARBLE_EVENT, the final POSE_TRUTH and
# the sim's final pose are printed and compared too. The logs are deleted afterwards.
set -euo pipefail
root="$1"; digest="$2"; out="$3"; world="$4"; seed="$5"; check="$6"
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
same=0
"$check" compare "$out/run1"/*.lcmlog "$out/run2"/*.lcmlog || same=$?
rm -f "$out"/run*/*.lcmlog
[ $same -eq 0 ] || { echo "FAIL: the two logs differ"; exit 1; }
echo "PASS: identical ($events marble events)"
