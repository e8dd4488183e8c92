#!/usr/bin/env python3
"""Issue 16's measurements beyond the paper: the push envelope, the agility runs and the
robustness table (SIL lockstep, hydraulic, Kalman filter; metrics from the plant's truth).

  tools/scenario/locomotion_suite.py envelope   --out DIR [--speed 1.0] [--durations 0.5,0.1]
                                                [--phases 0,0.107,0.214,0.321] [--seeds 101] [--jobs 2]
  tools/scenario/locomotion_suite.py agility    --out DIR [--seeds 101]
  tools/scenario/locomotion_suite.py robustness --out DIR [--seeds 101]
  common: [--build build] [--controller FILE] [--robot FILE]

envelope: walk at --speed, push the base CoM in 8 world directions (0 = +x, 45 degree
steps) and -z, for each push duration and gait phase (seconds added to the push start,
2.5 s after the ramp to --speed ends: 5 s at 1 m/s, see ramp_s), and bisect the impulse
between the largest survived and the smallest fallen one (to 2.5 N s, from 30 N s up). A direction's figure is the smallest over phases and seeds.
Writes DIR/envelope.json, DIR/envelope.md (markdown table) and DIR/envelope_polar.png.

agility: the issue's table runs (ramp to 3 m/s, turning at 1.5 m/s, stop from 2 / 2.5 m/s,
lateral 0.3 / 0.5 m/s, backward 0.5 m/s, command steps, gait quality at 2.5 m/s).
Writes DIR/agility.json and DIR/agility.md.

robustness: the plant variations of docs/plant.md one at a time against case A, case B,
the stop from 2 m/s, the lateral 0.3 m/s walk, the 0.8 rad/s turn at 1.5 m/s and a 45 N s 0.5 s
push in 8 directions.
Writes DIR/robustness.json and DIR/robustness.md.

Seeds: the defaults were tuned on sensor seeds 1-5 (docs/controller.md); 101 and up are
held out. Each run is a generated scenario under DIR/scenarios; every report is kept.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Plant variations of issue 16 (scenario `plant:` keys, docs/plant.md).
VARIATIONS = [
    ("nominal", {}),
    ("base mass x0.85", {"base_mass_scale": 0.85}),
    ("base mass x1.15", {"base_mass_scale": 1.15}),
    ("friction 0.45", {"friction": 0.45}),
    ("friction 0.9", {"friction": 0.9}),
    ("+1 ms sensor latency", {"extra_sensor_latency_ms": 1.0}),
    ("valve bandwidth x0.7", {"valve_bandwidth_scale": 0.7}),
    ("supply pressure x0.85", {"supply_pressure_scale": 0.85}),
    ("IMU roll/pitch bias 0.5 deg", {"imu_roll_bias_deg": 0.5, "imu_pitch_bias_deg": 0.5}),
]


def scenario_yaml(name, duration_s, command, pushes=(), plant=None, seed=1):
    """Scenario text: command [(t, vx, vy, wz, shape)], pushes [(t0, t1, fx, fy, fz)]."""
    lines = [f"name: {name}", f"duration_s: {duration_s}", "height_m: 0.75", "controller: mpc_thoc", "command:"]
    for t, vx, vy, wz, shape in command:
        lines.append(f"  - {{t: {t}, vx: {vx}, vy: {vy}, wz: {wz}, shape: {shape}}}")
    if pushes:
        lines.append("disturbances:")
        for t0, t1, fx, fy, fz in pushes:
            lines.append(f"  - {{t0: {t0:.4f}, t1: {t1:.4f}, force_N: [{fx:.3f}, {fy:.3f}, {fz:.3f}]}}")
    lines += ["plant:", "  actuator: hydraulic", f"  seed: {seed}"]
    for k, v in (plant or {}).items():
        lines.append(f"  {k}: {v}")
    return "\n".join(lines) + "\n"


class Runner:
    def __init__(self, args):
        self.args = args
        self.exe = os.path.join(args.build, "bin", "strider-scenario")
        if not os.access(self.exe, os.X_OK):
            sys.exit(f"locomotion_suite.py: {self.exe}: not built (cmake --build {args.build})")
        os.makedirs(os.path.join(args.out, "scenarios"), exist_ok=True)
        os.makedirs(os.path.join(args.out, "runs"), exist_ok=True)

    def run(self, tag, text, log_rate_Hz=100):
        """Runs one scenario (SIL lockstep, no plots, log.csv at log_rate_Hz); returns (report, run dir)
        or exits naming it."""
        path = os.path.join(self.args.out, "scenarios", tag + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        run_dir = os.path.join(self.args.out, "runs", tag)
        cmd = [self.exe, "run", path, "--mode", "sil", "--out", run_dir, "--no-plots", "--log-rate", str(log_rate_Hz)]
        if self.args.controller:
            cmd += ["--controller", self.args.controller]
        if self.args.robot:
            cmd += ["--robot", self.args.robot]
        p = subprocess.run(cmd, capture_output=True, text=True, check=False)
        try:
            with open(os.path.join(run_dir, "report.json")) as f:
                report = json.load(f)
        except (OSError, ValueError):
            sys.exit(f"locomotion_suite.py: no report for {tag} ({' '.join(cmd)}): {p.stderr.strip()[-400:]}")
        return report, run_dir

    def map(self, jobs):
        """jobs: [(tag, text[, log_rate_Hz])] -> [(report, run_dir)] in order, --jobs at a time."""
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as pool:
            return list(pool.map(lambda j: self.run(*j), jobs))


def read_log(run_dir):
    with open(os.path.join(run_dir, "log.csv")) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def heading_velocity(row):
    """Base velocity in the heading frame (forward, left), from the world-frame truth."""
    c, s = math.cos(row["yaw_rad"]), math.sin(row["yaw_rad"])
    return c * row["vx_mps"] + s * row["vy_mps"], -s * row["vx_mps"] + c * row["vy_mps"]


def window(rows, t0, t1):
    return [r for r in rows if t0 <= r["t_s"] < t1]


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


# ---------------------------------------------------------------------------------------------
# Push envelope

SETTLE_S = 2.5     # s at speed before the push (1 m/s: ramp to 2.5 s, push at 5 s)
AFTER_S = 3.5      # s simulated after the push (the report's survival window is 3 s)
START_NS = 30.0
MAX_NS = 240.0
RESOLUTION_NS = 2.5


def ramp_s(speed):
    """Quintic ramp time to `speed`: 2.5 s up to 1 m/s, growing with the square of the speed
    above (2 m/s: 10 s; case A reaches 2 m/s after ~11 s). The walk of a steeper ramp fell
    before any push (2 m/s in 2.5 s: at 2.15 s)."""
    return 2.5 * max(1.0, abs(speed)) ** 2


def push_start_s(speed, phase):
    return ramp_s(speed) + SETTLE_S + phase


def walk_command(speed):
    T = ramp_s(speed)
    return [(0.0, 0.0, 0.0, 0.0, "linear"), (T, speed, 0.0, 0.0, "quintic"), (T + 60.0, speed, 0.0, 0.0, "linear")]


def push_text(speed, direction, impulse, duration, phase, seed, plant=None):
    t0 = push_start_s(speed, phase)
    f = impulse / duration
    if direction == "-z":
        fx, fy, fz = 0.0, 0.0, -f
    else:
        a = math.radians(direction)
        fx, fy, fz = f * math.cos(a), f * math.sin(a), 0.0
    return scenario_yaml("push", round(t0 + duration + AFTER_S, 3), walk_command(speed),
                         [(t0, t0 + duration, fx, fy, fz)], plant, seed)


def push_tag(speed, direction, impulse, duration, phase, seed, prefix="env"):
    d = "mz" if direction == "-z" else f"{direction:03d}"
    return f"{prefix}_v{speed:g}_d{d}_J{impulse:g}_T{duration:g}_p{phase:g}_s{seed}"


def survived(report):
    ds = report.get("disturbances", [])
    return bool(ds) and ds[0]["survived"] and report["completed"]


def bisect_case(runner, speed, direction, duration, phase, seed):
    """Largest survived impulse below the first fall, N s (0 if START_NS falls); trials list."""
    trials = []

    def ok(j):
        tag = push_tag(speed, direction, j, duration, phase, seed)
        rep, _ = runner.run(tag, push_text(speed, direction, j, duration, phase, seed))
        t0 = push_start_s(speed, phase)
        if rep["fell"] and rep["fall_time_s"] is not None and rep["fall_time_s"] < t0:
            sys.exit(f"locomotion_suite.py: {tag}: the walk at {speed:g} m/s fell at {rep['fall_time_s']:.2f} s, "
                     f"before the push at {t0:g} s: no envelope at this speed")
        trials.append((j, survived(rep)))
        return trials[-1][1]

    lo, hi = 0.0, None
    j = START_NS
    while j <= MAX_NS:  # grow by 1.5x until a fall
        if ok(j):
            lo = j
            j *= 1.5
        else:
            hi = j
            break
    if hi is None:
        return lo, trials
    while hi - lo > RESOLUTION_NS:
        mid = 0.5 * (lo + hi)
        if ok(mid):
            lo = mid
        else:
            hi = mid
    return lo, trials


def envelope(args, runner):
    directions = list(range(0, 360, 45)) + ["-z"]
    durations = [float(x) for x in args.durations.split(",")]
    phases = [float(x) for x in args.phases.split(",")]
    seeds = [int(s) for s in args.seeds.split(",")]
    cases = [(d, T, p, s) for d in directions for T in durations for p in phases for s in seeds]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        found = list(pool.map(lambda c: bisect_case(runner, args.speed, c[0], c[1], c[2], c[3]), cases))
    result = {"speed_mps": args.speed, "phases_s": phases, "seeds": seeds, "durations_s": durations, "cases": []}
    for (d, T, p, s), (j, trials) in zip(cases, found):
        result["cases"].append({"direction": d, "duration_s": T, "phase_s": p, "seed": s, "survived_Ns": j,
                                "trials": trials})
    with open(os.path.join(args.out, "envelope.json"), "w") as f:
        json.dump(result, f, indent=1)
    table = envelope_table(result)
    with open(os.path.join(args.out, "envelope.md"), "w") as f:
        f.write(table)
    print(table)
    polar_plot(result, os.path.join(args.out, "envelope_polar.png"))
    return 0


def envelope_min(result, direction, duration):
    vals = [c["survived_Ns"] for c in result["cases"] if c["direction"] == direction and c["duration_s"] == duration]
    return min(vals) if vals else None


def envelope_table(result):
    durations = result["durations_s"]
    head = "| direction | " + " | ".join(f"{T:g} s push: survived (min over phases {result['phases_s']}, "
                                          f"seeds {result['seeds']})" for T in durations) + " |\n"
    out = head + "|---|" + "---|" * len(durations) + "\n"
    names = {0: "+x (forward)", 45: "+x+y", 90: "+y (left)", 135: "-x+y", 180: "-x (backward)", 225: "-x-y",
             270: "-y (right)", 315: "+x-y", "-z": "-z (down)"}
    for d in list(range(0, 360, 45)) + ["-z"]:
        out += f"| {names[d]} | " + " | ".join(f"{envelope_min(result, d, T):.1f} N s" for T in durations) + " |\n"
    return out


def pyplot():
    """matplotlib (Agg). Called before any run: without matplotlib in this interpreter it
    re-executes the script under Debian's python3 (tools/plot/agg_matplotlib.py)."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "plot"))
    from agg_matplotlib import pyplot as agg  # noqa: E402
    return agg("locomotion_suite.py")


def polar_plot(result, path):
    plt = pyplot()
    fig = plt.figure(figsize=(5.5, 5.5))
    ax = fig.add_subplot(projection="polar")
    dirs = list(range(0, 360, 45))
    for T in result["durations_s"]:
        r = [envelope_min(result, d, T) for d in dirs]
        th = [math.radians(d) for d in dirs]
        ax.plot(th + th[:1], r + r[:1], marker="o", label=f"{T:g} s pushes")
    req = [86.0 if d in (90, 270) else 45.0 for d in dirs]
    th = [math.radians(d) for d in dirs]
    ax.plot(th + th[:1], req + req[:1], "k--", linewidth=1, label="issue 16 minimum")
    ax.set_title(f"survived impulse, N s, walking +x at {result['speed_mps']:g} m/s\n(world directions, 0 deg = +x)",
                 fontsize=9)
    ax.legend(loc="lower left", fontsize=8, bbox_to_anchor=(-0.1, -0.12))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


# ---------------------------------------------------------------------------------------------
# Agility, gait quality

def urdf_mass_kg():
    import xml.etree.ElementTree as ET
    root = ET.parse(os.path.join(ROOT, "config", "robot", "strider.urdf")).getroot()
    return sum(float(m.get("value")) for m in root.iter("mass"))


def agility_runs(seed, plant=None):
    """(tag, description, scenario text, evaluator(report, rows) -> dict)."""
    q = "quintic"
    runs = []

    def add(tag, what, duration, command, evaluate):
        runs.append((f"{tag}_s{seed}", what, scenario_yaml(tag, duration, command, (), plant, seed), evaluate))

    def speed_hold(t0, t1, axis):
        def ev(rep, rows):
            w = window(rows, t0, t1)
            v = [heading_velocity(r)[axis] for r in w]
            return {"fell": rep["fell"], "fall_time_s": rep["fall_time_s"], "mean_mps": mean(v)}
        return ev

    add("ramp_3mps", "ramp 0 -> 3 m/s over 18 s, hold 5 s", 23.0,
        [(0, 0, 0, 0, "linear"), (18.0, 3.0, 0, 0, q), (23.0, 3.0, 0, 0, "linear")], speed_hold(21.0, 23.0, 0))
    add("turn_1p5", "1.5 m/s, then 0.8 rad/s turn for 4 s", 12.0,
        [(0, 0, 0, 0, "linear"), (4.0, 1.5, 0, 0, q), (6.0, 1.5, 0, 0, "linear"), (7.0, 1.5, 0, 0.8, q),
         (11.0, 1.5, 0, 0.8, "linear")], speed_hold(10.0, 12.0, 0))

    def stop_ev(t_stop_end):
        def ev(rep, rows):
            out = {"fell": rep["fell"], "fall_time_s": rep["fall_time_s"]}
            for dt in (2.0, 4.5):
                w = window(rows, t_stop_end + dt - 0.25, t_stop_end + dt + 0.25)
                # Drift: the mean velocity over 0.5 s (about a gait cycle: the step sway averages out).
                out[f"speed_{dt:g}s_after_mps"] = math.hypot(mean([r["vx_mps"] for r in w]), mean([r["vy_mps"] for r in w]))
                out[f"vx_{dt:g}s_after_mps"] = mean([heading_velocity(r)[0] for r in w])
            return out
        return ev

    for v in (2.0, 2.5):
        add(f"stop_{v:g}".replace(".", "p"), f"{v:g} m/s, stop to 0 over 1.5 s", 17.0,
            [(0, 0, 0, 0, "linear"), (8.0, v, 0, 0, q), (10.0, v, 0, 0, "linear"), (11.5, 0.0, 0, 0, q),
             (17.0, 0.0, 0, 0, "linear")], stop_ev(11.5))
    for vy in (0.3, 0.5):
        add(f"lateral_{vy:g}".replace(".", "p"), f"lateral {vy:g} m/s", 12.0,
            [(0, 0, 0, 0, "linear"), (2.5, 0, vy, 0, q), (12.0, 0, vy, 0, "linear")], speed_hold(10.0, 12.0, 1))
    add("backward_0p5", "backward 0.5 m/s", 12.0,
        [(0, 0, 0, 0, "linear"), (2.5, -0.5, 0, 0, q), (12.0, -0.5, 0, 0, "linear")], speed_hold(10.0, 12.0, 0))
    add("step_vx", "vx command step 0 -> 0.5 m/s at 2 s", 8.0,
        [(0, 0, 0, 0, "linear"), (2.0, 0.5, 0, 0, "step"), (8.0, 0.5, 0, 0, "linear")], speed_hold(6.0, 8.0, 0))
    add("step_vy", "vy command step 0 -> 0.5 m/s at 2 s", 8.0,
        [(0, 0, 0, 0, "linear"), (2.0, 0, 0.5, 0, "step"), (8.0, 0, 0.5, 0, "linear")], speed_hold(6.0, 8.0, 1))

    mass = urdf_mass_kg()

    def gait_ev(rep, rows):
        w = window(rows, 16.0, 20.0)  # at 2.5 m/s
        fz = max(max(r["fz_true_l_N"], r["fz_true_r_N"]) for r in w) if w else float("nan")
        yaw = max(abs(r["yaw_rad"]) for r in w) if w else float("nan")
        z = [r["z_m"] for r in w]
        # Mechanical cost of transport: sum |tau qd| over the hydraulic joints / (m g distance), with
        # the plant's truth actuator torque (log.csv taut_*) and joint velocity (qd_*).
        work, dist = 0.0, 0.0
        for a, b in zip(w, w[1:]):
            dt = b["t_s"] - a["t_s"]
            work += dt * sum(abs(b[k] * b["qd_" + k[5:]]) for k in b if k.startswith("taut_"))
            dist += dt * math.hypot(b["vx_mps"], b["vy_mps"])
        return {"fell": rep["fell"], "fall_time_s": rep["fall_time_s"], "peak_fz_N": fz, "yaw_abs_max_rad": yaw,
                "height_min_m": min(z) if z else None, "height_max_m": max(z) if z else None,
                "cot_mech": work / (mass * 9.81 * dist) if dist > 0 else None,
                # whole run after 2 s, from report.json gait (plant truth: swing apex above the floor)
                "swing_apex_p50_m": (rep.get("gait") or {}).get("apex_clearance_p50_m")}

    add("gait_2p5", "case A ramp to 2.5 m/s, gait quality over 16-20 s", 20.0,
        [(0, 0, 0, 0, "linear"), (15.0, 2.5, 0, 0, q), (20.0, 2.5, 0, 0, "linear")], gait_ev)
    return runs


def fmt(v, digits=2):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.{digits}f}" if isinstance(v, float) else str(v)


def result_text(m):
    parts = [f"fell at {m['fall_time_s']:.2f} s" if m.get("fell") else "no fall"]
    for k, v in m.items():
        if k in ("fell", "fall_time_s"):
            continue
        parts.append(f"{k} {fmt(v, 0 if k == 'peak_fz_N' else 3)}")
    return ", ".join(parts)


def agility(args, runner):
    seeds = [int(s) for s in args.seeds.split(",")]
    out = {}
    for seed in seeds:
        runs = agility_runs(seed)
        # 1 kHz logs: a touchdown's force peak lasts a few ms (100 Hz rows miss most of it).
        done = runner.map([(tag, text, 1000) for tag, _, text, _ in runs])
        for (tag, what, _, ev), (rep, run_dir) in zip(runs, done):
            out.setdefault(what, {})[seed] = ev(rep, read_log(run_dir))
    with open(os.path.join(args.out, "agility.json"), "w") as f:
        json.dump(out, f, indent=1)
    table = "| run | " + " | ".join(f"seed {s}" for s in seeds) + " |\n|---|" + "---|" * len(seeds) + "\n"
    for what, per_seed in out.items():
        table += f"| {what} | " + " | ".join(result_text(per_seed[s]) for s in seeds) + " |\n"
    with open(os.path.join(args.out, "agility.md"), "w") as f:
        f.write(table)
    print(table)
    return 0


# ---------------------------------------------------------------------------------------------
# Robustness

def robustness(args, runner):
    seeds = [int(s) for s in args.seeds.split(",")]
    case_a = open(os.path.join(ROOT, "config/scenarios/paper_case_a.yaml")).read()
    case_b = open(os.path.join(ROOT, "config/scenarios/paper_case_b.yaml")).read()

    def with_plant(text, plant, seed):
        lines = text.rstrip("\n").splitlines()
        i = lines.index("plant:")
        extra = [f"  seed: {seed}"] + [f"  {k}: {v}" for k, v in plant.items()]
        return "\n".join(lines[:i + 1] + extra + lines[i + 1:]) + "\n"

    rows = {}
    for name, plant in VARIATIONS:
        for seed in seeds:
            slug = name.replace(" ", "_").replace("/", "_").replace(".", "p").replace("+", "plus")
            agil = {what: (tag, text, ev) for tag, what, text, ev in agility_runs(seed, plant)}
            stop = agil["2 m/s, stop to 0 over 1.5 s"]
            lat = agil["lateral 0.3 m/s"]
            turn = agil["1.5 m/s, then 0.8 rad/s turn for 4 s"]
            jobs = [(f"rob_{slug}_caseA_s{seed}", with_plant(case_a, plant, seed)),
                    (f"rob_{slug}_caseB_s{seed}", with_plant(case_b, plant, seed)),
                    (f"rob_{slug}_stop_s{seed}", stop[1]), (f"rob_{slug}_lat_s{seed}", lat[1]),
                    (f"rob_{slug}_turn_s{seed}", turn[1])]
            jobs += [(push_tag(1.0, d, 45.0, 0.5, 0.0, seed, f"rob_{slug}"), push_text(1.0, d, 45.0, 0.5, 0.0, seed, plant))
                     for d in range(0, 360, 45)]
            done = runner.map(jobs)
            a, b = done[0][0], done[1][0]
            st = stop[2](done[2][0], read_log(done[2][1]))
            la = lat[2](done[3][0], read_log(done[3][1]))
            tu = turn[2](done[4][0], read_log(done[4][1]))
            pushes = [survived(r) for r, _ in done[5:]]
            rows.setdefault(name, {})[seed] = {
                "case_a": {"fell": a["fell"], "fall_time_s": a["fall_time_s"], "vx_last2s": a["vx_mean_last2s_mps"],
                           "height_mean": a["height_mean_m"], "roll_max": a["roll_abs_max_rad"]},
                "case_b": {"fell": b["fell"], "survived": [d["survived"] for d in b["disturbances"]],
                           "recovery_s": [d["recovery_s"] for d in b["disturbances"]]},
                "stop_2mps": st, "lateral_0p3": la, "turn_1p5": tu, "push45_8dir_survived": pushes}
            print(name, seed, json.dumps(rows[name][seed]), flush=True)
    with open(os.path.join(args.out, "robustness.json"), "w") as f:
        json.dump(rows, f, indent=1)
    table = ("| plant | seed | case A | case B pushes (recovery s) | stop from 2 m/s: speed 2 s / 4.5 s after | "
             "lateral 0.3 m/s: mean 10-12 s | 0.8 rad/s turn at 1.5 m/s: speed along the heading 10-12 s | "
             "45 N s pushes at 1 m/s survived (of 8) |\n|---|---|---|---|---|---|---|---|\n")
    for name, per_seed in rows.items():
        for seed, r in per_seed.items():
            a = r["case_a"]
            ca = f"fell at {a['fall_time_s']:.2f} s" if a["fell"] else f"no fall, {a['vx_last2s']:.3f} m/s, roll {a['roll_max']:.3f}"
            b = r["case_b"]
            cb = ("fell, " if b["fell"] else "") + " / ".join(
                (f"{rec:.2f}" if rec is not None else "yes") if ok else "no" for ok, rec in zip(b["survived"], b["recovery_s"]))
            st = r["stop_2mps"]
            stt = "fell" if st["fell"] else f"{st['speed_2s_after_mps']:.3f} / {st['speed_4.5s_after_mps']:.3f} m/s"
            la = r["lateral_0p3"]
            lat = "fell" if la["fell"] else f"{la['mean_mps']:.3f} m/s"
            tu = r["turn_1p5"]
            turn = f"fell at {tu['fall_time_s']:.2f} s" if tu["fell"] else f"{tu['mean_mps']:.3f} m/s"
            table += f"| {name} | {seed} | {ca} | {cb} | {stt} | {lat} | {turn} | {sum(r['push45_8dir_survived'])} |\n"
    with open(os.path.join(args.out, "robustness.md"), "w") as f:
        f.write(table)
    print(table)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["envelope", "agility", "robustness"])
    ap.add_argument("--out", required=True)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--controller", help="controller settings YAML (default: the compiled defaults)")
    ap.add_argument("--robot", help="robot YAML (default: config/robot/strider.yaml)")
    ap.add_argument("--seeds", default="101")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--speed", type=float, default=1.0)
    ap.add_argument("--durations", default="0.5,0.1")
    ap.add_argument("--phases", default="0,0.107,0.214,0.321")
    ap.add_argument("--plot-only", action="store_true", help="envelope: redraw DIR/envelope.json's table and plot")
    args = ap.parse_args()
    if args.what == "envelope":
        pyplot()  # re-exec now, if it must, not after the runs
        if args.plot_only:
            result = json.load(open(os.path.join(args.out, "envelope.json")))
            print(envelope_table(result))
            polar_plot(result, os.path.join(args.out, "envelope_polar.png"))
            return 0
    runner = Runner(args)
    return {"envelope": envelope, "agility": agility, "robustness": robustness}[args.what](args, runner)


if __name__ == "__main__":
    sys.exit(main())
