#include "daemon/telemetry/detail/msg_convert.h"

#include <cstring>
#include <type_traits>

#include "daemon/telemetry/bounded_string.h"

namespace strider::dds::detail {
namespace {

// CommandMode and the IDL enum share values, so the mapping is a checked cast.
static_assert(static_cast<int>(CommandMode::kStand) == strider_msgs_MODE_STAND);
static_assert(static_cast<int>(CommandMode::kWalk) == strider_msgs_MODE_WALK);
static_assert(static_cast<int>(CommandMode::kDamp) == strider_msgs_MODE_DAMP);
static_assert(static_cast<int>(CommandMode::kEstop) == strider_msgs_MODE_ESTOP);

static_assert(sizeof(OperatorCommandMsg::sender_id) == sizeof(strider_msgs_OperatorCommand::sender_id));
static_assert(sizeof(FaultEventMsg::source) == sizeof(strider_msgs_FaultEvent::source));
static_assert(sizeof(FaultEventMsg::text) == sizeof(strider_msgs_FaultEvent::text));

// Copies a fixed text field; the destination is always NUL-terminated (at most N-1 chars),
// which is what the bounded IDL string requires on the wire.
template <std::size_t N>
void copy_field(char (&dst)[N], const char (&src)[N]) {
  copy_bounded(dst, bounded_view(src));
}

// Fixed arrays of the telemetry types (same length on both sides, checked by the compiler).
template <class A, class B, std::size_t N>
void copy_array(A (&dst)[N], const B (&src)[N]) {
  for (std::size_t i = 0; i < N; ++i) dst[i] = static_cast<A>(src[i]);
}

static_assert(static_cast<int>(RobotMode::kInit) == strider_msgs_ROBOT_INIT);
static_assert(static_cast<int>(RobotMode::kEstop) == strider_msgs_ROBOT_ESTOP);

// The fields both directions share: `In` and `Out` are the C++ message and the C struct in
// either order (same member names by construction of strider.idl's mirrors).
template <class In, class Out>
void copy_state(const In& in, Out& out) {
  out.tick = in.tick;
  out.t_s = in.t_s;
  out.t_publish_unix_ns = in.t_publish_unix_ns;
  out.active_faults = in.active_faults;
  copy_array(out.p_WB_m, in.p_WB_m);
  copy_array(out.rpy_WB_rad, in.rpy_WB_rad);
  copy_array(out.v_WB_W_mps, in.v_WB_W_mps);
  copy_array(out.w_WB_B_radps, in.w_WB_B_radps);
  copy_array(out.q_rad, in.q_rad);
  copy_array(out.qd_radps, in.qd_radps);
  copy_array(out.tau_meas_Nm, in.tau_meas_Nm);
  copy_array(out.p_A_Pa, in.p_A_Pa);
  copy_array(out.p_B_Pa, in.p_B_Pa);
  copy_array(out.stance, in.stance);
  copy_array(out.f_c_est_W, in.f_c_est_W);
  out.cmd_vx_mps = in.cmd_vx_mps;
  out.cmd_vy_mps = in.cmd_vy_mps;
  out.cmd_wz_radps = in.cmd_wz_radps;
}

template <class In, class Out>
void copy_controller(const In& in, Out& out) {
  out.tick = in.tick;
  out.t_s = in.t_s;
  out.t_publish_unix_ns = in.t_publish_unix_ns;
  copy_array(out.f_mpc_W, in.f_mpc_W);
  copy_array(out.delta_f_c_W, in.delta_f_c_W);
  copy_array(out.task_error, in.task_error);
  copy_array(out.foothold_W_m, in.foothold_W_m);
  copy_array(out.stance, in.stance);
  out.mpc_solve_us = in.mpc_solve_us;
  out.thoc_solve_us = in.thoc_solve_us;
  out.mpc_status = in.mpc_status;
  out.thoc_status = in.thoc_status;
  out.plan_age_ms = in.plan_age_ms;
  out.supply_pressure_Pa = in.supply_pressure_Pa;
}

template <class In, class Out>
void copy_histogram(const In& in, Out& out) {
  out.count = in.count;
  out.p50_us = in.p50_us;
  out.p99_us = in.p99_us;
  out.max_us = in.max_us;
}

template <class In, class Out>
void copy_thread(const In& in, Out& out) {
  out.cycles = in.cycles;
  out.overruns = in.overruns;
  copy_histogram(in.latency_us, out.latency_us);
  copy_histogram(in.compute_us, out.compute_us);
  copy_histogram(in.latency_window_us, out.latency_window_us);
  copy_histogram(in.compute_window_us, out.compute_window_us);
}

template <class In, class Out>
void copy_timing(const In& in, Out& out) {
  out.t_s = in.t_s;
  out.t_publish_unix_ns = in.t_publish_unix_ns;
  out.window_s = in.window_s;
  copy_thread(in.servo, out.servo);
  copy_thread(in.thoc, out.thoc);
  copy_thread(in.mpc, out.mpc);
  out.state_samples_dropped = in.state_samples_dropped;
  out.log_records_dropped = in.log_records_dropped;
}

}  // namespace

void to_c(const OperatorCommandMsg& in, strider_msgs_OperatorCommand& out) {
  out.seq = in.seq;
  copy_field(out.sender_id, in.sender_id);
  out.vx_mps = in.vx_mps;
  out.vy_mps = in.vy_mps;
  out.wz_radps = in.wz_radps;
  out.mode = static_cast<strider_msgs_Mode>(in.mode);
  out.t_apply_s = in.t_apply_s;
  out.deadline_s = in.deadline_s;
}

bool from_c(const strider_msgs_OperatorCommand& in, OperatorCommandMsg& out) {
  // Cyclone already rejects out-of-range enumerators when deserializing; checked again here
  // because a CommandMode outside its enumerators would reach the supervisor's switch.
  // Read the enum's bytes as an integer: loading a value outside the enumerators through the
  // enum type itself is undefined behaviour (UBSan, fuzz_command).
  std::underlying_type_t<strider_msgs_Mode> mode_raw;
  static_assert(sizeof mode_raw == sizeof in.mode);
  std::memcpy(&mode_raw, &in.mode, sizeof mode_raw);
  const long long mode = static_cast<long long>(mode_raw);
  if (mode < strider_msgs_MODE_STAND || mode > strider_msgs_MODE_ESTOP) return false;
  out.seq = in.seq;
  copy_field(out.sender_id, in.sender_id);
  out.vx_mps = in.vx_mps;
  out.vy_mps = in.vy_mps;
  out.wz_radps = in.wz_radps;
  out.mode = static_cast<CommandMode>(mode);
  out.t_apply_s = in.t_apply_s;
  out.deadline_s = in.deadline_s;
  return true;
}

void to_c(const FaultEventMsg& in, strider_msgs_FaultEvent& out) {
  out.t_s = in.t_s;
  copy_field(out.source, in.source);
  out.code = in.code;
  out.active = in.active;
  copy_field(out.text, in.text);
}

bool from_c(const strider_msgs_FaultEvent& in, FaultEventMsg& out) {
  out.t_s = in.t_s;
  copy_field(out.source, in.source);
  out.code = in.code;
  out.active = in.active;
  copy_field(out.text, in.text);
  return true;
}

void to_c(const RobotStateMsg& in, strider_msgs_RobotState& out) {
  copy_state(in, out);
  out.mode = static_cast<strider_msgs_RobotMode>(in.mode);
}

bool from_c(const strider_msgs_RobotState& in, RobotStateMsg& out) {
  const int mode = static_cast<int>(in.mode);
  if (mode < strider_msgs_ROBOT_INIT || mode > strider_msgs_ROBOT_ESTOP) return false;
  copy_state(in, out);
  out.mode = static_cast<RobotMode>(mode);
  return true;
}

void to_c(const ControllerStateMsg& in, strider_msgs_ControllerState& out) { copy_controller(in, out); }

bool from_c(const strider_msgs_ControllerState& in, ControllerStateMsg& out) {
  copy_controller(in, out);
  return true;
}

void to_c(const DaemonTimingMsg& in, strider_msgs_DaemonTiming& out) { copy_timing(in, out); }

bool from_c(const strider_msgs_DaemonTiming& in, DaemonTimingMsg& out) {
  copy_timing(in, out);
  return true;
}

}  // namespace strider::dds::detail
