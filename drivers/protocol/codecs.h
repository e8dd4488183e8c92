#pragma once
// Encode / decode every strider frame kind (frame_table.h) to and from the plain
// SI structs of messages.h. All functions are allocation-free, never throw and are
// real-time safe. Decoders write `out` only when they return kOk; they check the
// frame format (data frame, classic/FD), COB-ID and node, DLC, every field's range
// and, when a RollingCounter is given, the counter (repeated / stale).
// Encoders saturate out-of-range values (returning kOutOfRange, frame still valid)
// and refuse NaN / infinity (kNotFinite: the frame must not be sent).
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "drivers/protocol/codec_error.h"
#include "drivers/protocol/messages.h"
#include "drivers/protocol/rolling_counter.h"

namespace strider::protocol {

/// CANopen COB-ID split: function code (id & 0x780) and node id (id & 0x7F).
struct CobId {
  uint16_t function;
  uint8_t node;
};
constexpr CobId split_cob_id(uint32_t id) {
  return {static_cast<uint16_t>(id & 0x780u), static_cast<uint8_t>(id & 0x7Fu)};
}

CodecError encode(const SyncMsg& m, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, SyncMsg& out, RollingCounter* counter = nullptr);

CodecError encode(const NmtMsg& m, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, NmtMsg& out);

/// node_id: producer (1..127).
CodecError encode(const HeartbeatMsg& m, uint8_t node_id, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, uint8_t node_id, HeartbeatMsg& out);

CodecError encode(const EmcyMsg& m, uint8_t node_id, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, uint8_t node_id, EmcyMsg& out);

/// group_id: the leg's group id from can_map.yaml (COB-ID 0x200 + group).
CodecError encode(const LegCommand& m, uint8_t group_id, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, uint8_t group_id, LegCommand& out, RollingCounter* counter = nullptr);

CodecError encode(const ValveFeedback& m, uint8_t node_id, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, uint8_t node_id, ValveFeedback& out, RollingCounter* counter = nullptr);

CodecError encode(const FootFeedback& m, uint8_t node_id, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, uint8_t node_id, FootFeedback& out, RollingCounter* counter = nullptr);

CodecError encode(const ImuFeedback& m, uint8_t node_id, can::CanFrame& out);
CodecError decode(const can::CanFrame& f, uint8_t node_id, ImuFeedback& out, RollingCounter* counter = nullptr);

}  // namespace strider::protocol
