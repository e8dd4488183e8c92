# Shorter case A for the test suite: ramp 0 -> 1.5 m/s over 9 s (same slope
# profile family as case A), hold to 12 s.
name: paper_case_a_short
duration_s: 12.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 9.0, vx: 1.5, shape: quintic}
  - {t: 12.0, vx: 1.5}
plant:
  actuator: hydraulic
