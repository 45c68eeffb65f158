#!/usr/bin/env bash
# sim_lost.sh ROOT CHECK OUT WORLD: the stack in lockstep through tools/launch, the sim
# started beside it; once the run reaches t = 3 s the sim gets SIGKILL. Every node must
# notice (its HEARTBEAT says waiting_for_sim, from LcmNode::watchSim: no HEARTBEAT or
# SIM_STATUS of the sim for 3 s), wait without a busy loop (CPU over a 3 s window, from
# /proc, under 5 % of a core each), and stop when asked (launch sends SIGINT: none may need
# SIGTERM or SIGKILL).
set -uo pipefail
# netns-run's PID namespace keeps the machine's /proc: this script reads /proc/PID of the
# processes it started, so it runs with a /proc of its own PID namespace (a private mount).
if [ "$(id -u)" -eq 0 ] && [ -z "${MARBLEBOT_OWN_PROC:-}" ] && unshare --mount true 2> /dev/null; then
  MARBLEBOT_OWN_PROC=1 exec unshare --mount --mount-proc "$0" "$@"
fi
root="$1"; check="$2"; out="$3"; world="$4"
bin="${BUILD_DIR:-$root/build}/bin"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
nodes=(marblebot-perception marblebot-control marblebot-planner marblebot-learner)
"$root/tools/launch" --world "$world" --seed 1 --without sim,logger --logs "$out" \
  > "$out/launch.txt" 2>&1 &
launch=$!
"$bin/marblebot-sim" --world "$world" --seed 1 --mode lockstep --max-sim-time 300 \
  --expect "$(IFS=,; echo "${nodes[*]}")" > "$out/sim.json" 2> "$out/sim.log" &
sim=$!
trap 'kill -KILL $sim 2> /dev/null; kill -TERM $launch 2> /dev/null; wait' EXIT
"$check" wait-sim-time 3 --timeout 120 || fail "the run never reached t = 3 s"
kill -KILL $sim
wait $sim 2> /dev/null
echo "killed marblebot-sim at t >= 3 s"
"$check" wait-state waiting_for_sim "${nodes[@]}" --timeout 20 || fail "a node did not notice"
dir="$(ls -d "$out"/*/ | head -1)"
# CPU time (user + system, clock ticks) of each node over a 3 s window of waiting.
cpu() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }
declare -A before
while read -r name pid; do before[$name]="$(cpu "$pid")"; done < "$dir/pids"
sleep 3  # the measuring window, not a synchronisation
hz="$(getconf CLK_TCK)"
busy=0
while read -r name pid; do
  used=$(( $(cpu "$pid") - before[$name] ))
  pct=$(( used * 100 / (3 * hz) ))
  echo "$name (pid $pid): ${pct} % of a core while the sim is gone ($used ticks of 1/$hz s in 3 s)"
  [ "$pct" -lt 5 ] || busy=1
done < "$dir/pids"
[ $busy -eq 0 ] || fail "a node busy-waits without the sim"
start=$SECONDS
kill -TERM $launch  # (a background job ignores SIGINT: launch traps TERM alike)
wait $launch
trap - EXIT
cat "$out/launch.txt"
echo "launch stopped every node in $((SECONDS - start)) s"
! grep -q "ignored SIGINT" "$out/launch.txt" || fail "a node ignored SIGINT"
for n in perception control planner learner; do
  grep -q "waiting for it" "$dir/$n.log" || fail "$n logged nothing about the sim going away"
done
echo PASS
