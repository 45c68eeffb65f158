#!/usr/bin/env bash
# learning_mission.sh ROOT OUT WORLD: the whole stack with the learner, through
# tools/launch in lockstep over UDP multicast, twice on one store:
#  - the learner publishes ROOM_PLAN and the mission follows it from tick 0 (the planner's
#    room order is the learner's order, "ROOM_PLAN q_learning");
#  - after each run the store holds that run's finds: one more run, its marbles collected
#    equal to the simulator's, its finds per room summing to them, its times ascending;
#  - a corrupt store is refused (exit 2, one line naming the file and field) and left as
#    it was, so launch's mission does not run on a broken store.
set -euo pipefail
root="$1"; out="$2"; world="$3"
rm -rf "$out"; mkdir -p "$out"
store="$out/store.json"
check_run() {  # check_run N: run N just ended
  local n="$1" dir; dir="$(ls -d "$out/run$n"/*/ | head -1)"
  echo "learner: $(cat "$dir/learner.json")"
  echo "planner: $(grep -E 'ROOM_PLAN|room order' "$dir/planner.log")"
  python3 - "$dir" "$store" "$n" <<'PY'
import json, sys
d, store, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
learner = json.loads(open(d + "/learner.json").read().splitlines()[-1])
sim = json.loads(open(d + "/sim.json").read().splitlines()[-1])
planner_log = open(d + "/planner.log").read()
order = " ".join(str(r) for r in learner["order"])
want = "room order (ROOM_PLAN q_learning): " + order
assert want in planner_log, "the mission did not follow ROOM_PLAN: want '%s'" % want
assert "t = 0 s: " + want in planner_log, "the mission did not start on tick 0 with the plan"
runs = json.load(open(store))["worlds"][sim["world"]]["runs"]
assert len(runs) == n, "store holds %d runs after run %d" % (len(runs), n)
run = runs[-1]
assert run["collected"] == sim["marbles_collected"] > 0, (run["collected"], sim["marbles_collected"])
assert sum(run["finds"].values()) == run["collected"], run["finds"]
assert run["times"] == sorted(run["times"]) and len(run["times"]) == run["collected"]
assert run["total"] == sim["marbles_total"]
assert run["order"] == learner["order"] and run["policy"] == "q_learning"
print("run %d: ROOM_PLAN followed (%s), store holds %d runs, finds %s" % (n, order, len(runs), run["finds"]))
PY
}
for n in 1 2; do
  "$root/tools/launch" --world "$world" --seed "$n" --logs "$out/run$n" --store "$store" \
    --without logger --max-sim-time 900 || { echo "FAIL: tools/launch exited $? in run $n"; exit 1; }
  check_run "$n"
done
# The second run planned from the first run's finds.
grep -q "1 runs in $store" "$(ls -d "$out/run2"/*/ | head -1)/learner.log" || { echo "FAIL: run 2 did not read run 1"; exit 1; }
# A corrupt store: refused, untouched, and a copy kept.
printf '{"version": 1, "worlds": {"w": {"runs": [{"finds": []}]}}}' > "$store"
cp "$store" "$out/corrupt.json"
status=0
"${BUILD_DIR:-$root/build}/bin/marblebot-learner" --world "$world" --store "$store" 2> "$out/corrupt.err" || status=$?
cat "$out/corrupt.err"
[ $status -eq 2 ] || { echo "FAIL: a corrupt store exited $status, not 2"; exit 1; }
[ "$(wc -l < "$out/corrupt.err")" -eq 1 ] || { echo "FAIL: not one line"; exit 1; }
grep -q "$store: worlds.w.runs\[0\].finds: not an object" "$out/corrupt.err" || { echo "FAIL: file and field not named"; exit 1; }
cmp -s "$store" "$out/corrupt.json" || { echo "FAIL: the corrupt store was changed"; exit 1; }
[ -f "$store.corrupt-1" ] || { echo "FAIL: no copy kept"; exit 1; }
echo "PASS"
