#!/usr/bin/env bash
# chain_lockstep_counts.sh ROOT OUT WORLD: the whole stack in lockstep through tools/launch
# (sim, perception, planner, control, lcm-logger over udpm); no node skips a tick or
# answers one late, and every tick is answered (chain_counts.py lockstep).
set -euo pipefail
root="$1"; out="$2"; world="$3"; shift 3
rm -rf "$out"; mkdir -p "$out"
status=0
# A 10 s lockstep wait: far longer than any tick, short enough that a chain broken into a
# wait that never ends shows up as the sim's timeouts (skipped DRIVEs) within the bound.
"$root/tools/launch" --world "$world" --seed 1 --logs "$out" --max-sim-time 120 \
  --lockstep-timeout 10 "$@" || status=$?
dir="$(ls -d "$out"/*/ | head -1)"
rm -f "$out"/*.lcmlog
[ $status -eq 0 ] || { echo "FAIL: tools/launch exited $status"; exit 1; }
python3 "$root/test/integration/chain_counts.py" lockstep "$dir"
