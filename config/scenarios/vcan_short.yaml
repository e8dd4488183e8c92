# The vcan loopback run (tests/vcan, docs/vcan.md): stepping in place for 1 s, a quintic ramp
# to 1 m/s by 2 s, walking at 1 m/s to 3 s. Short because it runs under qemu TCG (no KVM on
# the build machines), where one simulated second of lockstep HIL takes about 50 s of wall
# time on a loaded host (docs/vcan.md).
name: vcan_short
duration_s: 3.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.0}
  - {t: 2.0, vx: 1.0, shape: quintic}
  - {t: 3.0, vx: 1.0}
