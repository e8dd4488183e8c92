#!/usr/bin/env python3
"""Lockstep speed of HIL and SIL: simulated seconds per wall second for one scenario.

Runs the scenario with strider-scenario in SIL and in HIL (strider-plant + striderd on a
virtual bus), both on the lockstep clock, alternating, N times each, and prints the
simulated / wall time ratios (median and range) side by side, with the ratio HIL / SIL
(compare within one run: the machine's load changes between runs).

Usage: python3 tools/scenario/lockstep_speed.py [--build build] [--scenario FILE] [--runs 3]
"""
import argparse
import json
import os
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
    return r["duration_s"] / r["wall_s"], r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--scenario", default=os.path.join(ROOT, "config", "scenarios", "paper_case_a.yaml"))
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    speeds = {"sil": [], "hil": []}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.runs):
            for mode in ("sil", "hil"):
                s, r = run(a.build, a.scenario, mode, os.path.join(tmp, f"{mode}{i}"))
                speeds[mode].append(s)
                print(f"run {i + 1} {mode}: {r['duration_s']:.1f} s simulated in {r['wall_s']:.1f} s wall = "
                      f"{s:.2f}x real time ({'FELL' if r['fell'] else 'no fall'})", flush=True)
    print(f"\nscenario {os.path.basename(a.scenario)}, lockstep, {a.runs} runs each, on {os.cpu_count()} CPUs")
    for mode in ("sil", "hil"):
        v = speeds[mode]
        print(f"  {mode}: median {statistics.median(v):.2f}x real time (min {min(v):.2f}, max {max(v):.2f})")
    print(f"  HIL / SIL speed: {statistics.median(speeds['hil']) / statistics.median(speeds['sil']):.2f}")


if __name__ == "__main__":
    main()
