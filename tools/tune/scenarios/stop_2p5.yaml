# The stop from 2.5 m/s (issue 16): ramp to 2.5 m/s by 8 s, hold, stop over 1.5 s from 10 s, stand
# to 15 s. Scored as a "stop" by tools/tune/search_gains.py (speed over the last 2 s).
name: stop_2p5
duration_s: 15.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0,  vx: 0.0}
  - {t: 8.0,  vx: 2.5, shape: quintic}
  - {t: 10.0, vx: 2.5}
  - {t: 11.5, vx: 0.0, shape: quintic}
  - {t: 15.0, vx: 0.0}
plant:
  actuator: hydraulic
