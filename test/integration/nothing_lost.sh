#!/usr/bin/env bash
# nothing_lost.sh ROOT CHECK OUT WORLD [launch options...]: one recorded run of the stack
# through tools/launch; the messages every node says it published (the "published" counts
# of each exit summary) against what lcm-logger wrote, per channel. Every channel must be
# complete but CAMERA, which must keep >= 99 % of its frames. The log is deleted after.
set -uo pipefail
root="$1"; check="$2"; out="$3"; world="$4"; shift 4
rm -rf "$out"; mkdir -p "$out"
"$root/tools/launch" --world "$world" --seed 1 --logs "$out" "$@" || { echo "FAIL: tools/launch failed"; exit 1; }
dir="$(ls -d "$out"/*/ | head -1)"
log="$(ls "$out"/*.lcmlog)"
"$check" counts "$log" > "$out/logged.json" || exit 1
rm -f "$log"
python3 - "$out/logged.json" "$dir" << 'EOF'
import json, os, sys
logged = json.load(open(sys.argv[1]))
published = {}
for name in ("sim.json", "planner.json", "learner.json", "perception.out", "control.out"):
    path = os.path.join(sys.argv[2], name)
    if not os.path.exists(path):
        continue
    for line in open(path):
        try:
            o = json.loads(line)
        except ValueError:
            continue
        counts = o.get("published") or o.get("lcm", {}).get("published") or {}
        for c, n in counts.items():
            published[c] = published.get(c, 0) + n
if not published:
    sys.exit("FAIL: no node summary with published counts")
bad = []
print(f"{'channel':<16}{'published':>10}{'logged':>10}{'kept':>9}")
for c in sorted(published):
    p, l = published[c], logged.get(c, 0)
    kept = 100.0 * l / p if p else 100.0
    need = 99.0 if c == "CAMERA" else 100.0
    print(f"{c:<16}{p:>10}{l:>10}{kept:>8.2f}%")
    if kept < need or l > p:
        bad.append(f"{c}: {l} of {p}")
# PROBE_PING: launch's check that the logger records; LCM_SELF_TEST: liblcm's own, on opening udpm.
extra = sorted(set(logged) - set(published) - {"PROBE_PING", "LCM_SELF_TEST"})
if extra:
    bad.append("logged but published by no node: " + ", ".join(extra))
if bad:
    sys.exit("FAIL: " + "; ".join(bad))
print("PASS: every channel complete" + ("" if logged.get("CAMERA", 0) == published.get("CAMERA", 0) else " (CAMERA >= 99 %)"))
EOF
