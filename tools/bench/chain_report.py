#!/usr/bin/env python3
"""chain_report.py DIR --mode M ...: the table of tools/bench/chain from a launch folder.

Per tick (wall ms, totals over the run divided by the sim's ticks; cpu: the process's CPU
time, all threads, from getrusage, from the node's first tick to its exit): each node's own
compute, decode, encode and send (LcmNode's TickTiming), the sim's sensors (render, less
encode/send) and physics, and its lockstep wait. In lockstep the chain is sequential
(sim -> perception -> planner -> control -> sim), so the wait less the nodes' own time is
what the transport and the scheduler cost: the kernel's copies of every multicast packet
into each of the processes' sockets, LCM's receive threads, the wake-ups, and whatever
else the two cores were doing.
"""
import argparse
import json
import os


def last_json(path):
    if not os.path.exists(path):
        return None
    lines = [l for l in open(path).read().splitlines() if l.startswith("{")]
    return json.loads(lines[-1]) if lines else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--mode", default="lockstep")
    ap.add_argument("--log-bytes", type=int, default=0)
    ap.add_argument("--load", default="")
    ap.add_argument("--config", default="defaults")
    ap.add_argument("--json")
    ap.add_argument("--csv", help="per node and tick: compute, decode, encode, send (ms), for the chart")
    a = ap.parse_args()
    sim = last_json(f"{a.dir}/sim.json")
    planner = last_json(f"{a.dir}/planner.json")
    nodes = {"sim": sim["lcm"],
             "perception": last_json(f"{a.dir}/perception.out"),
             "planner": planner["lcm"] if planner else None,
             "control": last_json(f"{a.dir}/control.out"),
             "learner": last_json(f"{a.dir}/learner.json")}
    ticks = max(sim["ticks"], 1)
    t = sim["timing_ms"]
    wall_ms = sim["wall_time"] * 1e3 / ticks
    print(f"world {sim['world']} seed {sim['seed']}, {sim['mode']}, {sim['ticks']} ticks "
          f"({sim['sim_time']:.1f} s simulated) in {sim['wall_time']:.1f} s wall: "
          f"real-time factor {sim['real_time_factor']:.1f}x; sim config: {a.config}")
    print(f"load average {a.load}; LCM log {a.log_bytes / 1e6:.0f} MB "
          f"({a.log_bytes / ticks / 1e3:.0f} KB a tick)")
    print(f"\nper tick, wall ms (mean; {wall_ms:.3f} ms a tick in all)")
    print(f"{'node':<11}{'compute':>9}{'p50':>8}{'p99':>8}{'decode':>8}{'encode':>8}{'send':>8}"
          f"{'own':>8}{'cpu':>8}  skipped/late")
    own_chain = 0.0
    report = {"sim": sim, "ticks": ticks, "wall_ms_per_tick": wall_ms, "nodes": {},
              "load": a.load, "log_bytes": a.log_bytes, "config": a.config}
    for name, s in nodes.items():
        if s is None or "timing_ms" not in s:  # the learner: once per mission, no ticks
            continue
        tm = s["timing_ms"]
        per = {k: tm[k] / ticks for k in ("compute", "decode", "encode", "send")}
        own = sum(per.values())
        cpu = tm.get("cpu_ticks", 0) / max(tm["ticks"], 1)
        cpu_all = report.setdefault("cpu_ms_per_tick", 0.0) + cpu
        report["cpu_ms_per_tick"] = cpu_all
        if name != "sim":
            own_chain += own
        c = tm["compute_per_tick"]
        print(f"{name:<11}{per['compute']:>9.3f}{c['p50']:>8.3f}{c['p99']:>8.3f}"
              f"{per['decode']:>8.3f}{per['encode']:>8.3f}{per['send']:>8.3f}{own:>8.3f}{cpu:>8.3f}"
              f"  {s['skipped']}/{s['late']}")
        report["nodes"][name] = {"per_tick": per, "own": own, "cpu": cpu, "compute_per_tick": c,
                                 "skipped": s["skipped"], "late": s["late"]}
    print(f"cpu: the processes' CPU time (every thread, user + system) per tick, "
          f"{report.get('cpu_ms_per_tick', 0):.3f} ms in all (lcm-logger's not counted)")
    print(f"\nsim: sensors {t['sensors']['mean']:.3f} (incl. their encode/send), physics "
          f"{t['physics']['mean']:.3f}, wait for DRIVE {t['wait']['mean']:.3f} "
          f"(p50 {t['wait']['p50']:.3f}, p99 {t['wait']['p99']:.3f})")
    if a.mode == "lockstep":
        transport = t["wait"]["mean"] - own_chain
        print(f"chain: the nodes' own time {own_chain:.3f} of the sim's wait "
              f"{t['wait']['mean']:.3f}: transport and scheduling {transport:.3f}")
        report["transport_ms_per_tick"] = transport
    s2d = t["scan_to_drive"]
    print(f"SCAN -> DRIVE ({'the whole chain' if a.mode == 'lockstep' else 'control'}): "
          f"p50 {s2d['p50']:.3f} ms, p99 {s2d['p99']:.3f} ms, max {s2d['max']:.3f} ms "
          f"over {s2d['count']} ticks")
    # The learner publishes ROOM_PLAN once, at mission start: it is in the stack but not in
    # the per-tick chain, so only its exit summary (tools/launch's learner.json) is shown.
    if nodes["learner"] is None:
        print("learner: not running (no learner.json in the run folder)")
    else:
        print(f"learner (not in the per-tick chain): {json.dumps(nodes['learner'])}")
    if a.json:
        json.dump(report, open(a.json, "w"), indent=1)
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("node,compute,decode,encode,send,cpu\n")
            for name, n in report["nodes"].items():
                p = n["per_tick"]
                f.write(f"{name},{p['compute']},{p['decode']},{p['encode']},{p['send']},{n['cpu']}\n")


if __name__ == "__main__":
    main()
