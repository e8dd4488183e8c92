#include "tests/fuzz/decode_all.h"

#include <cmath>

#include "drivers/protocol/codecs.h"
#include "drivers/protocol/frame_table.h"

namespace strider::fuzz {
namespace {

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

std::size_t decode_all(const can::CanFrame& f, ViolationHandler on_violation) {
  using namespace protocol;
  const uint8_t node = static_cast<uint8_t>(f.raw.can_id & 0x7F);
  std::size_t accepted = 0;
  RollingCounter rc;

  SyncMsg s;
  if (decode(f, s, &rc) == CodecError::kOk) {
    ++accepted;
    if (s.counter < kCounterMin || s.counter > kCounterMax) on_violation("SYNC counter outside 1..240");
  }
  NmtMsg n;
  accepted += decode(f, n) == CodecError::kOk;
  HeartbeatMsg h;
  accepted += decode(f, node, h) == CodecError::kOk;
  EmcyMsg e;
  accepted += decode(f, node, e) == CodecError::kOk;
  LegCommand c;
  if (decode(f, node, c) == CodecError::kOk) {
    ++accepted;
    for (const auto& v : c.valve)
      if (!in(v.spool_setpoint, -1, 1) || !in(v.tau_des_Nm, -650, 650))
        on_violation("leg command: spool outside [-1, 1] or torque outside +-650 N m");
  }
  ValveFeedback v;
  if (decode(f, node, v) == CodecError::kOk) {
    ++accepted;
    if (!in(v.pos_rad, -M_PI, M_PI) || !in(v.p_A_Pa, -1e5, 32e6) || !in(v.p_B_Pa, -1e5, 32e6))
      on_violation("valve feedback: angle or chamber pressure out of range");
  }
  FootFeedback ff;
  accepted += decode(f, node, ff) == CodecError::kOk;
  ImuFeedback imu;
  if (decode(f, node, imu) == CodecError::kOk) {
    ++accepted;
    double n2 = 0;
    for (double q : imu.q_WI_wxyz) n2 += q * q;
    if (!(std::abs(std::sqrt(n2) - 1.0) <= 0.01)) on_violation("IMU quaternion not unit within 0.01");
  }
  return accepted;
}

}  // namespace strider::fuzz
