#!/usr/bin/env python3
"""chain_counts.py lockstep DIR | realtime-burst SUMMARY COUNT

Checks the input counts in the exit summaries of the nodes (each node prints one JSON
object on stdout when it stops: answered, skipped, late per input stream; see
docs/architecture.md, "Skipped inputs and timing").

lockstep DIR: a tools/launch run folder (sim.json, perception.out, planner.json,
  control.out). Nothing skipped, nothing late, by any node, and every tick answered: the
  sim stepped every tick on its DRIVE, perception answered every SCAN and CAMERA frame,
  the planner every pose and MARBLES, control every SCAN but at most the one still held
  for its GOAL when the sim stopped.
realtime-burst SUMMARY COUNT: marblebot-control's summary after chain_probe's burst of
  COUNT SCANs to it while it was stopped: every SCAN received, each one either answered
  or skipped as superseded, some skipped, none late.
"""
import json
import sys


def last_json(path):
    with open(path) as f:
        lines = [l for l in f.read().splitlines() if l.startswith("{")]
    if not lines:
        sys.exit(f"FAIL: {path}: no JSON summary")
    return json.loads(lines[-1])


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def nothing_skipped(name, summary):
    for stream, s in summary["inputs"].items():
        print(f"{name} {stream}: received {s['received']}, answered {s['answered']}, "
              f"late {s['late']}, skipped {s['skipped_by_reason']}")
        if s["skipped"] or s["late"]:
            fail(f"{name} {stream}: skipped {s['skipped_by_reason']}, late {s['late']} in lockstep")


def lockstep(folder):
    sim = last_json(f"{folder}/sim.json")
    ticks = sim["ticks"]
    nodes = {"sim": sim["lcm"], "planner": last_json(f"{folder}/planner.json")["lcm"],
             "perception": last_json(f"{folder}/perception.out"),
             "control": last_json(f"{folder}/control.out")}
    for name, summary in nodes.items():
        nothing_skipped(name, summary)
    # The sim stepped ticks 0 .. ticks-1, each on its DRIVE; tick `ticks` was published
    # last, and the sim waited for its DRIVE as well before it stopped (it is not applied),
    # so every node answered all ticks + 1 of them (until 2026-12-21 the planner and control
    # could miss the last one, racing the sim's "stopping" HEARTBEAT).
    want = {("sim", "DRIVE"), ("perception", "SCAN"), ("perception", "CAMERA"),
            ("planner", "POSE_TRUTH"), ("planner", "MARBLES"), ("control", "SCAN")}
    for name, stream in sorted(want):
        n = ticks + 1
        got = nodes[name]["inputs"].get(stream, {}).get("answered", 0)
        if got != n:
            fail(f"{name} answered {got} {stream} ticks of {n} published")
    print(f"PASS: {ticks} ticks, every one answered by every node, nothing skipped or late")


def realtime_burst(path, count):
    scan = last_json(path)["inputs"]["SCAN"]
    print(f"control SCAN: {scan}")
    if scan["received"] != count:
        fail(f"received {scan['received']} of {count} SCANs (a loss must show as a skip)")
    if scan["answered"] + scan["skipped"] != count:
        fail(f"{scan['answered']} answered + {scan['skipped']} skipped != {count} SCANs")
    if scan["skipped_by_reason"].get("superseded", 0) < 1 or scan["late"]:
        fail("a node behind its burst must skip the older SCANs, and answer none late")
    print("PASS: every SCAN of the burst answered or counted as skipped")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "lockstep":
        lockstep(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "realtime-burst":
        realtime_burst(sys.argv[2], int(sys.argv[3]))
    else:
        sys.exit(__doc__)
