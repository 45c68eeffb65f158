#!/usr/bin/env bash
# chain_realtime_burst.sh CONTROL PROBE ROOT: marblebot-control --realtime, stopped while a
# burst of 100 ticks is published to it (chain_probe), must answer the newest SCAN and count
# every other one as skipped (chain_counts.py realtime-burst).
set -u
control_bin="$1" probe_bin="$2" root="$3"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$control_bin" --realtime > "$out/control.out" 2> "$out/control.log" &
node=$!
"$probe_bin" burst --pid "$node" --count 100
probe_rc=$?
kill -CONT "$node" 2> /dev/null  # in case the probe failed before letting it go on
kill -INT "$node"
wait "$node"
node_rc=$?
echo "chain_realtime_burst: probe $probe_rc, control exit $node_rc"
[ "$probe_rc" -eq 0 ] && [ "$node_rc" -eq 0 ] || { tail -5 "$out/control.log"; exit 1; }
python3 "$root/test/integration/chain_counts.py" realtime-burst "$out/control.out" 100
