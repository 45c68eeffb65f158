#!/usr/bin/env bash
# netns_split.sh ROOT WORLD OUT [TTL]: the sim in one network namespace, the rest of the
# stack (tools/launch --without sim, lcm-logger included) in another, joined by a veth
# pair that carries the multicast route, LCM at ttl=TTL (default 1: one hop, as between
# two machines on one LAN). The lockstep mission must collect every marble. Needs root
# (network namespaces): exit 77 (skipped) otherwise. Run inside test/netns-run, whose
# private namespace is the stack's side; the sim's side is made here and dies with it.
set -uo pipefail
. "$(dirname "$0")/all_collected.sh"
root="$1"; world="$2"; out="$3"; ttl="${4:-1}"
bin="${BUILD_DIR:-$root/build}/bin"
if [ "$(id -u)" -ne 0 ] || ! unshare -n true 2> /dev/null; then
  echo "SKIPPED: needs root to make network namespaces and a veth pair"; exit 77
fi
# netns-run's PID namespace keeps the machine's /proc: this script reads /proc/PID of the
# processes it started, so it runs with a /proc of its own PID namespace (a private mount).
if [ "$(id -u)" -eq 0 ] && [ -z "${MARBLEBOT_OWN_PROC:-}" ] && unshare --mount true 2> /dev/null; then
  MARBLEBOT_OWN_PROC=1 exec unshare --mount --mount-proc "$0" "$@"
fi
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
# The sim's namespace, held open by a process that only waits (killed at the end); it
# says its pid once it is inside the new namespace.
exec 3< <(unshare --net sh -c 'echo $$; exec sleep 100000')
read -r holder <&3 || fail "cannot make a network namespace"
trap 'kill $holder 2> /dev/null; ip link del mbstack 2> /dev/null' EXIT
simns="/proc/$holder/ns/net"
ip link add mbstack type veth peer name mbsim || fail "cannot make a veth pair"
ip link set mbsim netns "$holder"
ip addr add 10.213.0.1/24 dev mbstack
ip link set mbstack up
ip route replace 224.0.0.0/4 dev mbstack
nsenter --net="$simns" sh -c '
  ip link set lo up
  ip addr add 10.213.0.2/24 dev mbsim
  ip link set mbsim up
  ip route add 224.0.0.0/4 dev mbsim' || fail "cannot set up the sim's namespace"
url="udpm://239.255.76.67:7667?ttl=$ttl"
echo "sim in $(readlink "$simns"), the stack in $(readlink /proc/$$/ns/net), $url over veth"
nodes=marblebot-perception,marblebot-control,marblebot-planner,marblebot-learner
LCM_DEFAULT_URL="$url" "$root/tools/launch" --world "$world" --seed 1 --without sim \
  --logs "$out" > "$out/launch.txt" 2>&1 &
launch=$!
nsenter --net="$simns" env LCM_DEFAULT_URL="$url" "$bin/marblebot-sim" --world "$world" \
  --seed 1 --mode lockstep --lockstep-timeout 30 --max-sim-time 300 --expect "$nodes" \
  > "$out/sim.json" 2> "$out/sim.log" &
sim=$!
wait $launch
status=$?
wait $sim
sim_status=$?
cat "$out/launch.txt"
echo "sim: $(cat "$out/sim.json")"
rm -f "$out"/*.lcmlog
[ $status -eq 0 ] || fail "tools/launch exited $status (sim exited $sim_status, see $out/sim.log)"
all_collected "$out/sim.json" || fail "not every marble collected"
echo PASS
