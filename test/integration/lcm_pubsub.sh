#!/usr/bin/env bash
# lcm_pubsub.sh PROBE: a real subscriber and publisher process pair over UDP multicast
# (inside netns-run). The subscriber needs 20 good messages and answers with an ACK; the
# publisher sends until it hears the ACK. Both must exit 0 and say so.
set -u
probe="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$probe" subscribe --count 20 > "$out/sub.txt" & sub=$!
"$probe" publish > "$out/pub.txt"
pub_rc=$?
wait "$sub"
sub_rc=$?
cat "$out/sub.txt" "$out/pub.txt"
[ "$pub_rc" -eq 0 ] || { echo "lcm_pubsub: publisher exited $pub_rc"; exit 1; }
[ "$sub_rc" -eq 0 ] || { echo "lcm_pubsub: subscriber exited $sub_rc"; exit 1; }
grep -qx 'lcm_probe publish: acknowledged' "$out/pub.txt" ||
  { echo "lcm_pubsub: the publisher heard no ACK"; exit 1; }
grep -Eqx 'lcm_probe subscribe: (2[0-9]|[3-9][0-9]|[0-9]{3,}) good, 0 bad, 0 undecodable' "$out/sub.txt" ||
  { echo "lcm_pubsub: the subscriber did not get 20 good messages and nothing else"; exit 1; }
echo "lcm_pubsub: ok"
