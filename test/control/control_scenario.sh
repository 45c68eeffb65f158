#!/usr/bin/env bash
# control_scenario.sh BIN_DIR JUDGE WORLD [--start KIND:INDEX] [--marbles N] [--seed S] -- RUN_ARGS
#
# One control integration scenario as real processes over LCM (run it under test/netns-run):
# marblebot-sim in lockstep expecting marblebot-control and the judge, marblebot-control,
# and control_judge run RUN_ARGS, which publishes GOAL, judges, and quits the simulator.
# The world is a copy of WORLD with the scenario's start and N marbles (camera off).
set -euo pipefail
bin=$1 judge=$2 world=$3
shift 3
start="" marbles=0 seed=1
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  case "$1" in
    --start) start=$2; shift 2 ;;
    --marbles) marbles=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    *) echo "control_scenario.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
shift
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT

"$judge" world --world "$world" ${start:+--scenario "$start"} --marbles "$marbles" --seed "$seed" \
  --out "$tmp/world.yaml"
printf 'camera:\n  enabled: false\n' > "$tmp/sim.yaml"

"$bin/marblebot-sim" --world "$tmp/world.yaml" --config "$tmp/sim.yaml" --seed "$seed" \
  --mode lockstep --expect marblebot-control,control_judge --max-sim-time 300 > "$tmp/sim.json" &
sim=$!
pids+=("$sim")
"$bin/marblebot-control" &
pids+=("$!")

status=0
"$judge" run --world "$tmp/world.yaml" --seed "$seed" "$@" > "$tmp/judge.json" || status=$?
wait "$sim" || { echo "control_scenario.sh: marblebot-sim exited with $?"; status=1; }
echo "judge: $(cat "$tmp/judge.json")"
echo "sim: $(cat "$tmp/sim.json")"
# The judge's collision count is the simulator's own final one: its summary must agree.
judged=$(grep -o '"collisions":-\?[0-9]*' "$tmp/judge.json" || true)
summary=$(grep -o '"collisions":[0-9]*' "$tmp/sim.json" || true)
if [ -z "$summary" ] || [ "$judged" != "$summary" ]; then
  echo "control_scenario.sh: judge ($judged) and simulator summary ($summary) disagree on collisions"
  status=1
fi
exit $status
