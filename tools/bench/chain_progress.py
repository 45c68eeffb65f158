#!/usr/bin/env python3
"""chain_progress.py LOGS MAX_SIM_TIME --pid PID --progress EXE: progress of one whole run.

tools/bench/chain runs one mission through tools/launch --isolate (its own network
namespace: nothing outside hears its LCM), so the run's simulated time is read where it
lands outside, in lcm-logger's growing log under LOGS: the newest SCAN's utime in the
log's last megabyte. Every 2 s of wall time, while PID lives, it reports that time against
MAX_SIM_TIME through marblebot-progress (common/progress.h): a bar on a terminal, a line at
each tenth otherwise. Reads only; a run without the logger shows no progress.
"""
import argparse
import glob
import os
import struct
import subprocess
import sys
import time

SYNC = struct.pack(">I", 0xEDA1DA01)
TAIL = 1 << 20


def newest_scan_time(path):
    """Simulated seconds of the newest SCAN in the log's tail, or None."""
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - TAIL))
            data = f.read()
    except OSError:
        return None
    best = None
    at = data.find(SYNC)
    while at >= 0 and at + 28 <= len(data):
        _, _, clen, dlen = struct.unpack(">qqII", data[at + 4:at + 28])
        end = at + 28 + clen + dlen
        if clen < 64 and end <= len(data):
            channel = data[at + 28:at + 28 + clen]
            if channel == b"SCAN" and dlen >= 16:
                # after the 8-byte fingerprint: utime (int64, microseconds)
                best = struct.unpack(">q", data[at + 28 + clen + 8:at + 28 + clen + 16])[0] * 1e-6
            at = data.find(SYNC, end)
        else:
            at = data.find(SYNC, at + 1)
    return best


def alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except OSError:
        return False


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("logs")
    ap.add_argument("max_sim_time", type=float)
    ap.add_argument("--pid", type=int, required=True)
    ap.add_argument("--progress", required=True, help="marblebot-progress")
    a = ap.parse_args()
    start = int(time.time())
    terminal = sys.stderr.isatty()
    total = max(1, int(a.max_sim_time))
    last_tenth = -1
    while alive(a.pid):
        time.sleep(2)
        logs = glob.glob(os.path.join(a.logs, "*.lcmlog"))
        t = newest_scan_time(logs[0]) if logs else None
        if t is None:
            continue
        done = min(total, int(t))
        tenth = 10 * done // total
        if not terminal and tenth <= last_tenth:
            continue  # lines mode: one line a tenth, as common/progress.h does
        last_tenth = tenth
        subprocess.run([a.progress, "bench/chain", str(done), str(total), "--since", str(start),
                        "--unit", "s simulated"], check=False)
    if terminal and last_tenth >= 0:
        sys.stderr.write("\n")  # the bar's line ends with the run: the table starts on its own


if __name__ == "__main__":
    main()
