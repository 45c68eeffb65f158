#!/usr/bin/env bash
# Two lockstep runs of marblebot-sim driven by sim_recorder (a scripted drive that answers
# tick k only once it has recorded the whole tick: no message can be lost to a recorder
# left behind) with the same world, seed and config; the recordings must agree message for
# message (MARBLE_EVENT sequence, final POSE_TRUTH, every scan and frame).
# Usage: sim_lockstep_determinism.sh BIN_DIR RECORDER WORLD OUT_DIR
set -euo pipefail
bin="$1"; recorder="$2"; world="$3"; out="$4"
mkdir -p "$out"
run() {
  local log="$out/run$1.log"
  "$recorder" record --out "$log" --timeout 50 --speed 1.0 --turn-rate 1.0 \
      --script "forward 4 s, left 30 deg, forward 2 s, right 60 deg, forward 3 s, turn 180 deg, forward 4 s" & local rec=$!
  "$bin/marblebot-sim" --world "$world" --seed 7 --mode lockstep \
      --expect sim-recorder --max-sim-time 20 > "$out/run$1.json"
  wait $rec
  cat "$out/run$1.json"
}
run 1
run 2
"$recorder" compare "$out/run1.log" "$out/run2.log" --min-events 1
