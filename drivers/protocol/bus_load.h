#pragma once
// Worst-case CAN / CAN FD frame durations (bit stuffing included) and the bus load of
// the strider schedule, computed from frame_table.h and the CAN map. Not real-time
// (setup, tests, docs). The same frame_bits() drives the virtual bus's bitrate emulation.
#include <string>
#include <vector>

#include "drivers/protocol/can_map.h"
#include "drivers/protocol/frame_table.h"

namespace strider::protocol {

/// Worst-case bit counts of one frame, split by the rate they are sent at.
struct FrameBits {
  double nominal_bits;  ///< arbitration / control / ACK / EOF / intermission at the nominal bitrate
  double data_bits;     ///< FD data phase (BRS) at the data bitrate; 0 for classic frames
};

/// Worst-case bits of a standard-ID (11-bit) data frame with len payload bytes, including
/// stuff bits (classic: floor((34 + 8n - 1) / 4) over the stuffed region, ISO 11898-1;
/// FD: dynamic stuffing up to the CRC, fixed stuff bits in the CRC field) and the 3-bit
/// intermission. For FD with brs=false every bit is nominal.
FrameBits frame_bits(bool fd, bool brs, unsigned len, bool extended_id = false);

/// Frame duration in seconds at the given bitrates (bit/s).
double frame_time_s(const FrameBits& b, double bitrate, double dbitrate);

/// One row of a bus-load report.
struct BusLoadItem {
  FrameKind kind;
  std::string sender;   ///< node name or "controller"
  uint32_t cob_id;
  double frame_time_us; ///< worst-case duration at the bus bitrates
  double rate_hz;       ///< 1e6 / period_us (event frames at their inhibit-time bound)
  double load;          ///< frame_time * rate (fraction of bus time)
};

/// Bus-load report for one bus.
struct BusLoad {
  std::string bus;
  double bitrate = 0;
  double dbitrate = 0;
  std::vector<BusLoadItem> items;
  double total = 0;  ///< sum of item loads, fraction 0..1
};

/// Worst-case load of every bus of the map under the schedule of frame_table().
/// Per bus: SYNC, NMT (budgeted), controller heartbeat; per leg group the leg command;
/// per node its TPDO1, heartbeat and EMCY (at its inhibit time).
std::vector<BusLoad> compute_bus_load(const CanMap& map);

}  // namespace strider::protocol
