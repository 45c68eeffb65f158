#!/usr/bin/env bash
# lcm_missing_route.sh PROBE: without a multicast route a node says what is wrong and how
# to fix it, in one line, and exits 1. Needs the private namespace of netns-run (root) to
# remove the route; exits 77 (skipped) otherwise.
set -u
probe="$1"
ip route del 224.0.0.0/4 dev lo 2>/dev/null || { echo "lcm_missing_route: cannot remove the route (not root?): skipped"; exit 77; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$probe" publish > "$out/stdout.txt" 2> "$out/stderr.txt"
rc=$?
cat "$out/stdout.txt" "$out/stderr.txt"
[ "$rc" -eq 1 ] || { echo "lcm_missing_route: exit code $rc, expected 1"; exit 1; }
# liblcm prints its own advice first; the node's own message is its last line, one line.
last=$(tail -n 1 "$out/stderr.txt")
case "$last" in
  "lcm_probe: "*) ;;
  *) echo "lcm_missing_route: the last line is not the node's own message"; exit 1 ;;
esac
echo "$last" | grep -qF 'Fix: sudo ip link set lo multicast on && sudo ip route add 224.0.0.0/4 dev lo' ||
  { echo "lcm_missing_route: no 'Fix:' in the node's message"; exit 1; }
echo "lcm_missing_route: ok"
