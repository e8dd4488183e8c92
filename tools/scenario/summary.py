#!/usr/bin/env python3
"""Prints the summary table of a strider-scenario report.json (scripts/demo).

Usage: python3 tools/scenario/summary.py out/case_a/report.json
"""
import json
import sys


def fmt(v, unit="", d=3):
    if v is None:
        return "n/a"
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return str(v)
    return f"{v:.{d}f}{unit}"


def main(path):
    try:
        r = json.load(open(path))
    except (OSError, ValueError) as e:
        sys.exit(f"summary: {path}: {e}")
    print(f"  scenario {r.get('scenario')}: {r.get('mode')} / {r.get('clock')}, controller {r.get('controller')}, "
          f"actuator {r.get('actuator')}, estimator {r.get('estimator')}")
    print(f"  transport {r.get('transport')}")
    if r.get("error"):
        print(f"  RUN ENDED EARLY: {r['error']}")
    fell = f"FELL at {fmt(r.get('fall_time_s'), ' s', 2)}" if r.get("fell") else "no fall"
    print(f"  simulated {fmt(r.get('duration_s'), ' s', 2)} (wall {fmt(r.get('wall_s'), ' s', 1)}), {fell}")
    print(f"  speed: max tracked {fmt(r.get('max_tracked_speed_mps'), ' m/s', 2)} (paper: 2.5), "
          f"mean over the last 2 s {fmt(r.get('vx_mean_last2s_mps'), ' m/s', 2)} of "
          f"{fmt(r.get('vx_cmd_final_mps'), ' m/s', 2)} commanded")
    print(f"  height: mean {fmt(r.get('height_mean_m'), ' m')} [{fmt(r.get('height_min_m'))}, {fmt(r.get('height_max_m'))}]")
    print(f"  attitude: |roll| max {fmt(r.get('roll_abs_max_rad'), ' rad')}, |pitch| max {fmt(r.get('pitch_abs_max_rad'), ' rad')}, "
          f"|yaw| max {fmt(r.get('yaw_abs_max_rad'), ' rad')}")
    for d in r.get("disturbances") or []:
        print(f"  push {d.get('impulse_Ns'):.1f} N s at {d.get('t0')} s: "
              f"{'survived' if d.get('survived') else 'FELL'}, recovery {fmt(d.get('recovery_s'), ' s', 2)}")
    t = r.get("timing") or {}
    us = lambda v: "n/a" if v is None else f"{v:.0f}"
    rows = [("servo", "servo_latency_us", "servo_compute_us"), ("thoc", "thoc_latency_us", "thoc_compute_us"),
            ("mpc", "mpc_latency_us", "mpc_compute_us")]
    if any(k in t for _, k, _ in rows):
        over = t.get("overruns") or {}
        print("  thread  wakeup latency us p50/p99/max  compute us p50/p99/max  overruns")
        for name, lat, comp in rows:
            a, b = t.get(lat) or {}, t.get(comp) or {}
            print(f"  {name:<6}  {us(a.get('p50')):>6} /{us(a.get('p99')):>6} /{us(a.get('max')):>7}"
                  f"    {us(b.get('p50')):>6} /{us(b.get('p99')):>6} /{us(b.get('max')):>7}   {over.get(name, 'n/a')}")
        age = t.get("mpc_plan_age_ms") or {}
        print(f"  MPC plan age seen by THOC: p50 {fmt(age.get('p50'), ' ms', 1)}, max {fmt(age.get('max'), ' ms', 1)}")
    for name in ("mpc_solve_us", "thoc_solve_us"):
        p = t.get(name) or {}
        print(f"  {name}: p50 {us(p.get('p50'))} / p99 {us(p.get('p99'))} / max {us(p.get('max'))} us")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
