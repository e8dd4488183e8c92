# Paper section 6, case A: high-velocity forward walking. Forward speed ramps
# from 0 to 2.5 m/s over 15 s along a polynomial (quintic), then holds to 20 s.
name: paper_case_a
duration_s: 20.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0,  vx: 0.0, vy: 0.0, wz: 0.0}
  - {t: 15.0, vx: 2.5, shape: quintic}
  - {t: 20.0, vx: 2.5}
plant:
  actuator: hydraulic
