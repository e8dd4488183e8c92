# Search-only scenario (tools/tune/search_gains.py --suite cases_long): paper case A's ramp
# (0 to 2.5 m/s over 15 s, quintic) held for 10 s instead of 5, so a gait that only just lasts
# to the end of case A's 20 s scores lower than one that keeps walking at 2.5 m/s.
name: paper_case_a_hold
duration_s: 25.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0,  vx: 0.0, vy: 0.0, wz: 0.0}
  - {t: 15.0, vx: 2.5, shape: quintic}
  - {t: 25.0, vx: 2.5}
plant:
  actuator: hydraulic
