// Fuzz-style robustness: 1e5 random frames (ids around the strider COB-IDs, any length and
// format, random payloads) through every decoder. Decoders must never crash or read past the
// payload (run under ASan with STRIDER_SANITIZE=ON), and whatever they accept must be in range.
#include <gtest/gtest.h>

#include <random>

#include "drivers/protocol/codecs.h"
#include "tests/fuzz/decode_all.h"

namespace strider::protocol {
namespace {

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
    accepted += fuzz::decode_all(f, [](const char* what) { ADD_FAILURE() << what; });
  }
  // Random payloads of the right id and length mostly pass the range checks of wide fields, so
  // some frames are accepted: the fuzzer reached the field decoders, not only the header checks.
  EXPECT_GT(accepted, 100u);
}

}  // namespace
}  // namespace strider::protocol
