#!/usr/bin/env python3
"""Plots one strider-scenario run like the paper's figures 5-8.

Usage: python3 tools/plot/plot_run.py DIR [--height-ref M] [--detail T0 T1]

Reads DIR/log.csv (columns from tools/scenario/sil_run.cc, write_log_csv) and
DIR/report.json (metrics from the plant's ground truth) and writes into DIR:
  contact_force.png  fz per foot: true (plant), MPC, MPC+THOC; yaw moments (fig. 5)
  euler.png          roll, pitch, yaw: true and estimated (fig. 6)
  position.png       base x, y, z (z against the reference height) (fig. 7)
  velocity.png       forward / lateral velocity: commanded, true, estimated (fig. 8)
  summary.png        one page overview with the key metrics in a text box
Each of the first four also has a detail row over a 1 s window (the paper
shows 15-16 s; here 15-16 s when the run reached 16 s, else its last second).
Exits 0 on success, 1 with a message naming the file on a missing or bad input.
"""

import csv
import json
import math
import os
import sys

from agg_matplotlib import pyplot

plt = pyplot("plot_run.py", "python3-matplotlib and python3-numpy")
import numpy as np  # noqa: E402 (after the interpreter check above)


class InputError(Exception):
    """A missing or malformed input file; the message names the file."""


# Columns this script reads from log.csv (a subset of write_log_csv's header).
REQUIRED_COLUMNS = [
    "t_s", "vx_cmd_mps", "vy_cmd_mps", "x_m", "y_m", "z_m",
    "roll_rad", "pitch_rad", "yaw_rad", "vx_mps", "vy_mps",
    "vx_est_mps", "vy_est_mps", "z_est_m", "roll_est_rad", "pitch_est_rad", "yaw_est_rad",
    "fz_true_l_N", "fz_true_r_N",
    "mpc_tz_l", "mpc_fz_l", "mpc_tz_r", "mpc_fz_r",
    "tot_tz_l", "tot_fz_l", "tot_tz_r", "tot_fz_r",
]


def load_log(path):
    """log.csv -> dict column name -> numpy array (float). Raises InputError."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: file not found (expected the log.csv written by strider-scenario)")
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise InputError(f"{path}: empty file (expected a CSV header line)") from None
        header = [h.strip() for h in header]
        missing = [c for c in REQUIRED_COLUMNS if c not in header]
        if missing:
            raise InputError(f"{path}: missing column(s) {', '.join(missing)} in the header")
        rows = []
        for lineno, row in enumerate(reader, start=2):
            if not row:
                continue
            if len(row) != len(header):
                raise InputError(f"{path}: line {lineno}: {len(row)} fields, expected {len(header)} as in the header")
            try:
                rows.append([float(v) for v in row])
            except ValueError:
                bad = next(i for i, v in enumerate(row) if not _is_float(v))
                raise InputError(f"{path}: line {lineno}: column {header[bad]}: "
                                 f"'{row[bad]}' is not a number") from None
    if len(rows) < 2:
        raise InputError(f"{path}: {len(rows)} data row(s), expected at least 2 to plot a time series")
    data = np.array(rows)
    log = {name: data[:, i] for i, name in enumerate(header)}
    if not np.all(np.isfinite(log["t_s"])) or np.any(np.diff(log["t_s"]) <= 0):
        raise InputError(f"{path}: column t_s is not finite and strictly increasing")
    return log


def _is_float(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


def load_report(path):
    """report.json -> dict. Raises InputError on a missing file, bad JSON or missing keys."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: file not found (expected the report.json written by strider-scenario)")
    try:
        with open(path) as f:
            report = json.load(f)
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(report, dict):
        raise InputError(f"{path}: expected a JSON object at the top level")
    for key in ("scenario", "duration_s", "fell"):
        if key not in report:
            raise InputError(f"{path}: missing key '{key}'")
    return report


def heading_frame(vx_W, vy_W, yaw):
    """World-frame planar velocity -> heading frame (the command's frame): Rz(-yaw) v_W."""
    c, s = np.cos(yaw), np.sin(yaw)
    return c * vx_W + s * vy_W, -s * vx_W + c * vy_W


def detail_window(t):
    """The 1 s window of the detail row: 15-16 s as in the paper if reached, else the last second."""
    if t[-1] >= 16.0:
        return 15.0, 16.0
    return max(t[0], t[-1] - 1.0), t[-1]


def fmt(value, unit="", digits=3):
    """Formats a report value (number, bool or None) for the summary box."""
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        if isinstance(value, float) and not math.isfinite(value):
            return "n/a"
        return f"{value:.{digits}f}{unit}"
    return str(value)


def summary_text(report, height_ref):
    """Key metrics of report.json as lines for a text box."""
    r = report
    timing = r.get("timing", {}) if isinstance(r.get("timing"), dict) else {}

    def pct(name):
        t = timing.get(name) or {}
        return f"p50 {fmt(t.get('p50'), '', 0)} / p99 {fmt(t.get('p99'), '', 0)} / max {fmt(t.get('max'), '', 0)} us"

    fell = r.get("fell")
    lines = [
        f"scenario {r.get('scenario')}  ({r.get('mode', '?')}, {r.get('clock', '?')})",
        f"controller {r.get('controller', '?')}, actuator {r.get('actuator', '?')}, estimator {r.get('estimator', '?')}",
        f"simulated {fmt(r.get('duration_s'), ' s', 2)}, wall {fmt(r.get('wall_s'), ' s', 1)}",
        "FELL at " + fmt(r.get("fall_time_s"), " s", 2) if fell else "no fall",
        f"vx cmd final {fmt(r.get('vx_cmd_final_mps'), ' m/s', 2)}, mean last 2 s {fmt(r.get('vx_mean_last2s_mps'), ' m/s', 2)}",
        f"vx rms error {fmt(r.get('vx_rms_error_mps'), ' m/s')}, max tracked {fmt(r.get('max_tracked_speed_mps'), ' m/s', 2)}",
        f"height mean {fmt(r.get('height_mean_m'))} m [{fmt(r.get('height_min_m'))}, {fmt(r.get('height_max_m'))}]"
        f" (ref {height_ref:.2f})",
        f"|roll| max {fmt(r.get('roll_abs_max_rad'))}, |pitch| max {fmt(r.get('pitch_abs_max_rad'))},"
        f" |yaw| max {fmt(r.get('yaw_abs_max_rad'))} rad",
        f"lateral drift {fmt(r.get('lateral_drift_m'), ' m')}",
    ]
    for d in r.get("disturbances") or []:
        lines.append(f"push {d.get('force_N')} N over [{fmt(d.get('t0'), '', 1)}, {fmt(d.get('t1'), '', 1)}] s: "
                     f"{'survived' if d.get('survived') else 'NOT survived'}, recovery {fmt(d.get('recovery_s'), ' s', 2)}")
    lines.append("MPC solve " + pct("mpc_solve_us"))
    lines.append("THOC solve " + pct("thoc_solve_us"))
    return lines


def _shade_window(ax, window):
    ax.axvspan(window[0], window[1], color="0.9", zorder=0)


def plot_series(axes_full, axes_detail, t, window, series, ylabel):
    """Draws series [(y, label, style)] on a full-run axis and its detail-window axis."""
    sel = (t >= window[0]) & (t <= window[1])
    for y, label, style in series:
        axes_full.plot(t, y, style, label=label, lw=1.0)
        axes_detail.plot(t[sel], y[sel], style, label=label, lw=1.2)
    _shade_window(axes_full, window)
    for ax in (axes_full, axes_detail):
        ax.set_ylabel(ylabel)
        ax.grid(True, lw=0.3)
    axes_full.legend(fontsize=7, loc="best")


def figure_with_detail(rows, title, window):
    """A figure with `rows` rows of [full run | detail window] axes."""
    fig, axes = plt.subplots(rows, 2, figsize=(12, 2.6 * rows + 0.6), squeeze=False,
                             gridspec_kw={"width_ratios": [2.2, 1]})
    fig.suptitle(title)
    axes[-1][0].set_xlabel("t [s]")
    axes[-1][1].set_xlabel(f"t [s] (detail {window[0]:.1f}-{window[1]:.1f} s)")
    return fig, axes


def plot_contact_force(log, window, out):
    t = log["t_s"]
    fig, axes = figure_with_detail(3, "Contact force and moment along z (cf. paper fig. 5)", window)
    for row, side, name in ((0, "l", "left"), (1, "r", "right")):
        plot_series(axes[row][0], axes[row][1], t, window, [
            (log[f"fz_true_{side}_N"], "true (plant)", "k-"),
            (log[f"mpc_fz_{side}"], "MPC", "b--"),
            (log[f"tot_fz_{side}"], "MPC+THOC", "r-"),
        ], f"f_z {name} [N]")
    plot_series(axes[2][0], axes[2][1], t, window, [
        (log["mpc_tz_l"], "MPC left", "b--"), (log["tot_tz_l"], "MPC+THOC left", "r-"),
        (log["mpc_tz_r"], "MPC right", "c--"), (log["tot_tz_r"], "MPC+THOC right", "m-"),
    ], "tau_z [N m]")
    _save(fig, out)


def plot_euler(log, window, out):
    t = log["t_s"]
    fig, axes = figure_with_detail(3, "Base Euler angles, ZYX (cf. paper fig. 6)", window)
    for row, name in enumerate(("roll", "pitch", "yaw")):
        plot_series(axes[row][0], axes[row][1], t, window, [
            (np.zeros_like(t), "desired", "g:"),
            (log[f"{name}_rad"], "true", "k-"),
            (log[f"{name}_est_rad"], "estimated", "r--"),
        ], f"{name} [rad]")
    _save(fig, out)


def plot_position(log, window, height_ref, out):
    t = log["t_s"]
    fig, axes = figure_with_detail(3, "Base position in world (cf. paper fig. 7)", window)
    plot_series(axes[0][0], axes[0][1], t, window, [(log["x_m"], "true x", "k-")], "x [m]")
    plot_series(axes[1][0], axes[1][1], t, window, [(log["y_m"], "true y", "k-")], "y [m]")
    plot_series(axes[2][0], axes[2][1], t, window, [
        (np.full_like(t, height_ref), f"reference {height_ref:.2f} m", "g:"),
        (log["z_m"], "true z", "k-"),
        (log["z_est_m"], "estimated z", "r--"),
    ], "z [m]")
    _save(fig, out)


def plot_velocity(log, window, out):
    t = log["t_s"]
    vx, vy = heading_frame(log["vx_mps"], log["vy_mps"], log["yaw_rad"])
    vx_est, vy_est = heading_frame(log["vx_est_mps"], log["vy_est_mps"], log["yaw_est_rad"])
    fig, axes = figure_with_detail(2, "Base velocity in the heading frame (cf. paper fig. 8)", window)
    plot_series(axes[0][0], axes[0][1], t, window, [
        (log["vx_cmd_mps"], "commanded", "g-"), (vx, "true", "k-"), (vx_est, "estimated", "r--"),
    ], "forward v_x [m/s]")
    plot_series(axes[1][0], axes[1][1], t, window, [
        (log["vy_cmd_mps"], "commanded", "g-"), (vy, "true", "k-"), (vy_est, "estimated", "r--"),
    ], "lateral v_y [m/s]")
    _save(fig, out)


def plot_summary(log, report, height_ref, out):
    t = log["t_s"]
    vx, _ = heading_frame(log["vx_mps"], log["vy_mps"], log["yaw_rad"])
    fig = plt.figure(figsize=(12, 8))
    fig.suptitle(f"strider run: {report.get('scenario')}")
    grid = fig.add_gridspec(3, 2)
    ax = fig.add_subplot(grid[0, 0])
    ax.plot(t, log["vx_cmd_mps"], "g-", lw=1, label="commanded")
    ax.plot(t, vx, "k-", lw=1, label="true")
    ax.set_ylabel("v_x [m/s]")
    ax.legend(fontsize=7)
    ax = fig.add_subplot(grid[1, 0])
    ax.plot(t, log["z_m"], "k-", lw=1, label="true z")
    ax.axhline(height_ref, color="g", ls=":", label=f"reference {height_ref:.2f} m")
    ax.set_ylabel("z [m]")
    ax.legend(fontsize=7)
    ax = fig.add_subplot(grid[2, 0])
    for name, style in (("roll", "b-"), ("pitch", "r-"), ("yaw", "g-")):
        ax.plot(t, log[f"{name}_rad"], style, lw=1, label=name)
    ax.set_ylabel("Euler [rad]")
    ax.set_xlabel("t [s]")
    ax.legend(fontsize=7)
    ax = fig.add_subplot(grid[:2, 1])
    ax.plot(t, log["fz_true_l_N"], "b-", lw=0.8, label="left (true)")
    ax.plot(t, log["fz_true_r_N"], "r-", lw=0.8, label="right (true)")
    ax.set_ylabel("f_z [N]")
    ax.set_xlabel("t [s]")
    ax.legend(fontsize=7)
    ax = fig.add_subplot(grid[2, 1])
    ax.axis("off")
    ax.text(0.0, 1.0, "\n".join(summary_text(report, height_ref)), va="top", ha="left", family="monospace",
            fontsize=7, transform=ax.transAxes,
            bbox={"boxstyle": "round", "facecolor": "#fff4d6" if report.get("fell") else "#e8f4e8"})
    for a in fig.axes:
        if a.axison:
            a.grid(True, lw=0.3)
    _save(fig, out)


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv):
    args = list(argv[1:])
    height_ref = 0.75
    window = None
    try:
        if "--height-ref" in args:
            i = args.index("--height-ref")
            height_ref = float(args[i + 1])
            del args[i:i + 2]
        if "--detail" in args:
            i = args.index("--detail")
            window = (float(args[i + 1]), float(args[i + 2]))
            del args[i:i + 3]
    except (IndexError, ValueError):
        print(__doc__.splitlines()[2], file=sys.stderr)
        return 1
    if len(args) != 1 or args[0].startswith("-"):
        print(__doc__.splitlines()[2], file=sys.stderr)
        return 1
    out_dir = args[0]
    try:
        log = load_log(os.path.join(out_dir, "log.csv"))
        report = load_report(os.path.join(out_dir, "report.json"))
    except InputError as exc:
        print(f"plot_run.py: {exc}", file=sys.stderr)
        return 1
    t = log["t_s"]
    if window is None:
        window = detail_window(t)
    written = []
    for name, fn in (
        ("contact_force.png", lambda p: plot_contact_force(log, window, p)),
        ("euler.png", lambda p: plot_euler(log, window, p)),
        ("position.png", lambda p: plot_position(log, window, height_ref, p)),
        ("velocity.png", lambda p: plot_velocity(log, window, p)),
        ("summary.png", lambda p: plot_summary(log, report, height_ref, p)),
    ):
        path = os.path.join(out_dir, name)
        fn(path)
        written.append(path)
    print("plot_run.py: wrote " + ", ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
