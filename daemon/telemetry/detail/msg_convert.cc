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

}  // namespace strider::dds::detail
