#!/usr/bin/env bash
# viewer_replay.sh ROOT CHECK WORK: records a short lockstep smallworld run (sim,
# perception, control, planner, 6 s simulated) which a live viewer watches (its summary,
# drawn on SIGINT, is checked against the log as below), then
#  - marblebot-viewer draws it from the log to a summary PNG and an MP4 (and once more to
#    the PNG-sequence fallback), which CHECK (viewer_check) compares with the log's poses
#    and the world, and the frame counts with the simulated time;
#  - tools/replay --rerun perception and --rerun control on the log report no difference;
#  - tools/replay --rerun perception with one perception parameter changed reports one.
# Runs inside netns-run; WORK is deleted at the end.
set -uo pipefail
root="$1" check="$2" work="$3"
bin="${BUILD_DIR:-$root/build}/bin"
world="$root/worlds/smallworld.yaml"
rm -rf "$work"; mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A live viewer watches the run: it says when it is subscribed, and draws its summary when
# it is stopped (SIGINT).
"$bin/marblebot-viewer" --world "$world" --headless --summary "$work/live.png" \
  > /dev/null 2> "$work/live.log" &
viewer=$!
trap 'kill -TERM "$viewer" 2> /dev/null; wait "$viewer" 2> /dev/null; rm -rf "$work"' EXIT
for _ in $(seq 1 600); do
  grep -q listening "$work/live.log" && break
  kill -0 "$viewer" 2> /dev/null || break
  sleep 0.1
done
grep -q listening "$work/live.log" || { cat "$work/live.log"; fail "the live viewer did not start"; }

"$root/tools/launch" --world "$world" --seed 1 --max-sim-time 6 --without learner \
  --logs "$work/logs" > "$work/launch.out" 2>&1
log="$(ls "$work"/logs/*.lcmlog 2> /dev/null | head -1)"
[ -s "$log" ] || { cat "$work/launch.out"; fail "tools/launch recorded no log"; }
echo "recorded $(stat -c %s "$log") bytes"
kill -INT "$viewer"
wait "$viewer" || fail "the live viewer exited with $? on SIGINT"
"$check" "$log" --world "$world" --summary "$work/live.png" || fail "the live viewer's summary does not match the log"

# 1 s of simulation per second of video at 10 fps: a frame each 0.1 s simulated.
"$bin/marblebot-viewer" --log "$log" --world "$world" --headless --summary "$work/summary.png" \
  --video "$work/run.mp4" --fps 10 --speed 1 || fail "the viewer failed"
"$check" "$log" --world "$world" --summary "$work/summary.png" --video "$work/run.mp4" --step 0.1 \
  || fail "the summary or the MP4 does not match the log"
"$bin/marblebot-viewer" --log "$log" --world "$world" --headless --summary "$work/summary2.png" \
  --video "$work/seq.mp4" --codec png --fps 5 --speed 1 || fail "the viewer failed (PNG sequence)"
"$check" "$log" --world "$world" --summary "$work/summary2.png" --video "$work/seq.mp4.frames" \
  --step 0.2 || fail "the PNG-sequence fallback does not match the log"
cmp -s "$work/summary.png" "$work/summary2.png" || fail "two drawings of one log differ"

"$root/tools/replay" "$log" --rerun perception || fail "perception's rerun differs from the log"
"$root/tools/replay" "$log" --rerun control || fail "control's rerun differs from the log"
printf 'lines:\n  min_points: 12\n' > "$work/changed.yaml"
"$root/tools/replay" "$log" --rerun perception -- --config "$work/changed.yaml" > "$work/changed.out"
status=$?
cat "$work/changed.out"
[ $status -eq 1 ] || fail "a changed perception parameter reran with exit $status, not 1"
grep -q "^LINES: .*DIFFER" "$work/changed.out" || fail "the changed parameter's LINES were not reported"
echo "PASS"
