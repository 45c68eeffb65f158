#!/usr/bin/env bash
# marblebot-sim --expect a node that never comes: after timing.expect_timeout it gives up
# with one line naming the missing nodes, exit 1.
# Usage: sim_expect_timeout.sh BIN_DIR WORLD
set -uo pipefail
bin="$1"; world="$2"
dir=$(mktemp -d)
printf 'timing:\n  expect_timeout: 1.0\n' > "$dir/config.yaml"
"$bin/marblebot-sim" --world "$world" --mode lockstep --expect marblebot-control,nobody \
    --config "$dir/config.yaml" > /dev/null 2> "$dir/err.txt"
status=$?
cat "$dir/err.txt"
grep -q 'no HEARTBEAT from marblebot-control,nobody' "$dir/err.txt"; found=$?
rm -rf "$dir"
[ $status -eq 1 ] && [ $found -eq 0 ]
