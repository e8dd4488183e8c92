# Stepping in place at zero commanded velocity.
name: stand
duration_s: 6.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0, vy: 0.0, wz: 0.0}
