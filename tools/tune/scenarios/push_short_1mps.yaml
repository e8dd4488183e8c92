# Short (0.1 s) pushes at 1 m/s (issue 16): 45 N s from the back-left at 5.107 s (the envelope's
# phase 0.107 s), then 112 N s down at 8.0 s.
name: push_short_1mps
duration_s: 11.5
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0,  vx: 0.0}
  - {t: 2.5,  vx: 1.0, shape: quintic}
  - {t: 11.5, vx: 1.0}
disturbances:
  - {t0: 5.107, t1: 5.207, force_N: [-318.198, 318.198, 0.0]}
  - {t0: 8.0,   t1: 8.1,   force_N: [0.0, 0.0, -1120.0]}
plant:
  actuator: hydraulic
