# Paper section 6, case B: walking at 1 m/s under base impulses of
# 30 N s (+x), 57.5 N s (+y) and 75 N s (-z), world frame, at the base CoM.
name: paper_case_b
duration_s: 12.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 2.5, vx: 1.0, shape: quintic}
  - {t: 12.0, vx: 1.0}
disturbances:
  - {t0: 3.5, t1: 4.0, force_N: [60, 0, 0]}
  - {t0: 6.5, t1: 7.0, force_N: [0, 115, 0]}
  - {t0: 8.5, t1: 9.0, force_N: [0, 0, -150]}
plant:
  actuator: hydraulic
