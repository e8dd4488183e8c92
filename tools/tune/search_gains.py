#!/usr/bin/env python3
"""Random search of controller settings in lockstep SIL (docs/controller.md, "Tuning").

Each candidate is a controller settings YAML (only the searched keys; the rest keep the
compiled defaults) run through `strider-scenario run` on a suite of scenarios and sensor seeds;
the score adds, per run, the fraction of the scenario survived, the tracked speed over the
commanded one for walking scenarios (and 0.5 for a clean run: no fall, |roll| <= 0.05 rad,
height within 0.75 +- 0.02 m), per push half for surviving it and half for being back at the
commanded speed within 3 s; with --gait-score, walks, pushes and stops also score the swing
apex and the peak foot force (report.json gait). Candidates are drawn around a centre (the
defaults, or --center FILE's values) by perturbing a random subset of the parameters, plus some
drawn uniformly from the whole range.

  tools/tune/search_gains.py --build build --out /tmp/tune --candidates 200
  tools/tune/search_gains.py --build build --out /tmp/tune --center tools/tune/default_center.json

tools/tune/default_center.json holds the shipped defaults in this script's parameters (since session 18
robust_center.json rounded to four digits; the derived swing PD and contact_off_N agree with the
shipped values, rounded from the unrounded climb, to 0.05 %).

Writes OUT/results.jsonl (one line per candidate), OUT/cfg/N.yaml (controller settings),
OUT/cfg/N_robot.yaml (the robot config with the servo-law gains), OUT/best.yaml and OUT/best_robot.yaml.
Lockstep runs are deterministic: a candidate's score is reproducible bit for bit.
"""
import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# key -> (low, high, log-uniform?). Vectors: one value broadcast to the listed components.
SPACE = {
    "swing.touchdown_speed_mps": (0.2, 0.8, False),
    "swing.step_height_m": (0.08, 0.18, False),
    "swing.replan_freeze_phase": (0.5, 0.95, False),
    "thoc.kp_swing_xyz": (100.0, 1500.0, True),
    "thoc.swing_damping_ratio": (0.5, 1.2, False),
    "thoc.kp_swing_z_ratio": (0.25, 5.0, True),
    "thoc.kp_posture_rp": (20.0, 150.0, True),
    "thoc.kp_posture_yaw": (20.0, 150.0, True),
    "thoc.posture_damping_ratio": (0.5, 1.0, False),  # below ~0.5 a search found a gait pitching +-0.1 rad in place (docs/controller.md, session 16)
    "thoc.kp_height": (100.0, 600.0, True),
    "thoc.height_damping_ratio": (0.5, 1.2, False),
    "foot_placement.k_raibert_s": (0.0, 0.25, False),
    "foot_placement.k_raibert_lateral_s": (0.0, 0.25, False),
    "foot_placement.k_integral": (0.0, 0.15, False),
    "gait.swing_duration_s": (0.15, 0.25, False),
    "gait.contact_on_N": (40.0, 200.0, False),
    "gait.early_touchdown_phase": (0.5, 0.9, False),
    "gait.expected_touchdown_phase": (0.65, 1.0, False),
    "contact_force.momentum_observer_gain_per_s": (20.0, 300.0, True),
    "stance_trust.ramp_in_s": (0.0, 0.08, False),
    "stance_trust.ramp_out_s": (0.0, 0.08, False),
    "estimator.base.kin_velocity_sigma_mps": (0.02, 0.2, True),
    "min_step_width_m": (0.08, 0.2, False),
    "mu": (0.3, 0.5, False),
    "touchdown_clearance_m": (0.02, 0.06, False),
    "ground_contact_clearance_m": (-0.005, 0.012, False),  # < 0: only a foot below the stance foot
    "stance_trust_from_contact_force": (0.0, 1.0, False),  # > 0.5: true
    "fz_max_N": (600.0, 1400.0, False),
    "foot_placement.max_step_m": (0.12, 0.45, False),
    "foot_placement.max_lateral_step_m": (0.12, 0.45, False),
    "gait.late_touchdown_max_s": (0.03, 0.12, False),
    "plan_next_while_swinging": (0.0, 1.0, False),  # > 0.5: true
    "swing.start_at_rest": (0.0, 1.0, False),  # > 0.5: true
    "swing.xy_end_phase": (0.7, 1.0, False),
    "mpc.long_horizon": (0.0, 1.0, False),  # > 0.5: N_p / N_c = 10 / 3 (docs/mpc.md), else section 6's 3 / 1
    "fore_aft_mu_scale": (0.6, 1.6, False),  # mpc and thoc: |f_x| <= scale mu f_z (< 1: more lateral mu)
    "posture_integral.ki_per_s3": (0.0, 80.0, False),  # roll and pitch
    "posture_integral.ki_yaw_per_s3": (0.0, 80.0, False),
    "swing_friction_compensation": (0.0, 1.0, False),  # share of the seal friction compensated in swing legs
    "swing_flow_reference": (0.0, 1.0, False),  # share of a swing joint's flow compensation at the reference velocity
    "swing_yaw_lead_s": (0.0, 0.4, False),  # swing foot yaw target: the heading this far ahead at the desired yaw rate
    "max_height_error_m": (0.0, 0.05, False),  # height reference within this of the estimate; 0: the command
    "gait.landing_max_s": (0.0, 0.04, False),  # < 0.005: 0 (off): a kinematic touchdown lands at a bounded speed
    "gait.landing_holds_liftoff": (0.0, 1.0, False),  # > 0.5: true
    "landing.max_speed_mps": (0.2, 1.0, False),
    # Hydraulic servo law (robot config servo_law, control/hydraulics/servo_law.h): written into a
    # copy of config/robot/strider.yaml per candidate.
    # kp per joint kind; upper bounds: the blocked-joint step of test_servo_law settles within
    # 40 ms below them (docs/plant.md).
    "servo_law.kp_hip_yaw_roll": (0.06, 0.14, True),
    "servo_law.kp_hip_pitch": (0.08, 0.19, True),
    "servo_law.kp_knee": (0.08, 0.22, True),
    "servo_law.ki_per_s": (5.0, 60.0, True),
}
ROBOT_YAML = os.path.join(ROOT, "config", "robot", "strider.yaml")

# (scenario file, duration s, kind): kind "walk" scores tracked speed, "push" the pushes, "stop"
# the speed after a commanded stop, "heading" the speed along and across the base's own heading
# over the last 3 s (log.csv, plant truth) against the commanded forward and lateral speed.
# "regression": the closed-loop tests' scenarios; "paper": those and the full case A.
SUITES = {
    "regression": [
        ("config/scenarios/stand.yaml", 6.0, "stand"),
        ("config/scenarios/walk_1mps.yaml", 8.0, "walk"),
        ("config/scenarios/paper_case_a_short.yaml", 12.0, "walk"),
        ("config/scenarios/paper_case_b.yaml", 12.0, "push"),
    ],
}
SUITES["paper"] = SUITES["regression"] + [("config/scenarios/paper_case_a.yaml", 20.0, "walk")]
# The two paper cases only (faster; check a result on "paper" before keeping it).
SUITES["cases"] = [("config/scenarios/paper_case_b.yaml", 12.0, "push"), ("config/scenarios/paper_case_a.yaml", 20.0, "walk")]
# The same with case A held at 2.5 m/s for 10 s (tools/tune/scenarios/paper_case_a_hold.yaml).
SUITES["cases_long"] = [("config/scenarios/paper_case_b.yaml", 12.0, "push"),
                        ("tools/tune/scenarios/paper_case_a_hold.yaml", 25.0, "walk")]
# Issue 16's training suite: the two cases, the stop from 2.5 m/s, the turn at speed and short pushes.
SUITES["locomotion"] = SUITES["cases"] + [("tools/tune/scenarios/stop_2p5.yaml", 15.0, "stop"),
                                          ("tools/tune/scenarios/turn_1p5.yaml", 12.0, "heading"),
                                          ("tools/tune/scenarios/push_short_1mps.yaml", 11.5, "push")]
# The same with downward pushes at three more times (tools/tune/scenarios/push_down_1mps.yaml).
SUITES["locomotion_down"] = SUITES["locomotion"] + [("tools/tune/scenarios/push_down_1mps.yaml", 11.5, "push")]
# The same with case A on the 0.45 floor (tools/tune/scenarios/paper_case_a_friction045.yaml).
SUITES["locomotion_robust"] = SUITES["locomotion"] + [("tools/tune/scenarios/paper_case_a_friction045.yaml", 20.0, "walk")]
# The same with the 0.5 m/s lateral walk (tools/tune/scenarios/lateral_0p5.yaml), which the
# climb of session 17 on locomotion_robust lost (0.34 m/s) for want of it.
SUITES["locomotion_full"] = SUITES["locomotion_robust"] + [("tools/tune/scenarios/lateral_0p5.yaml", 10.0, "heading")]
SUITES["turn"] = [("tools/tune/scenarios/turn_1p5.yaml", 12.0, "heading")]
SUITES["push"] = [("config/scenarios/walk_1mps.yaml", 8.0, "walk"), ("config/scenarios/paper_case_b.yaml", 12.0, "push")]


def flag(v):
    """A boolean parameter's YAML: true above 0.5."""
    return "true" if v > 0.5 else "false"


def settings_yaml(p):
    """The candidate as controller settings YAML (flow style; every value explicit)."""
    ks, zs = p["thoc.kp_swing_xyz"], p["thoc.swing_damping_ratio"]
    kds = 2.0 * zs * math.sqrt(ks)
    kz = ks * p["thoc.kp_swing_z_ratio"]
    kdz = 2.0 * zs * math.sqrt(kz)
    kp_rp, kp_y, zp = p["thoc.kp_posture_rp"], p["thoc.kp_posture_yaw"], p["thoc.posture_damping_ratio"]
    kph, zh = p["thoc.kp_height"], p["thoc.height_damping_ratio"]
    t_sw = p["gait.swing_duration_s"]
    lines = [
        f"min_step_width_m: {p['min_step_width_m']!r}",
        f"touchdown_clearance_m: {p['touchdown_clearance_m']!r}",
        f"ground_contact_clearance_m: {p['ground_contact_clearance_m']!r}",
        f"stance_trust_from_contact_force: {flag(p['stance_trust_from_contact_force'])}",
        f"swing_friction_compensation: {p['swing_friction_compensation']!r}",
        f"swing_flow_reference: {p['swing_flow_reference']!r}",
        f"swing_yaw_lead_s: {p['swing_yaw_lead_s']!r}",
        f"max_height_error_m: {p['max_height_error_m']!r}",
        f"plan_next_while_swinging: {flag(p['plan_next_while_swinging'])}",
        f"mpc: {{{'horizon_prediction: 10, horizon_control: 3, ' if p['mpc.long_horizon'] > 0.5 else ''}"
        f"mu: {p['mu']!r}, fore_aft_mu_scale: {p['fore_aft_mu_scale']!r}, fz_max_N: {p['fz_max_N']!r}}}",
        f"gait: {{swing_duration_s: {t_sw!r}, stance_duration_s: {t_sw!r}, "
        f"contact_on_N: {p['gait.contact_on_N']!r}, contact_off_N: {0.5 * p['gait.contact_on_N']!r}, "
        f"early_touchdown_phase: {p['gait.early_touchdown_phase']!r}, "
        f"expected_touchdown_phase: {p['gait.expected_touchdown_phase']!r}, "
        f"late_touchdown_max_s: {p['gait.late_touchdown_max_s']!r}, "
        f"landing_max_s: {p['gait.landing_max_s'] if p['gait.landing_max_s'] >= 0.005 else 0.0!r}, "
        f"landing_holds_liftoff: {flag(p['gait.landing_holds_liftoff'])}}}",
        f"landing: {{max_speed_mps: {p['landing.max_speed_mps']!r}}}",
        f"foot_placement: {{k_raibert_s: {p['foot_placement.k_raibert_s']!r}, "
        f"k_raibert_lateral_s: {p['foot_placement.k_raibert_lateral_s']!r}, "
        f"k_integral: {p['foot_placement.k_integral']!r}, max_step_m: {p['foot_placement.max_step_m']!r}, "
        f"max_lateral_step_m: {p['foot_placement.max_lateral_step_m']!r}}}",
        f"swing: {{step_height_m: {p['swing.step_height_m']!r}, "
        f"replan_freeze_phase: {p['swing.replan_freeze_phase']!r}, "
        f"touchdown_speed_mps: {p['swing.touchdown_speed_mps']!r}, start_at_rest: {flag(p['swing.start_at_rest'])}, "
        f"xy_end_phase: {p['swing.xy_end_phase']!r}}}",
        f"stance_trust: {{ramp_in_s: {p['stance_trust.ramp_in_s']!r}, ramp_out_s: {p['stance_trust.ramp_out_s']!r}}}",
        "thoc:",
        f"  mu: {p['mu']!r}",
        f"  fore_aft_mu_scale: {p['fore_aft_mu_scale']!r}",
        f"  fz_max_N: {p['fz_max_N']!r}",
        f"  kp_posture: [{kp_rp!r}, {kp_rp!r}, {kp_y!r}]",
        f"  kd_posture: [{2 * zp * math.sqrt(kp_rp)!r}, {2 * zp * math.sqrt(kp_rp)!r}, {2 * zp * math.sqrt(kp_y)!r}]",
        f"  kp_height: {kph!r}",
        f"  kd_height: {2 * zh * math.sqrt(kph)!r}",
        f"  kp_swing: [{ks!r}, {ks!r}, {kz!r}, {ks / 3!r}]",
        f"  kd_swing: [{kds!r}, {kds!r}, {kdz!r}, {kds / math.sqrt(3)!r}]",
        f"estimator: {{base: {{kin_velocity_sigma_mps: {p['estimator.base.kin_velocity_sigma_mps']!r}}}}}",
        f"contact_force: {{momentum_observer_gain_per_s: {p['contact_force.momentum_observer_gain_per_s']!r}}}",
        f"posture_integral: {{ki_per_s3: [{p['posture_integral.ki_per_s3']!r}, {p['posture_integral.ki_per_s3']!r}, "
        f"{p['posture_integral.ki_yaw_per_s3']!r}]}}",
    ]
    return "\n".join(lines) + "\n"


def robot_yaml(p):
    """config/robot/strider.yaml with the candidate's servo-law gains (and the URDF path made absolute)."""
    out, block, found = [], False, set()
    for line in open(ROBOT_YAML).read().splitlines():
        if line.startswith("urdf:"):
            line = "urdf: " + os.path.join(os.path.dirname(ROBOT_YAML), line.split(":", 1)[1].split("#")[0].strip())
        if not line.startswith(" "):
            block = line.startswith("servo_law:")
        elif block:
            key = line.split(":", 1)[0].strip()
            if key == "kp":
                a, b, c = p["servo_law.kp_hip_yaw_roll"], p["servo_law.kp_hip_pitch"], p["servo_law.kp_knee"]
                line = f"  kp: {{hip_yaw: {a!r}, hip_roll: {a!r}, hip_pitch: {b!r}, knee: {c!r}}}"
                found.add(key)
            elif f"servo_law.{key}" in p:
                line = f"  {key}: {p[f'servo_law.{key}']!r}"
                found.add(key)
        out.append(line)
    if found != {"kp", "ki_per_s"}:
        sys.exit(f"{ROBOT_YAML}: servo_law: expected the keys kp and ki_per_s, found {sorted(found)}")
    return "\n".join(out) + "\n"


def draw(rng, centre, share=0.4, width=0.15):
    """Perturb a random share of the parameters of centre (or all, uniformly, if centre is None)."""
    p = {}
    for k, (lo, hi, log) in SPACE.items():
        if centre is None:
            p[k] = math.exp(rng.uniform(math.log(lo), math.log(hi))) if log else rng.uniform(lo, hi)
        else:
            v = centre[k]
            if rng.random() < share:
                v = min(hi, max(lo, v + rng.gauss(0.0, width * (hi - lo))))
            p[k] = v
    return p


def scenario_with_seed(src, seed, out_dir, controller=None):
    """A copy of the scenario with plant.seed set (block-style plant: map, or none) and,
    if given, `controller:` replaced (tools/scenario/results_table.py uses that)."""
    lines = open(os.path.join(ROOT, src)).read().splitlines()
    if controller is not None:
        lines = [line for line in lines if not line.startswith("controller:")] + [f"controller: {controller}"]
    plant = [i for i, line in enumerate(lines) if line.startswith("plant:")]
    if not plant:
        lines += ["plant:", f"  seed: {seed}"]
    elif lines[plant[0]].strip() == "plant:":
        lines.insert(plant[0] + 1, f"  seed: {seed}")
    else:
        sys.exit(f"{src}: plant: must be a block map (one key per line) for --seeds")
    tag = f"_{controller}" if controller is not None else ""
    path = os.path.join(out_dir, f"{os.path.basename(src)[:-5]}{tag}_s{seed}.yaml")
    open(path, "w").write("\n".join(lines) + "\n")
    return path


def heading_speeds(log_csv, t0):
    """Mean truth base velocity (m/s) along and across the base's own heading from t0 to the end,
    and the last row's commanded vx, vy (m/s, heading frame)."""
    along = across = 0.0
    n = 0
    cmd = (float("nan"), float("nan"))
    with open(log_csv) as f:
        for row in csv.DictReader(f):
            if float(row["t_s"]) < t0:
                continue
            yaw, vx, vy = float(row["yaw_rad"]), float(row["vx_mps"]), float(row["vy_mps"])
            along += math.cos(yaw) * vx + math.sin(yaw) * vy
            across += -math.sin(yaw) * vx + math.cos(yaw) * vy
            cmd = (float(row["vx_cmd_mps"]), float(row["vy_cmd_mps"]))
            n += 1
    return (along / n, across / n) + cmd if n else (float("nan"),) * 4


def run_candidate(args, idx, p, scenarios):
    cfg = os.path.join(args.out, "cfg", f"{idx}.yaml")
    open(cfg, "w").write(settings_yaml(p))
    robot = os.path.join(args.out, "cfg", f"{idx}_robot.yaml")
    open(robot, "w").write(robot_yaml(p))
    score, detail = 0.0, {}
    for path, duration, kind in scenarios:
        run_dir = os.path.join(args.out, "runs", f"{idx}_{os.path.basename(path)[:-5]}")
        subprocess.run([os.path.join(args.build, "bin", "strider-scenario"), "run", path, "--out", run_dir,
                        "--mode", "sil", "--no-plots", "--controller", cfg, "--robot", robot], capture_output=True, check=False)
        try:
            r = json.load(open(os.path.join(run_dir, "report.json")))
        except (OSError, ValueError):
            return idx, -1.0, {"error": path}, p
        survived = 1.0 if not r["fell"] else (r["fall_time_s"] or 0.0) / duration
        score += survived
        name = os.path.basename(path)[:-5]
        detail[name] = round(survived, 2)
        if kind == "stop":
            # The stop: the speed over the last 2 s, in full below 0.05 m/s (issue 16), none from 0.5 m/s.
            v = abs(r["vx_mean_last2s_mps"]) if not r["fell"] else 1e9
            score += max(0.0, min(1.0, (0.5 - v) / 0.45))
            detail[name + "_v"] = r["vx_mean_last2s_mps"]
        if kind == "walk":
            v_cmd = max(r["vx_cmd_final_mps"], 1e-6)
            tracked = (r["max_tracked_speed_mps"] or 0.0) / v_cmd
            score += tracked
            detail[name + "_v"] = r["max_tracked_speed_mps"]
            detail[name + "_tracked"] = round(tracked, 4)
            # Half more for a clean run: no fall, |roll| <= 0.05 rad and the height within
            # 0.75 +- 0.02 m throughout (after the first 2 s), the paper's case A thresholds.
            clean = (not r["fell"] and r["roll_abs_max_rad"] <= 0.05 and
                     abs(r["height_min_m"] - 0.75) <= 0.02 and abs(r["height_max_m"] - 0.75) <= 0.02)
            if args.gait_score:  # and upright: a gait leaning 0.3 rad forward is not one to keep
                clean = clean and r["pitch_abs_max_rad"] <= 0.1
            score += 0.5 if clean else 0.0
            detail[name + "_clean"] = int(clean)
        if kind == "heading":
            # Speed along and across the base's heading (the truth yaw) over the last 3 s against the
            # commanded forward and lateral speed: 1 on target, 0 from 0.3 m/s of vector error (a turn
            # that follows the commanded path with its body turned off it crabs, and scores that).
            track = 0.0
            if not r["fell"]:
                along, across, vx_cmd, vy_cmd = heading_speeds(os.path.join(run_dir, "log.csv"), duration - 3.0)
                err = math.hypot(along - vx_cmd, across - vy_cmd)
                track = max(0.0, 1.0 - err / 0.3)
                detail[name + "_along"], detail[name + "_across"] = round(along, 3), round(across, 3)
            score += track
        if args.gait_score and kind in ("walk", "push", "stop", "heading"):
            # Gait quality from the plant's truth (report.json gait): half for the median swing
            # apex reaching --apex-target (a swing, not a shuffle), half for the peak vertical
            # contact force within 1.5 kN (issue 16's touchdown bound); "clean" above also
            # asks |pitch| <= 0.1 rad with --gait-score.
            g = r.get("gait") or {}
            apex = g.get("apex_clearance_p50_m") or 0.0
            peak = g.get("peak_fz_N") or 1e9
            score += 0.5 * min(1.0, max(apex, 0.0) / args.apex_target) + 0.5 * min(1.0, 1500.0 / max(peak, 1.0))
            detail[name + "_apex"] = round(apex, 4)
            detail[name + "_peak"] = round(peak)
        if kind == "push" and r["disturbances"]:
            # Half for surviving a push, half for being back at the commanded speed within 3 s
            # (the case B threshold).
            n = sum(1 for d in r["disturbances"] if d["survived"])
            back = sum(1 for d in r["disturbances"]
                       if d["survived"] and d["recovery_s"] is not None and d["recovery_s"] <= 3.0)
            score += 0.5 * (n + back) / len(r["disturbances"])
            detail[name + "_pushes"] = n
            detail[name + "_back"] = back
    return idx, score / max(len(scenarios), 1), detail, p


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"), help="build directory with bin/strider-scenario")
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--candidates", type=int, default=100)
    ap.add_argument("--seeds", default="1,2", help="plant sensor seeds, comma separated")
    ap.add_argument("--suite", choices=sorted(SUITES), default="regression",
                    help="scenarios scored: regression (the closed-loop tests'), paper (and the full case A), "
                         "push (the 1 m/s walk and case B), cases (case A and B), cases_long, locomotion (the cases, the "
                         "stop from 2.5 m/s, the turn at 1.5 m/s, short pushes at 1 m/s: issue 16), locomotion_robust "
                         "(and case A on friction 0.45), locomotion_full (and the 0.5 m/s lateral walk), turn (the turn only)")
    ap.add_argument("--center", help="JSON file with a candidate's parameters (best.json, default_center.json)")
    ap.add_argument("--uniform-share", type=float, default=0.3, help="share of candidates drawn uniformly")
    ap.add_argument("--perturb-share", type=float, default=0.4, help="share of the parameters perturbed per candidate")
    ap.add_argument("--perturb-width", type=float, default=0.15, help="perturbation std as a share of each range")
    ap.add_argument("--gait-score", action="store_true",
                    help="also score the gait quality of walks, pushes and stops: swing apex and peak contact force "
                         "(report.json gait), and ask a clean walk for |pitch| <= 0.1 rad")
    ap.add_argument("--apex-target", type=float, default=0.03, help="m, swing apex clearance scored in full (--gait-score)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--rng-seed", type=int, default=1)
    ap.add_argument("--min-score", type=float, help="exit 1 if the best score is below this (smoke test)")
    ap.add_argument("--range", action="append", default=[], metavar="KEY=LOW,HIGH",
                    help="search KEY within [LOW, HIGH] instead of its default range (repeatable); the centre is "
                         "clamped into it, e.g. --range ground_contact_clearance_m=-0.005,0.003")
    ap.add_argument("--fix", action="append", default=[], metavar="KEY=VALUE",
                    help="hold a parameter at VALUE in every candidate (repeatable), e.g. --fix swing.start_at_rest=1")
    args = ap.parse_args()
    fixed = {}
    for item in args.fix:
        key, sep, value = item.partition("=")
        if not sep or key not in SPACE:
            sys.exit(f"--fix {item}: expected KEY=VALUE with KEY one of {sorted(SPACE)}")
        try:
            fixed[key] = float(value)
        except ValueError:
            sys.exit(f"--fix {item}: VALUE must be a number")
    for item in args.range:
        key, sep, value = item.partition("=")
        bounds = value.split(",")
        if not sep or key not in SPACE or len(bounds) != 2:
            sys.exit(f"--range {item}: expected KEY=LOW,HIGH with KEY one of {sorted(SPACE)}")
        try:
            lo, hi = float(bounds[0]), float(bounds[1])
        except ValueError:
            sys.exit(f"--range {item}: LOW and HIGH must be numbers")
        if not lo < hi or (SPACE[key][2] and lo <= 0.0):
            sys.exit(f"--range {item}: expected LOW < HIGH (and LOW > 0 for the log-uniform {key})")
        SPACE[key] = (lo, hi, SPACE[key][2])
    for sub in ("cfg", "runs", "scenarios"):
        os.makedirs(os.path.join(args.out, sub), exist_ok=True)
    scenarios = [(scenario_with_seed(src, int(s), os.path.join(args.out, "scenarios")), dur, kind)
                 for src, dur, kind in SUITES[args.suite] for s in args.seeds.split(",")]
    centre = json.load(open(args.center)) if args.center else None
    if centre is not None and set(centre) != set(SPACE):
        sys.exit(f"{args.center}: expected exactly the parameters {sorted(SPACE)}; "
                 f"missing {sorted(set(SPACE) - set(centre))}, unknown {sorted(set(centre) - set(SPACE))}")
    if centre is not None:  # into the (possibly narrowed) ranges
        centre = {k: min(SPACE[k][1], max(SPACE[k][0], v)) for k, v in centre.items()}
    rng = random.Random(args.rng_seed)
    jobs = []
    for i in range(args.candidates):
        if i == 0 and centre is not None:  # the centre itself first: the score to beat
            jobs.append((i, dict(centre)))
            continue
        uniform = centre is None or rng.random() < args.uniform_share
        jobs.append((i, draw(rng, None if uniform else centre, args.perturb_share, args.perturb_width)))
    for _, p in jobs:
        p.update(fixed)
    best = (-1.0, None)
    with ThreadPoolExecutor(args.jobs) as ex, open(os.path.join(args.out, "results.jsonl"), "a") as f:
        for idx, score, detail, p in ex.map(lambda a: run_candidate(args, a[0], a[1], scenarios), jobs):
            f.write(json.dumps({"i": idx, "score": score, "detail": detail, "p": p}) + "\n")
            f.flush()
            print(f"{idx:4d} {score:6.3f} {detail}", flush=True)
            if score > best[0]:
                best = (score, p)
                open(os.path.join(args.out, "best.yaml"), "w").write(settings_yaml(p))
                open(os.path.join(args.out, "best_robot.yaml"), "w").write(robot_yaml(p))
                json.dump(p, open(os.path.join(args.out, "best.json"), "w"), indent=1)
    print(f"best {best[0]:.3f}: {os.path.join(args.out, 'best.yaml')}")
    if args.min_score is not None and best[0] < args.min_score:
        print(f"best score {best[0]:.3f} below --min-score {args.min_score}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
