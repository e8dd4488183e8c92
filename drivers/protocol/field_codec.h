#pragma once
// Generic field packing from the frame table (little-endian, raw = round((phys - offset) / scale),
// raw limits derived from the physical range). Used by codecs.cc, the DBC writer and tests.
// Real-time safe.
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "drivers/protocol/codec_error.h"
#include "drivers/protocol/frame_table.h"

namespace strider::protocol {

/// Smallest and largest raw value allowed for a field (physical range within the type range).
struct RawRange {
  int64_t min;
  int64_t max;
};
RawRange raw_range(const FieldSpec& f);

/// Writes one field; returns kOk, kOutOfRange (saturated) or kNotFinite (nothing written).
CodecError put_field(const FieldSpec& f, double phys, uint8_t* data);

/// Reads one field's raw value (sign-extended).
int64_t get_raw(const FieldSpec& f, const uint8_t* data);

/// Reads one field as a physical value; kOutOfRange if the raw value is outside raw_range(f).
CodecError get_field(const FieldSpec& f, const uint8_t* data, double& phys);

/// Checks format, COB-ID / node and DLC of f against spec (node_or_group ignored for kFixed).
CodecError check_frame(const can::CanFrame& f, const FrameSpec& spec, uint8_t node_or_group);

/// Starts a frame of the given spec: id, len, fd flags, zeroed payload.
void init_frame(const FrameSpec& spec, uint8_t node_or_group, can::CanFrame& out);

/// Encodes values[i] into field i of spec; worst status (kNotFinite > kOutOfRange > kOk).
CodecError put_fields(const FrameSpec& spec, const double* values, can::CanFrame& out);

/// Decodes every field of spec into values[i] after check_frame.
CodecError get_fields(const can::CanFrame& f, const FrameSpec& spec, uint8_t node_or_group, double* values);

}  // namespace strider::protocol
