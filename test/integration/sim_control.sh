#!/usr/bin/env bash
# SIM_CONTROL pause / resume / reset (with a new seed) / quit take effect.
# Usage: sim_control.sh BIN_DIR PROBE WORLD
set -euo pipefail
bin="$1"; probe="$2"; world="$3"
summary=$(mktemp)
"$bin/marblebot-sim" --world "$world" --mode realtime --rtf 5 --seed 3 --max-sim-time 300 > "$summary" & sim=$!
status=0
"$probe" --timeout 30 || { status=$?; kill $sim 2>/dev/null || true; }
wait $sim || { echo "marblebot-sim exited with $?"; exit 1; }
cat "$summary"
grep -q '"reason":"quit"' "$summary" || { echo "sim did not stop on quit"; status=1; }
grep -q '"seed":42' "$summary" || { echo "reset did not take the new seed"; status=1; }
rm -f "$summary"
exit $status
