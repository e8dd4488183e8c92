#pragma once
// Fault injection on the virtual CAN bus (docs/can-protocol.md, "Virtual bus").
#include <cstdint>

namespace strider::can {

/// A fault rule of the virtual bus hub. It applies to frames whose id matches
/// ((can_id & mask) == (id & mask); mask 0 matches all) and, if sender_pid != 0, that were
/// sent by that process. Rule slot 0 is set from the URI keys drop, corrupt, delay_us.
struct VirtualFaultRule {
  bool enabled = false;
  uint32_t id = 0;
  uint32_t mask = 0;
  int32_t sender_pid = 0;  ///< 0: any sender
  double drop = 0.0;       ///< probability a matching frame is lost after occupying the bus [0, 1]
  double corrupt = 0.0;    ///< probability one random payload bit is flipped on delivery [0, 1]
  int64_t delay_ns = 0;    ///< added delivery latency (order preserved) >= 0
  bool silent = false;     ///< matching frames are never transmitted (node silenced)
};

/// set_bus_off target: every node of the bus except the caller (fault tests).
inline constexpr int32_t kEveryOtherNode = -1;

/// Number of rule slots in the hub.
inline constexpr int kVirtualFaultRules = 8;

}  // namespace strider::can
