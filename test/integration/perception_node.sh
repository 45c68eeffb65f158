#!/usr/bin/env bash
# perception_node.sh NODE PROBE WORLD: runs marblebot-perception and the probe as two real
# processes (inside netns-run), then stops the node with SIGTERM and checks its exit code
# and the map files it writes on exit.
set -u
node_bin="$1" probe_bin="$2" world="$3"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$node_bin" --map-out "$out/map" --world "$world" &
node=$!
"$probe_bin"
probe_rc=$?
kill -TERM "$node"
wait "$node"
node_rc=$?
test -s "$out/map.png" && test -s "$out/map.yaml"
files_rc=$?
echo "perception_node: probe $probe_rc, node exit $node_rc, map files $files_rc"
[ "$probe_rc" -eq 0 ] && [ "$node_rc" -eq 0 ] && [ "$files_rc" -eq 0 ]
