#pragma once
// One CAN / CAN FD frame in SocketCAN's struct canfd_frame layout (<linux/can.h>)
// plus the receive metadata every backend fills. Plain data, real-time safe.
#include <linux/can.h>

#include <cstdint>
#include <cstring>

namespace strider::can {

/// A classic or FD frame. raw.can_id carries CAN_EFF_FLAG / CAN_RTR_FLAG / CAN_ERR_FLAG as in
/// SocketCAN; raw.len is the payload length in bytes (classic <= 8, FD one of 0..8,12,16,20,24,32,48,64).
struct CanFrame {
  canfd_frame raw{};        ///< id, len, flags (CANFD_BRS, CANFD_ESI), data[64]
  bool fd = false;          ///< true: CAN FD frame; false: classic CAN (struct can_frame prefix)
  int64_t timestamp_ns = 0; ///< receive time, CLOCK_REALTIME ns (kernel SO_TIMESTAMPNS / virtual delivery)

  /// Identifier without flag bits (11 or 29 bit).
  uint32_t id() const { return (raw.can_id & CAN_EFF_FLAG) ? (raw.can_id & CAN_EFF_MASK) : (raw.can_id & CAN_SFF_MASK); }
  bool is_error() const { return (raw.can_id & CAN_ERR_FLAG) != 0; }
  bool is_extended() const { return (raw.can_id & CAN_EFF_FLAG) != 0; }
  bool is_rtr() const { return (raw.can_id & CAN_RTR_FLAG) != 0; }
};

/// True if len is a valid payload length for the frame type (classic 0..8; FD 0..8,12,16,20,24,32,48,64).
constexpr bool valid_payload_len(bool fd, unsigned len) {
  if (len <= 8) return true;
  if (!fd) return false;
  return len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 || len == 64;
}

/// Smallest valid CAN FD payload length >= n (n <= 64).
constexpr unsigned fd_len_round_up(unsigned n) {
  if (n <= 8) return n;
  constexpr unsigned lens[] = {12, 16, 20, 24, 32, 48, 64};
  for (unsigned l : lens)
    if (n <= l) return l;
  return 64;
}

/// Makes a standard-ID data frame with the given payload (classic if !fd; FD frames get CANFD_BRS).
inline CanFrame make_frame(uint32_t id, const uint8_t* data, unsigned len, bool fd) {
  CanFrame f;
  f.raw.can_id = id > CAN_SFF_MASK ? ((id & CAN_EFF_MASK) | CAN_EFF_FLAG) : id;
  f.raw.len = static_cast<uint8_t>(len);
  f.fd = fd;
  if (fd) f.raw.flags = CANFD_BRS;
  if (len > 0 && data != nullptr) std::memcpy(f.raw.data, data, len);
  return f;
}

}  // namespace strider::can
