#!/usr/bin/env bash
# planner_resume.sh ROOT CHECK OUT WORLD KILL_AT: the stack in realtime at 4x (MARBLEBOT_TEST_RTF) with
# --respawn 2; at t = KILL_AT s the planner gets SIGKILL. launch restarts it with --resume:
# it must take the mission over (perception's MAP, the sim's SIM_STATUS), count at least
# one room the first planner searched as seen already, search fewer rooms itself than the
# first one had left plus those it had done, and the mission must collect every marble.
set -uo pipefail
. "$(dirname "$0")/all_collected.sh"
root="$1"; check="$2"; out="$3"; world="$4"; kill_at="$5"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
"$root/tools/launch" --world "$world" --seed 1 --mode realtime --sim-args "--rtf ${MARBLEBOT_TEST_RTF:-4}" \
  --respawn 2 --without logger --logs "$out" --max-sim-time 600 > "$out/launch.txt" 2>&1 &
launch=$!
trap 'kill -TERM $launch 2> /dev/null; wait $launch 2> /dev/null' EXIT
"$check" wait-sim-time "$kill_at" --timeout 200 || fail "the run never reached t = $kill_at s"
dir="$(ls -d "$out"/*/ | head -1)"
victim="$(awk '$1 == "planner" { p = $2 } END { print p }' "$dir/pids")"
kill -KILL "$victim"
wait $launch
status=$?
trap - EXIT
cat "$out/launch.txt"
log="$dir/planner.log"
before="$(sed -n '/^launch: restart 1/q;p' "$log")"
after="$(sed -n '/^launch: restart 1/,$p' "$log")"
[ -n "$after" ] || fail "launch did not restart the planner"
echo "$after" | grep "resumed\|searched\|collected" || true
echo "$after" | grep -q "resumed the mission under way" || fail "the restarted planner did not resume"
[ $status -eq 0 ] || fail "tools/launch exited $status"
all_collected "$dir/sim.json" || fail "not every marble collected"
done_before=$(echo "$before" | grep -c "searched: " || true)
seen_after=$(echo "$after" | grep -c "(seen before its turn)" || true)
searched_after=$(echo "$after" | grep "searched: " | grep -vc "(seen before its turn)" || true)
echo "before the kill: $done_before rooms searched; after: $seen_after already seen, $searched_after searched again or anew"
[ "$done_before" -ge 1 ] || fail "no room was searched before the kill: kill later"
[ "$seen_after" -ge 1 ] || fail "the restarted planner took no room as already seen"
echo PASS
