#pragma once
// OperatorCommandMsg: one operator command as carried on DDS "strider/command"
// (IDL strider_msgs::OperatorCommand). Plain fixed-size data, no DDS types.
#include <cstdint>

namespace strider::dds {

/// Supervisor mode an operator asks for (IDL strider_msgs::Mode; same order and values).
enum class CommandMode : std::uint8_t { kStand = 0, kWalk = 1, kDamp = 2, kEstop = 3 };

/// One operator command. Velocities in the heading frame (yaw-only rotation of the base).
struct OperatorCommandMsg {
  std::uint32_t seq = 0;     ///< per-sender sequence number
  char sender_id[32] = {};   ///< NUL-terminated, at most 31 chars (set with copy_bounded)
  double vx_mps = 0.0;       ///< forward velocity, heading frame, m/s
  double vy_mps = 0.0;       ///< lateral velocity, heading frame, m/s
  double wz_radps = 0.0;     ///< yaw rate, rad/s
  CommandMode mode = CommandMode::kStand;
  double t_apply_s = -1.0;   ///< daemon time (s) at which it takes effect; < 0: on receipt
  double deadline_s = 0.0;   ///< validity after t_apply (s); 0: the daemon's deadman default
};

}  // namespace strider::dds
