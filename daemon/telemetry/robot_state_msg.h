#pragma once
// RobotStateMsg: striderd's state as carried on DDS "strider/state" (IDL strider_msgs::RobotState;
// the field comments there give frames and units). Plain fixed-size data, no DDS types.
#include <cstdint>

namespace strider::dds {

/// Supervisor state (IDL strider_msgs::RobotMode; same order and values as
/// daemon::SupervisorState).
enum class RobotMode : std::uint8_t { kInit = 0, kWaitNodes, kStandUp, kStand, kWalk, kDamp, kEstop };
/// "init", "wait_nodes", "stand_up", "stand", "walk", "damp", "estop".
const char* to_string(RobotMode m);

/// One servo-thread state sample (500 Hz by default). W world (z up), B base; feet [0] left, [1] right.
struct RobotStateMsg {
  std::int64_t tick = 0;               ///< servo tick
  double t_s = 0.0;                    ///< daemon time, s
  std::int64_t t_publish_unix_ns = 0;  ///< CLOCK_REALTIME at publish, ns
  RobotMode mode = RobotMode::kInit;
  std::uint32_t active_faults = 0;     ///< bit (1 << FaultCode) per active fault
  double p_WB_m[3] = {};
  double rpy_WB_rad[3] = {};           ///< ZYX roll, pitch, yaw
  double v_WB_W_mps[3] = {};
  double w_WB_B_radps[3] = {};
  double q_rad[8] = {};                ///< controller joint order
  double qd_radps[8] = {};
  double tau_meas_Nm[8] = {};
  double p_A_Pa[8] = {};
  double p_B_Pa[8] = {};
  bool stance[2] = {};
  double f_c_est_W[8] = {};            ///< [tau_yaw N m, f_x, f_y, f_z N] left, right, W
  double cmd_vx_mps = 0.0;             ///< commanded, heading frame
  double cmd_vy_mps = 0.0;
  double cmd_wz_radps = 0.0;
};

}  // namespace strider::dds
