#include "daemon/striderd/command_intake.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace strider::daemon {

bool validate_command(const dds::OperatorCommandMsg& in, const CommandLimits& lim, OperatorCommand& out, char* why,
                      std::size_t n) {
  const auto reject = [&](const char* field, double v, double bound) {
    std::snprintf(why, n, "command seq %u from '%.31s': %s = %g, expected |%s| <= %g", in.seq, in.sender_id, field, v,
                  field, bound);
    return false;
  };
  if (!(std::abs(in.vx_mps) <= lim.max_vx_mps)) return reject("vx_mps", in.vx_mps, lim.max_vx_mps);
  if (!(std::abs(in.vy_mps) <= lim.max_vy_mps)) return reject("vy_mps", in.vy_mps, lim.max_vy_mps);
  if (!(std::abs(in.wz_radps) <= lim.max_wz_radps)) return reject("wz_radps", in.wz_radps, lim.max_wz_radps);
  if (!(in.deadline_s >= 0.0 && in.deadline_s <= lim.max_deadline_s)) {
    std::snprintf(why, n, "command seq %u from '%.31s': deadline_s = %g, expected 0..%g", in.seq, in.sender_id,
                  in.deadline_s, lim.max_deadline_s);
    return false;
  }
  if (!std::isfinite(in.t_apply_s)) {
    std::snprintf(why, n, "command seq %u from '%.31s': t_apply_s is not finite", in.seq, in.sender_id);
    return false;
  }
  const auto m = static_cast<unsigned>(in.mode);
  if (m > static_cast<unsigned>(dds::CommandMode::kEstop)) {
    std::snprintf(why, n, "command seq %u from '%.31s': mode %u, expected stand/walk/damp/estop", in.seq,
                  in.sender_id, m);
    return false;
  }
  out.seq = in.seq;
  out.vx_mps = in.vx_mps;
  out.vy_mps = in.vy_mps;
  out.wz_radps = in.wz_radps;
  out.mode = static_cast<controller::Mode>(m);  // same order: stand, walk, damp, estop
  out.t_apply_s = in.t_apply_s;
  out.deadline_s = in.deadline_s;
  std::memcpy(out.sender, in.sender_id, sizeof out.sender);
  out.sender[sizeof out.sender - 1] = '\0';
  return true;
}

}  // namespace strider::daemon
