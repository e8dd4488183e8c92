#pragma once
// Named codec errors and their counters. Real-time safe (plain arrays).
#include <array>
#include <cstdint>

namespace strider::protocol {

/// Result of encoding or decoding one frame.
enum class CodecError : uint8_t {
  kOk = 0,
  kWrongId,          ///< COB-ID is not this frame kind for this node/group
  kWrongNode,        ///< right function code, but another node's / group's frame
  kWrongFormat,      ///< classic vs FD, extended id, RTR or error frame where a data frame was expected
  kWrongDlc,         ///< payload length differs from the table
  kOutOfRange,       ///< decoded value outside the field range (encode: saturated)
  kNotFinite,        ///< encode: NaN or infinity given
  kBadQuaternion,    ///< IMU quaternion norm not within 1 +- 0.01
  kRepeatedCounter,  ///< same counter as the last accepted frame of the stream
  kStaleCounter,     ///< counter older than the last accepted (or than the expected) one
  kCount
};
inline constexpr int kCodecErrorCount = static_cast<int>(CodecError::kCount);

/// Stable name of an error ("ok", "wrong_dlc", ...).
const char* to_string(CodecError e);

/// Per-error counters; count() returns its argument so calls can be chained.
struct CodecErrorCounts {
  std::array<uint64_t, kCodecErrorCount> n{};

  CodecError count(CodecError e) {
    ++n[static_cast<int>(e)];
    return e;
  }
  uint64_t operator[](CodecError e) const { return n[static_cast<int>(e)]; }
  /// Number of rejected frames (all but kOk).
  uint64_t errors() const {
    uint64_t s = 0;
    for (int i = 1; i < kCodecErrorCount; ++i) s += n[i];
    return s;
  }
};

}  // namespace strider::protocol
