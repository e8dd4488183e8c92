# Walk forward at 0.5 m/s while turning at 0.3 rad/s.
name: turning
duration_s: 10.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0, wz: 0.0}
  - {t: 2.0, vx: 0.5, wz: 0.3, shape: quintic}
  - {t: 10.0, vx: 0.5, wz: 0.3}
