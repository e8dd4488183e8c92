#pragma once
// Fault events of striderd: raised and cleared by the servo thread's supervisor (and by the
// command intake), carried to the telemetry thread through a lock-free ring, written to the
// daemon log and (with the telemetry issue) to DDS strider/faults. Fixed size: real-time safe.
#include <cstdint>

namespace strider::daemon {

/// What went wrong. Stable numbers (they are logged and published).
enum class FaultCode : std::uint16_t {
  kNone = 0,
  kBootTimeout = 1,          ///< not every node booted within can.boot_timeout_s
  kNodeSilent = 2,           ///< a node missed safety.node_silent_periods TPDOs in a row
  kNodeHeartbeatLost = 3,    ///< no heartbeat from a node for can.node_heartbeat_timeout_s
  kNodeEmcy = 4,             ///< a node sent an EMCY with an error code (not 0x0000)
  kImuStale = 5,             ///< IMU sample older than safety.imu_max_age_s
  kEstimatorImplausible = 6, ///< |roll| or |pitch| past safety.max_abs_roll_pitch_rad, or NaN
  kJointLimit = 7,           ///< a joint past its URDF limit by safety.joint_limit_margin_rad
  kMpcFailed = 8,            ///< MPC failed safety.mpc_fail_ticks solves in a row
  kThocFailed = 9,           ///< THOC failed safety.thoc_fail_ticks solves in a row
  kCommandRejected = 10,     ///< an operator command out of range or malformed (intake)
  kDeadman = 11,             ///< no fresh operator command for command.deadman_s while walking
  kTxQueueFull = 12,         ///< CAN transmit queue full (ENOBUFS / EAGAIN)
  kBusOff = 13,              ///< a CAN bus went bus-off
  kOperatorDamp = 14,        ///< the operator asked for damping
  kOperatorEstop = 15,       ///< the operator's emergency stop
  kStateChange = 17,         ///< not a fault: the supervisor changed state (text "walk -> damp")
  kSensorStuck = 18,         ///< a joint's chamber pressures bit-identical for N fresh samples (sensor_plausibility.h)
  kPressureImplausible = 19, ///< a chamber pressure beyond [return, supply] by safety.pressure_margin_Pa
  kCommandNotFinite = 20,    ///< the controller computed a NaN / inf set-point (RobotBus sent 0 instead)
  kNodeRebooted = 21,        ///< a node booted while running (power glitch, plant restart): damp, NMT start sent again
  kStandRefused = 22,        ///< not a fault: an operator stand refused in damp (a fault not clear long enough, base not upright)
};
const char* to_string(FaultCode c);

struct FaultEvent {
  double t_s = 0.0;              ///< daemon time (servo ticks x period)
  FaultCode code = FaultCode::kNone;
  bool active = true;            ///< raised (true) or cleared (false)
  std::int16_t source = -1;      ///< node index (CAN map), joint index, or -1
  char text[128] = {};           ///< human-readable cause, NUL-terminated
};

}  // namespace strider::daemon
