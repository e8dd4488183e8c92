#!/usr/bin/env python3
"""Lockstep speed of HIL and SIL: simulated seconds per wall second for one scenario.

Runs the scenario with strider-scenario in SIL and in HIL (strider-plant + striderd on a
virtual bus), both on the lockstep clock, alternating, N times each, and prints the
simulated / wall time ratios (median and range) side by side, with the ratio HIL / SIL
(compare within one run: the machine's load changes between runs). The whole run counts
(start-up, shutdown, report); "loop" is the plant's own simulated / wall time from its first
step (the daemon's first SYNC) to its last (strider-plant's "stopped at" line), i.e. without
start-up and shutdown (an older strider-plant counts from its "ready", so the daemon's start-up too).

--before BUILD also runs HIL with another build's binaries in the same alternation (e.g. a
build of the commit before a change), so a before/after comparison shares the host's load.

Usage: python3 tools/scenario/lockstep_speed.py [--build build] [--before BUILD] [--scenario FILE] [--runs 3]
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(build, scenario, mode, out):
    cmd = [os.path.join(build, "bin", "strider-scenario"), "run", scenario, "--mode", mode, "--clock", "lockstep",
           "--out", out, "--no-plots"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"lockstep_speed: {' '.join(cmd)} failed ({p.returncode}):\n{p.stderr[-2000:]}")
    r = json.load(open(os.path.join(out, "report.json")))
    loop = None
    plant_log = os.path.join(out, "plant.log")
    if os.path.exists(plant_log):
        text = open(plant_log).read()
        m = re.search(r"stopped at t = ([0-9.]+) s \([0-9.]+ s wall, ([0-9.]+) s since the first step\)", text)
        if not m:  # an older strider-plant: wall time since it was ready (includes the daemon's start)
            m = re.search(r"stopped at t = ([0-9.]+) s \(([0-9.]+) s wall\)", text)
        if m and float(m.group(2)) > 0:
            loop = float(m.group(1)) / float(m.group(2))
    return r["duration_s"] / r["wall_s"], loop, r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--scenario", default=os.path.join(ROOT, "config", "scenarios", "paper_case_a.yaml"))
    ap.add_argument("--before", help="another build directory: HIL with its binaries too, alternating")
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    kinds = [("sil", a.build, "sil")]
    if a.before:
        kinds.append(("hil before", a.before, "hil"))
    kinds.append(("hil", a.build, "hil"))
    speeds = {k: [] for k, _, _ in kinds}
    loops = {k: [] for k, _, _ in kinds}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.runs):
            for kind, build, mode in kinds:
                s, loop, r = run(build, a.scenario, mode, os.path.join(tmp, f"{kind.replace(' ', '_')}{i}"))
                speeds[kind].append(s)
                if loop:
                    loops[kind].append(loop)
                print(f"run {i + 1} {kind}: {r['duration_s']:.1f} s simulated in {r['wall_s']:.1f} s wall = "
                      f"{s:.2f}x real time" + (f", loop {loop:.2f}x" if loop else "") +
                      f" ({'FELL' if r['fell'] else 'no fall'})", flush=True)
    print(f"\nscenario {os.path.basename(a.scenario)}, lockstep, {a.runs} runs each, on {os.cpu_count()} CPUs")
    for kind, _, _ in kinds:
        v = speeds[kind]
        line = f"  {kind}: median {statistics.median(v):.2f}x real time (min {min(v):.2f}, max {max(v):.2f})"
        if loops[kind]:
            line += f"; plant loop median {statistics.median(loops[kind]):.2f}x"
        print(line)
    print(f"  HIL / SIL speed: {statistics.median(speeds['hil']) / statistics.median(speeds['sil']):.2f}")
    if a.before:
        print(f"  HIL after / before: {statistics.median(speeds['hil']) / statistics.median(speeds['hil before']):.2f}")


if __name__ == "__main__":
    main()
