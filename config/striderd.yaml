# striderd configuration (daemon/config/daemon_config.h). Every key is required; unknown keys,
# wrong types and out-of-range values are errors naming this file and the key. Relative paths
# are resolved against this file's directory. `striderd --check` prints the effective values.

robot: robot/strider.yaml          # robot parameters; names the URDF (docs/robot.md)
controller: controller/default.yaml  # controller settings overrides; "" = compiled defaults
can_map: can/can_map.yaml          # node ids and bus assignment (docs/can-protocol.md)
bus: virtual:strider               # base bus URI: virtual:NAME[?options] (one virtual bus per CAN-map bus) or socketcan
clock: realtime                    # realtime (CLOCK_MONOTONIC, absolute sleeps) | lockstep (time advanced by the plant's replies)

# Rate groups (ARCHITECTURE.md): servo 1 kHz, THOC 500 Hz, MPC 100 Hz (the paper's 10 ms MPC
# step, section 6; controller settings' mpc.dt_s = servo period * MPC divider). Priorities are
# SCHED_FIFO, rate-monotonic (a faster thread preempts a slower one), all above the kernel's
# threaded interrupt handlers (50 on PREEMPT_RT) and below 99 (kernel watchdog / migration).
# Where SCHED_FIFO is not permitted the daemon runs them at normal priority and warns.
# cpu: the CPU to pin to, -1 = no affinity.
threads:
  servo:
    period_s: 0.001     # s, 1 kHz: CAN feedback -> estimation -> hydraulic servo -> valve commands
    priority: 90
    cpu: -1
  thoc:
    divider: 2          # servo ticks per THOC update: 500 Hz
    priority: 80
    cpu: -1
  mpc:
    divider: 10         # servo ticks per MPC update: 100 Hz; a multiple of threads.thoc.divider
    priority: 70
    cpu: -1
  telemetry:
    period_s: 0.01      # s, 100 Hz DDS publishing and command intake
    priority: 0         # normal scheduling: DDS is not on the real-time path
    cpu: -1

realtime:
  lock_memory: true              # mlockall(MCL_CURRENT | MCL_FUTURE): no page faults in the ticks
  stack_prefault_bytes: 262144   # bytes (256 KiB) of stack touched per real-time thread at start; <= 8 MiB (default stack)

can:
  # s, realtime wait for every TPDO1 after SYNC. The worst-case leg-bus schedule is 548 us per
  # 1 ms, 105 us of it the leg command (docs/can-protocol.md), so SYNC and the feedback take at
  # most ~0.45 ms of bus time (SYNC 65 us + 5 x 72 us TPDOs); 0.8 ms leaves 0.35 ms for the
  # nodes' and the stack's latency (the userspace virtual bus adds ~30 us per frame hop) and
  # 0.2 ms to compute (~60 us measured) and queue the 105 us leg command before the next SYNC.
  # Must be < threads.servo.period_s.
  feedback_timeout_s: 0.0008
  lockstep_reply_timeout_s: 2.0  # s, wall clock: lockstep wait for the plant's replies to one SYNC
  heartbeat_period_s: 0.02       # s, controller heartbeat 0x701 at 50 Hz; nodes go fail-safe after 50 ms without it
  node_heartbeat_timeout_s: 0.05 # s, a node is lost after 2.5 of its 20 ms heartbeat periods (docs/can-protocol.md)
  boot_timeout_s: 5.0            # s, wait at start for every node's boot-up / first heartbeat

safety:
  node_silent_periods: 3         # servo periods without a node's TPDO1 before a node fault (docs/can-protocol.md)
  imu_max_age_s: 0.005           # s, 2.5 periods of the IMU's slowest channel (orientation, 500 Hz, config/robot/strider.yaml)
  max_abs_roll_pitch_rad: 0.8    # rad (46 deg) base roll or pitch beyond which the robot is falling: a fault
  joint_limit_margin_rad: 0.05   # rad past a URDF joint limit before a fault
  mpc_fail_ticks: 5              # consecutive failed MPC solves tolerated (50 ms on the last good plan)
  thoc_fail_ticks: 10            # consecutive failed THOC solves tolerated (20 ms)
  pressure_margin_Pa: 2.0e6      # Pa, chamber pressure above supply (robot YAML) or below return by more: a fault
  stuck_false_alarm_h: 1000.0    # h between false stuck-pressure alarms: sizes the repeat count (6 samples
                                 # with the robot YAML's 20 kPa noise on 6.1 kPa steps; docs/safety.md)
  stand_up_s: 0.05               # s, double support after the controller starts (estimator settling), then
                                 # stepping in place: the controller's walk_start_s (docs/controller.md)
  stand_clear_s: 0.2             # s, every damping fault clear this long before an operator stand leaves damp
                                 # (a joint resting on its stop flickers across the limit margin; docs/safety.md)

command:
  # Accepted operator range; the paper's cases walk at 1 m/s (tools/scenario allows up to 4 / 2 / 3).
  max_vx_mps: 3.0                # m/s forward
  max_vy_mps: 0.6                # m/s lateral
  max_wz_radps: 1.0              # rad/s yaw rate
  deadman_s: 0.5                 # s, an operator command (DDS strider/command) older than this no longer counts

dds:
  enabled: true
  domain_id: 0                   # 0..230 (DDSI ports 7400 + 250 * id)
  config: dds/loopback.xml       # Cyclone DDS XML (loopback only); "" = Cyclone's default
  state_decimation: 2            # servo ticks per strider/state sample: 500 Hz (docs/telemetry.md)

log:
  dir: ""                        # event log / CSV directory, created when missing; "" = no log files
