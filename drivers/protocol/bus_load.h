#pragma once
// Worst-case CAN / CAN FD frame durations (bit stuffing included) and the bus load of
// the strider schedule, computed from frame_table.h and the CAN map. Not real-time
// (setup, tests, docs). Frame durations come from can::frame_bits(), the same model the
// virtual bus's bitrate emulation uses.
#include <string>
#include <vector>

#include "drivers/can/frame_timing.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/frame_table.h"

namespace strider::protocol {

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
