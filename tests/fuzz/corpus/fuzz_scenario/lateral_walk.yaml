# Sideways walking to the left at 0.3 m/s.
name: lateral_walk
duration_s: 8.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vy: 0.0}
  - {t: 2.0, vy: 0.3, shape: quintic}
  - {t: 8.0, vy: 0.3}
