#include "tools/scenario/can_round_trip.h"

#include "drivers/protocol/codecs.h"
#include "drivers/protocol/frame_table.h"

namespace strider::scenario {
namespace {

using protocol::CodecError;

// Node and group ids only select COB-IDs; the values' encoding does not depend on them.
constexpr std::uint8_t kNodeId = 1;
constexpr std::uint8_t kGroupId = 1;
constexpr int kJointsPerLeg = protocol::kValvesPerLeg;

// The node sends a saturated value (kOutOfRange) but not a NaN (kNotFinite).
bool sent(CodecError e) { return e == CodecError::kOk || e == CodecError::kOutOfRange; }

template <class Msg>
bool round_trip(const Msg& in, std::uint8_t id, Msg& out) {
  can::CanFrame f;
  return sent(protocol::encode(in, id, f)) && protocol::decode(f, id, out) == CodecError::kOk;
}

}  // namespace

void sensors_through_can(const plant::SensorReadings& r, controller::SensorFrame& s) {
  s.t_s = r.t_s;
  for (int j = 0; j < controller::kNumJoints; ++j) {
    const protocol::ValveFeedback m{r.q_rad[j], r.qd_rad_s[j], r.p_A_Pa[j], r.p_B_Pa[j], 0.0, 0, 1};
    protocol::ValveFeedback d;
    if (!round_trip(m, kNodeId, d)) continue;
    s.q_rad[j] = d.pos_rad;
    s.qd_rad_s[j] = d.vel_radps;
    s.p_A_Pa[j] = d.p_A_Pa;
    s.p_B_Pa[j] = d.p_B_Pa;
  }
  for (int f = 0; f < controller::kNumFeet; ++f) {
    const protocol::FootFeedback m{r.ankle_q_rad[f], r.ankle_qd_rad_s[f], 0.0, 0, 1};
    protocol::FootFeedback d;
    if (!round_trip(m, kNodeId, d)) continue;
    s.ankle_q_rad[f] = d.pos_rad;
    s.ankle_qd_rad_s[f] = d.vel_radps;
  }
  protocol::ImuFeedback m;
  m.q_WI_wxyz = {r.quat_WB.w(), r.quat_WB.x(), r.quat_WB.y(), r.quat_WB.z()};
  for (int k = 0; k < 3; ++k) {
    m.w_WI_I_radps[k] = r.gyro_B_radps[k];
    m.a_I_mps2[k] = r.f_B_mps2[k];
  }
  protocol::ImuFeedback d;
  if (!round_trip(m, kNodeId, d)) return;
  s.imu.quat_WB = Eigen::Quaterniond(d.q_WI_wxyz[0], d.q_WI_wxyz[1], d.q_WI_wxyz[2], d.q_WI_wxyz[3]).normalized();
  s.imu.gyro_B_radps = Eigen::Vector3d(d.w_WI_I_radps[0], d.w_WI_I_radps[1], d.w_WI_I_radps[2]);
  s.imu.f_B_mps2 = Eigen::Vector3d(d.a_I_mps2[0], d.a_I_mps2[1], d.a_I_mps2[2]);
}

void command_through_can(const controller::ActuatorCommand& a, plant::ActuatorCommands& c) {
  for (int leg = 0; leg < controller::kNumFeet; ++leg) {
    protocol::LegCommand m;
    for (int k = 0; k < kJointsPerLeg; ++k) {
      m.valve[k].spool_setpoint = a.spool[kJointsPerLeg * leg + k];
      m.valve[k].tau_des_Nm = a.tau_des_Nm[kJointsPerLeg * leg + k];
    }
    m.foot.tau_cmd_Nm = a.ankle_tau_Nm[leg];
    protocol::LegCommand d;
    if (!round_trip(m, kGroupId, d)) continue;
    for (int k = 0; k < kJointsPerLeg; ++k) {
      c.spool[kJointsPerLeg * leg + k] = d.valve[k].spool_setpoint;
      c.tau_des_Nm[kJointsPerLeg * leg + k] = d.valve[k].tau_des_Nm;
    }
    c.ankle_tau_Nm[leg] = d.foot.tau_cmd_Nm;
  }
}

}  // namespace strider::scenario
