#!/usr/bin/env bash
# perception_node.sh NODE PROBE WORLD: runs marblebot-perception and the probe as two real
# processes (inside netns-run), then stops the node with SIGTERM and checks its exit code
# and the map files it writes on exit.
set -u
# Camera frames are 230 kB; the default 208 kB socket buffer cannot hold one, so every
# process here asks LCM for a 4 MB receive buffer (rmem_max allows it).
export LCM_DEFAULT_URL="${LCM_DEFAULT_URL:-udpm://239.255.76.67:7667?ttl=0}&recv_buf_size=4194304"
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
