#!/usr/bin/env python3
"""Plots a strider-monitor recording like the paper's figures 5-8.

Usage: python3 tools/plot/plot_recording.py FILE --out DIR
       (normally through `strider-monitor plot FILE --out DIR`)

FILE is what `strider-monitor record` wrote: one JSON object per line, "topic" first
(state, controller, timing, faults; fields as in daemon/telemetry/strider.idl). Writes into DIR:
  velocity.png        vx, vy (heading frame) and wz: commanded and estimated (fig. 8)
  height.png          estimated base height (fig. 7)
  attitude.png        roll, pitch, yaw (fig. 6)
  contact_forces.png  fz per foot: estimated, MPC, MPC + THOC relaxation (fig. 5)
  plot_state.csv      the state numbers plotted, one row per strider/state sample
  plot_controller.csv the controller numbers plotted, one row per strider/controller sample
Exits 0 on success, 1 with a message naming the file and line on bad input.
"""

import csv
import json
import math
import os
import sys

from agg_matplotlib import pyplot

plt = pyplot("plot_recording.py")

STATE_COLUMNS = ["t_s", "tick", "mode", "vx_cmd_mps", "vx_est_mps", "vy_cmd_mps", "vy_est_mps", "wz_cmd_radps",
                 "wz_est_radps", "z_est_m", "roll_est_rad", "pitch_est_rad", "yaw_est_rad", "fz_est_l_N", "fz_est_r_N"]
CONTROLLER_COLUMNS = ["t_s", "tick", "fz_mpc_l_N", "fz_mpc_r_N", "fz_total_l_N", "fz_total_r_N", "mpc_solve_us",
                      "thoc_solve_us"]


def fail(msg):
    sys.exit(f"plot_recording.py: {msg}")


def read_recording(path):
    state, controller = [], []
    try:
        f = open(path, encoding="utf-8")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    with f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                obj = json.loads(line)
                topic = obj["topic"]
            except (ValueError, KeyError, TypeError):
                fail(f"{path}:{n}: expected a JSON object with \"topic\" (strider-monitor record output)")
            try:
                if topic == "state":
                    state.append(state_row(obj))
                elif topic == "controller":
                    controller.append(controller_row(obj))
            except (KeyError, TypeError, IndexError) as e:
                fail(f"{path}:{n}: {topic} sample without field {e}")
    if not state:
        fail(f"{path}: no strider/state samples")
    return state, controller


def state_row(s):
    # Estimated velocity in the heading frame (yaw-only rotation of W), like the command.
    yaw = s["rpy_WB_rad"][2]
    vx_w, vy_w = s["v_WB_W_mps"][0], s["v_WB_W_mps"][1]
    c, sn = math.cos(yaw), math.sin(yaw)
    return [s["t_s"], s["tick"], s["mode"], s["cmd_vx_mps"], c * vx_w + sn * vy_w, s["cmd_vy_mps"],
            -sn * vx_w + c * vy_w, s["cmd_wz_radps"], s["w_WB_B_radps"][2], s["p_WB_m"][2], s["rpy_WB_rad"][0],
            s["rpy_WB_rad"][1], yaw, s["f_c_est_W"][3], s["f_c_est_W"][7]]


def controller_row(c):
    f, d = c["f_mpc_W"], c["delta_f_c_W"]
    return [c["t_s"], c["tick"], f[3], f[7], f[3] + d[3], f[7] + d[7], c["mpc_solve_us"], c["thoc_solve_us"]]


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([repr(v) if isinstance(v, float) else v for v in r])


def col(rows, header, name):
    i = header.index(name)
    return [r[i] for r in rows]


def figure(path, title, panels):
    """panels: list of (ylabel, [(x, y, label, style)])."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.4 * len(panels)), sharex=True, squeeze=False)
    for ax, (ylabel, lines) in zip(axes[:, 0], panels):
        for x, y, label, style in lines:
            ax.plot(x, y, style, label=label, linewidth=1.0)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("daemon time t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) != 4 or argv[2] != "--out":
        fail("usage: plot_recording.py FILE --out DIR")
    path, out = argv[1], argv[3]
    state, controller = read_recording(path)
    os.makedirs(out, exist_ok=True)
    write_csv(os.path.join(out, "plot_state.csv"), STATE_COLUMNS, state)
    write_csv(os.path.join(out, "plot_controller.csv"), CONTROLLER_COLUMNS, controller)

    S = lambda name: col(state, STATE_COLUMNS, name)
    C = lambda name: col(controller, CONTROLLER_COLUMNS, name)
    t = S("t_s")
    figure(os.path.join(out, "velocity.png"), "Velocity tracking (heading frame)", [
        ("vx [m/s]", [(t, S("vx_cmd_mps"), "commanded", "k--"), (t, S("vx_est_mps"), "estimated", "b-")]),
        ("vy [m/s]", [(t, S("vy_cmd_mps"), "commanded", "k--"), (t, S("vy_est_mps"), "estimated", "b-")]),
        ("wz [rad/s]", [(t, S("wz_cmd_radps"), "commanded", "k--"), (t, S("wz_est_radps"), "estimated", "b-")]),
    ])
    figure(os.path.join(out, "height.png"), "Base height", [("z [m]", [(t, S("z_est_m"), "estimated", "b-")])])
    deg = 180.0 / math.pi
    figure(os.path.join(out, "attitude.png"), "Attitude (ZYX Euler angles)", [
        ("roll [deg]", [(t, [v * deg for v in S("roll_est_rad")], "estimated", "b-")]),
        ("pitch [deg]", [(t, [v * deg for v in S("pitch_est_rad")], "estimated", "b-")]),
        ("yaw [deg]", [(t, [v * deg for v in S("yaw_est_rad")], "estimated", "b-")]),
    ])
    tc = C("t_s")
    figure(os.path.join(out, "contact_forces.png"), "Contact forces f_z", [
        ("left f_z [N]", [(t, S("fz_est_l_N"), "estimated", "b-"), (tc, C("fz_mpc_l_N"), "MPC", "r--"),
                          (tc, C("fz_total_l_N"), "MPC + THOC", "g-")]),
        ("right f_z [N]", [(t, S("fz_est_r_N"), "estimated", "b-"), (tc, C("fz_mpc_r_N"), "MPC", "r--"),
                           (tc, C("fz_total_r_N"), "MPC + THOC", "g-")]),
    ])
    print(f"plot_recording.py: {len(state)} state and {len(controller)} controller samples -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
