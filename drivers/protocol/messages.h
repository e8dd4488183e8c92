#pragma once
// Plain decoded frame contents in SI units, one struct per frame kind of
// frame_table.h. Fixed size, no heap: safe to fill in a real-time thread.
#include <array>
#include <cstdint>

namespace strider::protocol {

/// CiA 301 NMT command specifiers (frame 0x000 byte 0).
enum class NmtCommandCode : uint8_t {
  kStart = 0x01, kStop = 0x02, kEnterPreOperational = 0x80, kResetNode = 0x81, kResetCommunication = 0x82
};

/// CiA 301 NMT states as carried by the heartbeat (0x700 + node byte 0).
enum class NmtState : uint8_t { kBootUp = 0x00, kStopped = 0x04, kOperational = 0x05, kPreOperational = 0x7F };

/// SYNC (0x080): cycle counter 1..240, one per 1 ms servo period.
struct SyncMsg {
  uint8_t counter = 1;
};

/// NMT (0x000): command for node_id (0 = all nodes).
struct NmtMsg {
  NmtCommandCode command = NmtCommandCode::kStart;
  uint8_t node_id = 0;
};

/// Heartbeat (0x700 + node): producer's NMT state.
struct HeartbeatMsg {
  NmtState state = NmtState::kBootUp;
};

/// EMCY (0x080 + node): CiA 301 error code and register, strider fault code.
struct EmcyMsg {
  uint16_t error_code = 0;     ///< e.g. 0x8130 heartbeat lost, 0x7300 sensor, 0x0000 error reset
  uint8_t error_register = 0;  ///< CiA 301 object 0x1001 bits
  uint8_t fault_code = 0;      ///< strider fault code (docs/can-protocol.md)
};

/// One valve node's slot of the leg command.
struct ValveSlotCommand {
  double spool_setpoint = 0.0;  ///< spool set-point, fraction of rated opening [-1, 1]
  double tau_des_Nm = 0.0;      ///< desired joint torque [-650, 650] Nm (ideal actuator mode; logged)
  uint16_t control_word = 0;    ///< CiA 408 device control word (cia408.h)
};

/// Foot-pitch motor's slot of the leg command.
struct FootSlotCommand {
  double tau_cmd_Nm = 0.0;    ///< motor torque command [-30, 30] Nm
  uint16_t control_word = 0;  ///< CiA 408-style control word (cia408.h)
};

/// Leg command (0x200 + leg group id), multicast RPDO1 to the leg's 4 valve nodes and foot motor.
struct LegCommand {
  std::array<ValveSlotCommand, 4> valve{};  ///< slots hip_yaw, hip_roll, hip_pitch, knee
  FootSlotCommand foot{};
  uint8_t counter = 1;  ///< counter of the SYNC whose feedback this command answers (1..240)
};

/// Valve node TPDO1 (0x180 + node): joint encoder, chamber pressures, valve status.
struct ValveFeedback {
  double pos_rad = 0.0;       ///< joint angle [-pi, pi] rad
  double vel_radps = 0.0;     ///< joint velocity [-30, 30] rad/s
  double p_A_Pa = 0.0;        ///< chamber A gauge pressure [-0.1, 32] MPa, in Pa
  double p_B_Pa = 0.0;        ///< chamber B gauge pressure, in Pa
  double spool_actual = 0.0;  ///< measured spool position, fraction [-1, 1]
  uint16_t status_word = 0;   ///< CiA 408 device status word (cia408.h)
  uint8_t counter = 1;        ///< counter of the SYNC that sampled this data
};

/// Foot-pitch motor TPDO1 (0x180 + node): ankle angle, velocity, motor torque.
struct FootFeedback {
  double pos_rad = 0.0;    ///< ankle pitch angle [-pi, pi] rad
  double vel_radps = 0.0;  ///< ankle velocity [-30, 30] rad/s
  double tau_Nm = 0.0;     ///< measured motor torque [-30, 30] Nm
  uint16_t status_word = 0;
  uint8_t counter = 1;
};

/// IMU TPDO1 (0x180 + node): orientation of IMU frame I in world W, body rate, specific force.
struct ImuFeedback {
  std::array<double, 4> q_WI_wxyz{1.0, 0.0, 0.0, 0.0};  ///< unit quaternion (w, x, y, z)
  std::array<double, 3> w_WI_I_radps{};                 ///< angular rate of I in W, expressed in I, [-32, 32] rad/s
  std::array<double, 3> a_I_mps2{};                     ///< specific force in I (reads +9.81 up at rest), [-160, 160] m/s^2
  uint16_t status_word = 0;
  uint8_t counter = 1;
};

}  // namespace strider::protocol
