#!/usr/bin/env bash
# events_lost.sh ROOT OUT WORLD: the whole stack in lockstep with every MARBLE_EVENT lost
# (MARBLEBOT_TEST_LOSS=1:1:MARBLE_EVENT, set by the test). The mission still ends done
# with every marble (the planner counts from SIM_STATUS), and the learner leaves the run
# out of its store rather than record the rooms of unheard collections as empty.
set -euo pipefail
root="$1"; out="$2"; world="$3"
"$root/test/integration/mission_run.sh" "$root" "$out" "$world" 1 --max-sim-time 300 \
  --without logger
dir="$(ls -d "$out"/*/ | head -1)"
grep -q "not heard on MARBLE_EVENT" "$dir/planner.log" ||
  { echo "FAIL: the planner did not say it counted from SIM_STATUS"; exit 1; }
grep -q '"recorded":false' "$dir/learner.json" ||
  { echo "FAIL: the learner recorded a run whose collections it did not hear"; exit 1; }
grep -q '"not_recorded":"2 of 2 collections not heard on MARBLE_EVENT"' "$dir/learner.json" ||
  { echo "FAIL: the learner's summary does not say why the run is left out"; exit 1; }
echo "PASS: done from the simulator's count; the learner left the run out"
