# Paper case A (0 -> 2.5 m/s over 15 s, quintic, held to 20 s) on a floor of friction 0.45, issue
# 16's low-friction variation (docs/plant.md "Plant variations"). In search_gains.py's suite
# locomotion_robust: a gait that needs more tangential force than the floor gives (a wobbling
# posture, session 16) falls here while it walks the nominal floor.
name: paper_case_a_friction045
duration_s: 20.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0,  vx: 0.0, vy: 0.0, wz: 0.0}
  - {t: 15.0, vx: 2.5, shape: quintic}
  - {t: 20.0, vx: 2.5}
plant:
  actuator: hydraulic
  friction: 0.45
