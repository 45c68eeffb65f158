#!/usr/bin/env bash
# marblebot-sim keeps running through garbled and wrong-type DRIVE / SIM_CONTROL messages
# and absurd commands, counts them, and still quits cleanly (exit 0) when told to.
# Usage: sim_garbage.sh BIN_DIR GARBAGE_TOOL WORLD
set -euo pipefail
bin="$1"; garbage="$2"; world="$3"
# Scratch files in a directory of this run's own, next to the test binaries.
tmp=$(mktemp -d "$(dirname "$garbage")/sim_garbage.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
summary="$tmp/summary.json"
"$bin/marblebot-sim" --world "$world" --mode realtime --max-sim-time 60 > "$summary" & sim=$!
status=0
"$garbage" --timeout 20 || { status=$?; kill $sim 2>/dev/null || true; }
wait $sim || { echo "marblebot-sim exited with $?"; exit 1; }
cat "$summary"
# Exact fields: "rejected_commands":4 must not match 40..49 (a ',' or '}' follows a value).
grep -q '"reason":"quit"' "$summary" || { echo "sim did not stop on quit"; status=1; }
grep -Eq '"rejected_commands":4[,}]' "$summary" || { echo "rejected count wrong"; status=1; }
exit $status
