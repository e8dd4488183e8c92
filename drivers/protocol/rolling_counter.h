#pragma once
// Staleness check for the 1..240 rolling counters of SYNC and PDOs. Real-time safe.
#include <cstdint>

#include "drivers/protocol/codec_error.h"
#include "drivers/protocol/frame_table.h"

namespace strider::protocol {

/// Tracks the last accepted counter of one stream (one node's TPDO, or the leg command).
/// A counter equal to the last is kRepeatedCounter; one that is behind it (modular distance
/// > half the range) is kStaleCounter; gaps ahead are accepted and counted in `skipped`.
class RollingCounter {
 public:
  /// Checks c and, if accepted, makes it the last value.
  CodecError accept(uint8_t c) {
    if (c < kCounterMin || c > kCounterMax) return CodecError::kOutOfRange;
    if (has_last_) {
      const int range = kCounterMax - kCounterMin + 1;
      const int ahead = ((c - last_) % range + range) % range;
      if (ahead == 0) return CodecError::kRepeatedCounter;
      if (ahead > range / 2) return CodecError::kStaleCounter;
      skipped_ += static_cast<uint64_t>(ahead - 1);
    }
    last_ = c;
    has_last_ = true;
    return CodecError::kOk;
  }
  /// Accepts only the expected counter (lockstep: feedback must answer the current SYNC).
  CodecError accept_expected(uint8_t c, uint8_t expected) {
    if (c == expected) return accept(c);
    if (has_last_ && c == last_) return CodecError::kRepeatedCounter;
    return c < kCounterMin || c > kCounterMax ? CodecError::kOutOfRange : CodecError::kStaleCounter;
  }
  void reset() { has_last_ = false; skipped_ = 0; }
  bool has_last() const { return has_last_; }
  uint8_t last() const { return last_; }
  uint64_t skipped() const { return skipped_; }

 private:
  uint8_t last_ = 0;
  bool has_last_ = false;
  uint64_t skipped_ = 0;
};

}  // namespace strider::protocol
