# Forward walking: quintic ramp from rest to 1 m/s over 4 s, then hold to 8 s
# (the hydraulic robot's regression walk, tests/tools/scenario/test_closed_loop.cc).
name: walk_1mps
duration_s: 8.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 4.0, vx: 1.0, shape: quintic}
  - {t: 8.0, vx: 1.0}
