#include "drivers/protocol/codecs.h"

#include <cmath>

#include "drivers/protocol/field_codec.h"

namespace strider::protocol {
namespace {

const FrameSpec& spec_of(FrameKind k) { return frame_spec(k); }

// Counter check last: only a frame that is otherwise valid advances the stream.
CodecError check_counter(RollingCounter* counter, double c) {
  return counter == nullptr ? CodecError::kOk : counter->accept(static_cast<uint8_t>(c));
}

uint16_t u16(double v) { return static_cast<uint16_t>(v); }
uint8_t u8(double v) { return static_cast<uint8_t>(v); }

}  // namespace

const char* to_string(CodecError e) {
  switch (e) {
    case CodecError::kOk: return "ok";
    case CodecError::kWrongId: return "wrong_id";
    case CodecError::kWrongNode: return "wrong_node";
    case CodecError::kWrongFormat: return "wrong_format";
    case CodecError::kWrongDlc: return "wrong_dlc";
    case CodecError::kOutOfRange: return "out_of_range";
    case CodecError::kNotFinite: return "not_finite";
    case CodecError::kBadQuaternion: return "bad_quaternion";
    case CodecError::kRepeatedCounter: return "repeated_counter";
    case CodecError::kStaleCounter: return "stale_counter";
    case CodecError::kCount: break;
  }
  return "unknown";
}

// ---- SYNC -----------------------------------------------------------------------
CodecError encode(const SyncMsg& m, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kSync);
  init_frame(s, 0, out);
  const double v[sync_field::kCount] = {static_cast<double>(m.counter)};
  return put_fields(s, v, out);
}
CodecError decode(const can::CanFrame& f, SyncMsg& out, RollingCounter* counter) {
  double v[sync_field::kCount];
  CodecError e = get_fields(f, spec_of(FrameKind::kSync), 0, v);
  if (e == CodecError::kOk) e = check_counter(counter, v[sync_field::kCounter]);
  if (e == CodecError::kOk) out.counter = u8(v[sync_field::kCounter]);
  return e;
}

// ---- NMT ------------------------------------------------------------------------
namespace {
bool known_nmt_command(uint8_t c) {
  return c == 0x01 || c == 0x02 || c == 0x80 || c == 0x81 || c == 0x82;
}
bool known_nmt_state(uint8_t s) { return s == 0x00 || s == 0x04 || s == 0x05 || s == 0x7F; }
}  // namespace

CodecError encode(const NmtMsg& m, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kNmt);
  init_frame(s, 0, out);
  const double v[nmt_field::kCount] = {static_cast<double>(m.command), static_cast<double>(m.node_id)};
  const CodecError e = put_fields(s, v, out);
  return e == CodecError::kOk && !known_nmt_command(static_cast<uint8_t>(m.command)) ? CodecError::kOutOfRange : e;
}
CodecError decode(const can::CanFrame& f, NmtMsg& out) {
  double v[nmt_field::kCount];
  const CodecError e = get_fields(f, spec_of(FrameKind::kNmt), 0, v);
  if (e != CodecError::kOk) return e;
  if (!known_nmt_command(u8(v[nmt_field::kCommand]))) return CodecError::kOutOfRange;
  out.command = static_cast<NmtCommandCode>(u8(v[nmt_field::kCommand]));
  out.node_id = u8(v[nmt_field::kNode]);
  return e;
}

// ---- heartbeat ------------------------------------------------------------------
CodecError encode(const HeartbeatMsg& m, uint8_t node_id, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kHeartbeat);
  init_frame(s, node_id, out);
  const double v[heartbeat_field::kCount] = {static_cast<double>(m.state)};
  const CodecError e = put_fields(s, v, out);
  return e == CodecError::kOk && !known_nmt_state(static_cast<uint8_t>(m.state)) ? CodecError::kOutOfRange : e;
}
CodecError decode(const can::CanFrame& f, uint8_t node_id, HeartbeatMsg& out) {
  double v[heartbeat_field::kCount];
  const CodecError e = get_fields(f, spec_of(FrameKind::kHeartbeat), node_id, v);
  if (e != CodecError::kOk) return e;
  if (!known_nmt_state(u8(v[heartbeat_field::kState]))) return CodecError::kOutOfRange;
  out.state = static_cast<NmtState>(u8(v[heartbeat_field::kState]));
  return e;
}

// ---- EMCY -----------------------------------------------------------------------
CodecError encode(const EmcyMsg& m, uint8_t node_id, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kEmcy);
  init_frame(s, node_id, out);
  const double v[emcy_field::kCount] = {static_cast<double>(m.error_code), static_cast<double>(m.error_register),
                                        static_cast<double>(m.fault_code)};
  return put_fields(s, v, out);
}
CodecError decode(const can::CanFrame& f, uint8_t node_id, EmcyMsg& out) {
  double v[emcy_field::kCount];
  const CodecError e = get_fields(f, spec_of(FrameKind::kEmcy), node_id, v);
  if (e != CodecError::kOk) return e;
  out.error_code = u16(v[emcy_field::kErrorCode]);
  out.error_register = u8(v[emcy_field::kErrorRegister]);
  out.fault_code = u8(v[emcy_field::kFaultCode]);
  return e;
}

// ---- leg command ----------------------------------------------------------------
CodecError encode(const LegCommand& m, uint8_t group_id, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kLegCommand);
  init_frame(s, group_id, out);
  double v[leg_field::kCount];
  for (int j = 0; j < kValvesPerLeg; ++j) {
    v[j * leg_field::kSlotStride + leg_field::kSpool] = m.valve[j].spool_setpoint;
    v[j * leg_field::kSlotStride + leg_field::kTau] = m.valve[j].tau_des_Nm;
    v[j * leg_field::kSlotStride + leg_field::kControl] = m.valve[j].control_word;
  }
  v[leg_field::kFootTau] = m.foot.tau_cmd_Nm;
  v[leg_field::kFootControl] = m.foot.control_word;
  v[leg_field::kCounter] = m.counter;
  return put_fields(s, v, out);
}
CodecError decode(const can::CanFrame& f, uint8_t group_id, LegCommand& out, RollingCounter* counter) {
  double v[leg_field::kCount];
  CodecError e = get_fields(f, spec_of(FrameKind::kLegCommand), group_id, v);
  if (e == CodecError::kOk) e = check_counter(counter, v[leg_field::kCounter]);
  if (e != CodecError::kOk) return e;
  for (int j = 0; j < kValvesPerLeg; ++j) {
    out.valve[j].spool_setpoint = v[j * leg_field::kSlotStride + leg_field::kSpool];
    out.valve[j].tau_des_Nm = v[j * leg_field::kSlotStride + leg_field::kTau];
    out.valve[j].control_word = u16(v[j * leg_field::kSlotStride + leg_field::kControl]);
  }
  out.foot.tau_cmd_Nm = v[leg_field::kFootTau];
  out.foot.control_word = u16(v[leg_field::kFootControl]);
  out.counter = u8(v[leg_field::kCounter]);
  return e;
}

// ---- valve feedback -------------------------------------------------------------
CodecError encode(const ValveFeedback& m, uint8_t node_id, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kValveFeedback);
  init_frame(s, node_id, out);
  const double v[valve_field::kCount] = {m.pos_rad, m.vel_radps, m.p_A_Pa, m.p_B_Pa,
                                         static_cast<double>(m.status_word), m.spool_actual,
                                         static_cast<double>(m.counter)};
  return put_fields(s, v, out);
}
CodecError decode(const can::CanFrame& f, uint8_t node_id, ValveFeedback& out, RollingCounter* counter) {
  double v[valve_field::kCount];
  CodecError e = get_fields(f, spec_of(FrameKind::kValveFeedback), node_id, v);
  if (e == CodecError::kOk) e = check_counter(counter, v[valve_field::kCounter]);
  if (e != CodecError::kOk) return e;
  out.pos_rad = v[valve_field::kPos];
  out.vel_radps = v[valve_field::kVel];
  out.p_A_Pa = v[valve_field::kPressureA];
  out.p_B_Pa = v[valve_field::kPressureB];
  out.status_word = u16(v[valve_field::kStatus]);
  out.spool_actual = v[valve_field::kSpoolActual];
  out.counter = u8(v[valve_field::kCounter]);
  return e;
}

// ---- foot motor feedback --------------------------------------------------------
CodecError encode(const FootFeedback& m, uint8_t node_id, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kFootFeedback);
  init_frame(s, node_id, out);
  const double v[foot_field::kCount] = {m.pos_rad, m.vel_radps, m.tau_Nm, static_cast<double>(m.status_word),
                                        static_cast<double>(m.counter)};
  return put_fields(s, v, out);
}
CodecError decode(const can::CanFrame& f, uint8_t node_id, FootFeedback& out, RollingCounter* counter) {
  double v[foot_field::kCount];
  CodecError e = get_fields(f, spec_of(FrameKind::kFootFeedback), node_id, v);
  if (e == CodecError::kOk) e = check_counter(counter, v[foot_field::kCounter]);
  if (e != CodecError::kOk) return e;
  out.pos_rad = v[foot_field::kPos];
  out.vel_radps = v[foot_field::kVel];
  out.tau_Nm = v[foot_field::kTau];
  out.status_word = u16(v[foot_field::kStatus]);
  out.counter = u8(v[foot_field::kCounter]);
  return e;
}

// ---- IMU ------------------------------------------------------------------------
CodecError encode(const ImuFeedback& m, uint8_t node_id, can::CanFrame& out) {
  const FrameSpec& s = spec_of(FrameKind::kImuFeedback);
  init_frame(s, node_id, out);
  double v[imu_field::kCount];
  for (int i = 0; i < 4; ++i) v[imu_field::kQw + i] = m.q_WI_wxyz[i];
  for (int i = 0; i < 3; ++i) v[imu_field::kWx + i] = m.w_WI_I_radps[i];
  for (int i = 0; i < 3; ++i) v[imu_field::kAx + i] = m.a_I_mps2[i];
  v[imu_field::kStatus] = m.status_word;
  v[imu_field::kCounter] = m.counter;
  return put_fields(s, v, out);
}
CodecError decode(const can::CanFrame& f, uint8_t node_id, ImuFeedback& out, RollingCounter* counter) {
  double v[imu_field::kCount];
  CodecError e = get_fields(f, spec_of(FrameKind::kImuFeedback), node_id, v);
  if (e != CodecError::kOk) return e;
  // Quantisation of 4 components at 1/32767 moves the norm by < 1e-4; 1 % catches garbage.
  const double n2 = v[imu_field::kQw] * v[imu_field::kQw] + v[imu_field::kQx] * v[imu_field::kQx] +
                    v[imu_field::kQy] * v[imu_field::kQy] + v[imu_field::kQz] * v[imu_field::kQz];
  if (std::abs(std::sqrt(n2) - 1.0) > 0.01) return CodecError::kBadQuaternion;
  e = check_counter(counter, v[imu_field::kCounter]);
  if (e != CodecError::kOk) return e;
  for (int i = 0; i < 4; ++i) out.q_WI_wxyz[i] = v[imu_field::kQw + i];
  for (int i = 0; i < 3; ++i) out.w_WI_I_radps[i] = v[imu_field::kWx + i];
  for (int i = 0; i < 3; ++i) out.a_I_mps2[i] = v[imu_field::kAx + i];
  out.status_word = u16(v[imu_field::kStatus]);
  out.counter = u8(v[imu_field::kCounter]);
  return e;
}

}  // namespace strider::protocol
