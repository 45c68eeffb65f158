#!/usr/bin/env python3
"""chain_hops.py LCMLOG [--json FILE]: the lockstep chain's hops, from lcm-logger's log.

lcm-logger is one more subscriber: it stamps every message when it arrives, on one clock.
For each tick k, from the first arrival of each (channel, tick):
  sim out      SCAN k -> POSE_TRUTH k  (the sim renders and sends the camera between)
  perception   POSE_TRUTH k -> MARBLES k  (perception answers once POSE_TRUTH k is in)
  planner      MARBLES k -> GOAL k
  control      GOAL k -> DRIVE k
  sim step     DRIVE k -> SCAN k+1  (physics, the lidar scan)
Each hop is the next node's receiving, decoding, compute, encoding and sending, and the
transport both ways; less the node's own time (its exit summary) it is the transport and
the scheduling. Every message of this project starts with utime and tick (int64, after
LCM's 8-byte fingerprint), so the tick is read without the generated types.
"""
import argparse
import json
import struct

SYNC = 0xEDA1DA01
CHANNELS = {"SCAN", "CAMERA", "POSE_TRUTH", "MARBLES", "GOAL", "DRIVE"}
HOPS = [("sim out", "SCAN", "POSE_TRUTH", 0), ("perception", "POSE_TRUTH", "MARBLES", 0),
        ("planner", "MARBLES", "GOAL", 0), ("control", "GOAL", "DRIVE", 0),
        ("sim step", "DRIVE", "SCAN", 1)]


def read_arrivals(path):
    first = {}
    with open(path, "rb") as f:
        while True:
            header = f.read(28)
            if len(header) < 28:
                break
            sync, _, utime, clen, dlen = struct.unpack(">IqqII", header)
            if sync != SYNC:
                raise SystemExit(f"{path}: not an LCM log (bad sync word)")
            channel = f.read(clen).decode()
            if channel in CHANNELS and dlen >= 24:
                data = f.read(24)
                tick = struct.unpack(">q", data[16:24])[0]
                first.setdefault((channel, tick), utime)
                f.seek(dlen - 24, 1)
            else:
                f.seek(dlen, 1)
    return first


def quantile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, max(0, int(q * len(v) + 0.999999) - 1))] if v else 0.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("log")
    ap.add_argument("--json")
    a = ap.parse_args()
    first = read_arrivals(a.log)
    ticks = sorted({t for (c, t) in first if c == "SCAN"})
    out = {}
    print("hop (lcm-logger's arrival times)      mean     p50     p99  ms")
    for name, src, dst, step in HOPS:
        d = [(first[(dst, k + step)] - first[(src, k)]) / 1e3 for k in ticks
             if (src, k) in first and (dst, k + step) in first]
        if not d:
            continue
        out[name] = {"mean": sum(d) / len(d), "p50": quantile(d, 0.5), "p99": quantile(d, 0.99),
                     "count": len(d)}
        print(f"{name + ' (' + src + ' -> ' + dst + ')':<36}{out[name]['mean']:>6.3f}"
              f"{out[name]['p50']:>8.3f}{out[name]['p99']:>8.3f}")
    if a.json:
        json.dump(out, open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
