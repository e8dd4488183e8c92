#pragma once
// Writes the DBC description (config/can/strider.dbc) of every frame of the schedule from
// the codec table and the CAN map: one message per node / group, CAN FD frames marked with
// VFrameFormat, cycle times, signal scaling, ranges and units. Deterministic text. Not real-time.
#include <string>

#include "drivers/protocol/can_map.h"

namespace strider::protocol {

/// DBC text for the map's nodes under frame_table().
std::string write_dbc(const CanMap& map);

}  // namespace strider::protocol
