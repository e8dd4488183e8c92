#pragma once
// Worst-case on-wire duration of CAN / CAN FD frames, bit stuffing included (ISO 11898-1).
// Used by the virtual bus's bitrate emulation and the protocol's bus-load budget. Real-time safe.
#include <cstdint>

namespace strider::can {

/// Worst-case bit counts of one data frame, split by the rate they are sent at.
struct FrameBits {
  double nominal_bits;  ///< arbitration, control, ACK, EOF, intermission (nominal bitrate)
  double data_bits;     ///< FD data phase with BRS (data bitrate); 0 for classic / no BRS
};

/// Classic: 34 + 8n stuffable bits (54 + 8n for 29-bit ids) plus floor((stuffable - 1) / 4) stuff
/// bits, plus 13 fixed-form bits (CRC delimiter, ACK, EOF, 3-bit intermission).
/// FD: 17 (36) arbitration bits + their stuff bits + 12 tail bits at the nominal rate; ESI, DLC
/// and data with dynamic stuffing, 4-bit stuff count, CRC-17 (<= 16 bytes) or CRC-21, their fixed
/// stuff bits and the CRC delimiter at the data rate (all nominal if !brs).
FrameBits frame_bits(bool fd, bool brs, unsigned len, bool extended_id = false);

/// Frame duration in ns at bitrate / dbitrate (bit/s); 0 if bitrate is 0 (emulation off).
int64_t frame_time_ns(const FrameBits& b, double bitrate, double dbitrate);

}  // namespace strider::can
