# Downward 0.1 s pushes of 112 N s at 1 m/s (issue 16's -z figure) at three training times, spread
# over the gait's phases and none at the envelope's held-out push times (5.0 s + 0-0.321 s).
name: push_down_1mps
duration_s: 11.5
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0,  vx: 0.0}
  - {t: 2.5,  vx: 1.0, shape: quintic}
  - {t: 11.5, vx: 1.0}
disturbances:
  - {t0: 4.05, t1: 4.15, force_N: [0.0, 0.0, -1120.0]}
  - {t0: 6.66, t1: 6.76, force_N: [0.0, 0.0, -1120.0]}
  - {t0: 9.27, t1: 9.37, force_N: [0.0, 0.0, -1120.0]}
plant:
  actuator: hydraulic
