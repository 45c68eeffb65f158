#!/usr/bin/env bash
# perception_replay.sh NODE PROBE: records a live session with lcm-logger (the probe's
# ticks and the node's answers), then replays the recorded sensor channels with
# lcm-logplayer into a fresh node and checks the answers again. Runs inside netns-run.
set -u
# Camera frames are 230 kB; the default 208 kB socket buffer cannot hold one, so every
# process here asks LCM for a 4 MB receive buffer (rmem_max allows it).
export LCM_DEFAULT_URL="${LCM_DEFAULT_URL:-udpm://239.255.76.67:7667?ttl=0}&recv_buf_size=4194304"
node_bin="$1" probe_bin="$2"
dir="$(mktemp -d)"
log="$dir/session.lcm"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; wait "$p" 2>/dev/null; done; rm -rf "$dir"; }
trap cleanup EXIT

lcm-logger --quiet "$log" & logger=$!
pids+=("$logger")
# The logger is recording once a ping shows up in its file.
for i in $(seq 1 500); do
  "$probe_bin" --mode ping
  [ -s "$log" ] && break
done
[ -s "$log" ] || { echo "perception_replay: lcm-logger recorded nothing"; exit 1; }

"$node_bin" & node=$!
pids+=("$node")
"$probe_bin" --mode live || { echo "perception_replay: live session failed"; exit 1; }
kill -TERM "$node"; wait "$node"
kill -INT "$logger"; wait "$logger"
pids=()

# Replay only the sensor channels into a fresh node; the listener checks its answers. The
# log is played again until the listener has what it needs (it may start late).
"$node_bin" & node=$!
pids+=("$node")
"$probe_bin" --mode listen & listener=$!
for i in $(seq 1 30); do
  kill -0 "$listener" 2>/dev/null || break
  lcm-logplayer --speed 4 --regexp '^(SCAN|CAMERA|POSE_TRUTH)$' "$log"
done
wait "$listener"
rc=$?
echo "perception_replay: replayed $(stat -c %s "$log") bytes, listener exit $rc"
exit $rc
