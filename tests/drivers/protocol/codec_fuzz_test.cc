// Fuzz-style robustness: 1e5 random frames (ids around the strider COB-IDs, any length and
// format, random payloads) through every decoder. Decoders must never crash or read past the
// payload (run under ASan with STRIDER_SANITIZE=ON), and whatever they accept must be in range.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "drivers/protocol/codecs.h"

namespace strider::protocol {
namespace {

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

TEST(CodecFuzz, RandomFramesNeverBreakDecoders) {
  std::mt19937_64 rng(20261214);
  const uint32_t bases[] = {0x000, 0x080, 0x180, 0x200, 0x700};
  uint64_t accepted = 0;
  for (int i = 0; i < 100000; ++i) {
    can::CanFrame f;
    const uint32_t r = static_cast<uint32_t>(rng());
    f.raw.can_id = (r & 3) == 0 ? (r >> 2) : bases[(r >> 2) % 5] + ((r >> 8) & 0x3F);  // mostly near our ids
    f.fd = (rng() & 1) != 0;
    // Half the time the table's length for some kind (so payload checks are reached), else any byte.
    const auto kinds = frame_table();
    f.raw.len = (rng() & 1) ? kinds[rng() % kinds.size()].len : static_cast<uint8_t>(rng());
    for (auto& b : f.raw.data) b = static_cast<uint8_t>(rng());
    const uint8_t node = static_cast<uint8_t>(f.raw.can_id & 0x7F);
    RollingCounter rc;

    SyncMsg s;
    if (decode(f, s, &rc) == CodecError::kOk) {
      ++accepted;
      EXPECT_TRUE(s.counter >= kCounterMin && s.counter <= kCounterMax);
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
      for (const auto& v : c.valve) EXPECT_TRUE(in(v.spool_setpoint, -1, 1) && in(v.tau_des_Nm, -650, 650));
    }
    ValveFeedback v;
    if (decode(f, node, v) == CodecError::kOk) {
      ++accepted;
      EXPECT_TRUE(in(v.pos_rad, -M_PI, M_PI) && in(v.p_A_Pa, -1e5, 32e6) && in(v.p_B_Pa, -1e5, 32e6));
    }
    FootFeedback ff;
    accepted += decode(f, node, ff) == CodecError::kOk;
    ImuFeedback imu;
    if (decode(f, node, imu) == CodecError::kOk) {
      ++accepted;
      double n2 = 0;
      for (double q : imu.q_WI_wxyz) n2 += q * q;
      EXPECT_NEAR(std::sqrt(n2), 1.0, 0.01);
    }
  }
  // Random payloads of the right id and length mostly pass the range checks of wide fields, so
  // some frames are accepted: the fuzzer reached the field decoders, not only the header checks.
  EXPECT_GT(accepted, 100u);
}

}  // namespace
}  // namespace strider::protocol
