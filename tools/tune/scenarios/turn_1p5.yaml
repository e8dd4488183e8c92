# Turning at 0.8 rad/s while walking at 1.5 m/s (issue 16).
name: turn_1p5
duration_s: 12.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0,  vx: 0.0}
  - {t: 4.0,  vx: 1.5, shape: quintic}
  - {t: 6.0,  vx: 1.5}
  - {t: 7.0,  vx: 1.5, wz: 0.8, shape: quintic}
  - {t: 12.0, vx: 1.5, wz: 0.8}
plant:
  actuator: hydraulic
