#!/usr/bin/env bash
# marblebot-sim keeps running through garbled and wrong-type DRIVE / SIM_CONTROL messages
# and absurd commands, counts them, and still quits cleanly (exit 0) when told to.
# Usage: sim_garbage.sh BIN_DIR GARBAGE_TOOL WORLD
set -euo pipefail
bin="$1"; garbage="$2"; world="$3"
"$bin/marblebot-sim" --world "$world" --mode realtime --max-sim-time 60 > /tmp/sim_garbage.$$.json & sim=$!
status=0
"$garbage" --timeout 20 || { status=$?; kill $sim 2>/dev/null || true; }
wait $sim || { echo "marblebot-sim exited with $?"; exit 1; }
cat /tmp/sim_garbage.$$.json
grep -q '"reason":"quit"' /tmp/sim_garbage.$$.json || { echo "sim did not stop on quit"; status=1; }
grep -q '"rejected_commands":4' /tmp/sim_garbage.$$.json || { echo "rejected count wrong"; status=1; }
rm -f /tmp/sim_garbage.$$.json
exit $status
