# Walking sideways at 0.5 m/s (issue 16: within 0.05 m/s of the command): a quintic ramp of the
# lateral command to 0.5 m/s over 2.5 s, held to 10 s. Scored as a "heading" run by
# tools/tune/search_gains.py (the speed along and across the base's heading over the last 3 s).
name: lateral_0p5
duration_s: 10.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0, vy: 0.0}
  - {t: 2.5, vx: 0.0, vy: 0.5, shape: quintic}
  - {t: 10.0, vx: 0.0, vy: 0.5}
plant:
  actuator: hydraulic
