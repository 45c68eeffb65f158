#!/usr/bin/env bash
# perception_replay_twice.sh ROOT REPLAY OUT WORLD: records one lockstep run of the stack
# (tools/launch, lcm-logger), then replays its sensor channels twice, each time into a fresh
# marblebot-perception, in lockstep (perception_lockstep_replay); the two replays' outputs
# (every LINES, MARBLES_LIDAR, MARBLES_CAMERA, MARBLES and MAP, hashed) must be identical.
set -uo pipefail
root="$1"; replay="$2"; out="$3"; world="$4"
bin="${BUILD_DIR:-$root/build}/bin"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
"$root/tools/launch" --world "$world" --seed 2 --logs "$out" > "$out/launch.txt" 2>&1 ||
  { cat "$out/launch.txt"; fail "the recorded run failed"; }
log="$(ls "$out"/*.lcmlog)"
for run in 1 2; do
  "$bin/marblebot-perception" --world "$world" > /dev/null 2> "$out/perception$run.log" &
  node=$!
  "$replay" "$log" --out "$out/replay$run.txt" || { kill $node; fail "replay $run failed"; }
  kill -INT $node
  wait $node || fail "perception exited $? after replay $run"
done
rm -f "$log"
echo "replay 1: $(wc -l < "$out/replay1.txt") outputs ($(cut -d' ' -f1 "$out/replay1.txt" | sort | uniq -c | tr '\n' ' '))"
diff -q "$out/replay1.txt" "$out/replay2.txt" > /dev/null || fail "the two replays differ"
echo "PASS: two replays, identical outputs"
