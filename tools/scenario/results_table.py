#!/usr/bin/env python3
"""Runs the shipped scenarios for MPC-THOC and the LMPC baseline and prints the
markdown rows of docs/results.md (SIL, lockstep; metrics from report.json).

  tools/scenario/results_table.py --build build --out /tmp/results [--seeds 1,2,3]
                                  [--controller-settings FILE]

For every scenario and controller it writes a copy of the scenario with
`controller:` (and plant.seed) set, runs `strider-scenario run` on it (plots for
seed 1 only) and prints one table row per scenario and controller for seed 1,
then a per-seed summary line. Exits 1 naming the run when a report is missing.
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "tune"))
from search_gains import scenario_with_seed  # noqa: E402  (the search's scenario copier)
SCENARIOS = ["paper_case_a", "paper_case_a_short", "paper_case_b", "walk_1mps", "stand"]
CONTROLLERS = ["mpc_thoc", "lmpc"]


def fmt(v, unit, digits=2):
    return "-" if v is None else f"{v:.{digits}f} {unit}"


def pushes(r):
    out = []
    for d in r.get("disturbances", []):
        axis = "xyz"[max(range(3), key=lambda k: abs(d["force_N"][k]))]
        sign = "-" if d["force_N"]["xyz".index(axis)] < 0 else "+"
        rec = f" ({d['recovery_s']:.1f} s)" if d.get("recovery_s") is not None else ""
        out.append(f"{sign}{axis}: {'yes' + rec if d['survived'] else 'no'}")
    return ", ".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--controller-settings", help="controller settings YAML (default: compiled defaults)")
    args = ap.parse_args()
    os.makedirs(os.path.join(args.out, "scenarios"), exist_ok=True)
    seeds = [int(s) for s in args.seeds.split(",")]
    reports = {}
    for name in SCENARIOS:
        for ctrl in CONTROLLERS:
            for seed in seeds:
                path = scenario_with_seed(f"config/scenarios/{name}.yaml", seed, os.path.join(args.out, "scenarios"), ctrl)
                run_dir = os.path.join(args.out, f"{name}_{ctrl}_s{seed}")
                cmd = [os.path.join(args.build, "bin", "strider-scenario"), "run", path, "--mode", "sil", "--out", run_dir]
                if seed != seeds[0]:
                    cmd.append("--no-plots")
                if args.controller_settings:
                    cmd += ["--controller", args.controller_settings]
                subprocess.run(cmd, capture_output=True, check=False)
                try:
                    reports[(name, ctrl, seed)] = json.load(open(os.path.join(run_dir, "report.json")))
                except (OSError, ValueError):
                    sys.exit(f"results_table.py: no report for {run_dir} ({' '.join(cmd)})")
    print("| scenario | controller | fell at | max tracked speed | v, last 2 s | height mean | "
          "max abs roll (after 2 s) | case B pushes survived (recovery) |")
    print("|---|---|---|---|---|---|---|---|")
    for name in SCENARIOS:
        for ctrl in CONTROLLERS:
            r = reports[(name, ctrl, seeds[0])]
            fell = f"{r['fall_time_s']:.2f} s (command {r['vx_cmd_final_mps']:.1f} m/s)" if r["fell"] else "no fall"
            print(f"| {name} | {ctrl} | {fell} | {fmt(r['max_tracked_speed_mps'], 'm/s')} | "
                  f"{fmt(r['vx_mean_last2s_mps'], 'm/s')} | {fmt(r['height_mean_m'], 'm', 3)} | "
                  f"{fmt(r['roll_abs_max_rad'], 'rad', 3)} | {pushes(r)} |")
    print()
    for name in SCENARIOS:
        for ctrl in CONTROLLERS:
            per_seed = []
            for seed in seeds:
                r = reports[(name, ctrl, seed)]
                s = f"s{seed}: " + (f"fell {r['fall_time_s']:.1f} s" if r["fell"] else "ok")
                s += f", tracked {r['max_tracked_speed_mps'] or 0:.2f}"
                if r.get("disturbances"):
                    s += f", pushes {sum(1 for d in r['disturbances'] if d['survived'])}/{len(r['disturbances'])}"
                per_seed.append(s)
            print(f"- {name} {ctrl}: " + "; ".join(per_seed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
