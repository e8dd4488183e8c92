#include "daemon/supervisor/fault.h"

namespace strider::daemon {

const char* to_string(FaultCode c) {
  switch (c) {
    case FaultCode::kNone: return "none";
    case FaultCode::kBootTimeout: return "boot_timeout";
    case FaultCode::kNodeSilent: return "node_silent";
    case FaultCode::kNodeHeartbeatLost: return "node_heartbeat_lost";
    case FaultCode::kNodeEmcy: return "node_emcy";
    case FaultCode::kImuStale: return "imu_stale";
    case FaultCode::kEstimatorImplausible: return "estimator_implausible";
    case FaultCode::kJointLimit: return "joint_limit";
    case FaultCode::kMpcFailed: return "mpc_failed";
    case FaultCode::kThocFailed: return "thoc_failed";
    case FaultCode::kCommandRejected: return "command_rejected";
    case FaultCode::kDeadman: return "deadman";
    case FaultCode::kTxQueueFull: return "tx_queue_full";
    case FaultCode::kBusOff: return "bus_off";
    case FaultCode::kOperatorDamp: return "operator_damp";
    case FaultCode::kOperatorEstop: return "operator_estop";
    case FaultCode::kStateChange: return "state";
    case FaultCode::kSensorStuck: return "sensor_stuck";
    case FaultCode::kPressureImplausible: return "pressure_implausible";
    case FaultCode::kCommandNotFinite: return "command_not_finite";
    case FaultCode::kStandRefused: return "stand_refused";
    case FaultCode::kNodeRebooted: return "node_rebooted";
  }
  return "unknown";
}

}  // namespace strider::daemon
