#pragma once
// Fault injection of one emulated CAN node (strider-plant --silence / --garbage / --stuck /
// --delay / --no-heartbeat / --pressure-offset / --gyro-bias; docs/safety.md lists what the daemon does).
// Each fault corrupts what the node sends, never the plant's physics.
#include <cstdint>
#include <string>

#include "drivers/can/can_frame.h"
#include "drivers/protocol/frame_table.h"

namespace strider::plant {

/// What a garbage-sending node does to its frames.
enum class GarbageKind : std::uint8_t {
  kNone = 0,
  kRandom,         ///< every frame (heartbeat too): random payload bytes
  kWrongDlc,       ///< TPDO1 one length step short (CAN FD 16 -> 12 bytes, classic 8 -> 7)
  kOutOfRange,     ///< TPDO1 with its first range-limited field one raw step past its range
  kFrozenCounter,  ///< TPDO1 with the counter of its last good frame (values still current)
};
/// "random", "dlc", "range", "frozen"; throws std::invalid_argument naming the choices.
GarbageKind parse_garbage_kind(const std::string& s);
const char* to_string(GarbageKind k);

struct NodeFault {
  bool silent = false;                    ///< transmits nothing
  GarbageKind garbage = GarbageKind::kNone;
  bool stuck = false;                     ///< sensor values frozen at the onset, counter advancing
  bool delayed = false;                   ///< each TPDO1 sent one cycle late (after the next SYNC)
  bool heartbeat_silent = false;          ///< no producer heartbeat (PDOs, EMCY still sent)
  double pressure_offset_Pa = 0.0;        ///< added to both chamber pressures (valve nodes)
  double gyro_bias_x_radps = 0.0;         ///< IMU: added to the rate about the base x axis (a rate sensor fault)
};

/// Applies a TPDO1 garbage kind (not kRandom) to frame f of kind `spec`; `frozen_counter` is
/// the counter to repeat for kFrozenCounter. Real-time safe.
void corrupt_feedback(GarbageKind kind, const protocol::FrameSpec& spec, std::uint8_t frozen_counter, can::CanFrame& f);

}  // namespace strider::plant
