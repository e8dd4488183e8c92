#include "sim_plant/can/node_fault.h"

#include <cstring>
#include <stdexcept>

#include "drivers/protocol/field_codec.h"

namespace strider::plant {
namespace {

int type_bytes(protocol::FieldType t) {
  using T = protocol::FieldType;
  return t == T::kU8 ? 1 : (t == T::kU16 || t == T::kI16) ? 2 : 4;
}

std::int64_t type_max(protocol::FieldType t) {
  using T = protocol::FieldType;
  switch (t) {
    case T::kU8: return 255;
    case T::kU16: return 65535;
    case T::kI16: return 32767;
    case T::kU32: return 4294967295LL;
    case T::kI32: return 2147483647LL;
  }
  return 0;
}

}  // namespace

GarbageKind parse_garbage_kind(const std::string& s) {
  if (s == "random") return GarbageKind::kRandom;
  if (s == "dlc") return GarbageKind::kWrongDlc;
  if (s == "range") return GarbageKind::kOutOfRange;
  if (s == "frozen") return GarbageKind::kFrozenCounter;
  throw std::invalid_argument("garbage kind '" + s + "': expected random, dlc, range or frozen");
}

const char* to_string(GarbageKind k) {
  switch (k) {
    case GarbageKind::kNone: return "none";
    case GarbageKind::kRandom: return "random";
    case GarbageKind::kWrongDlc: return "dlc";
    case GarbageKind::kOutOfRange: return "range";
    case GarbageKind::kFrozenCounter: return "frozen";
  }
  return "unknown";
}

void corrupt_feedback(GarbageKind kind, const protocol::FrameSpec& spec, std::uint8_t frozen_counter, can::CanFrame& f) {
  switch (kind) {
    case GarbageKind::kWrongDlc:
      f.raw.len = f.fd ? static_cast<std::uint8_t>(f.raw.len > 8 ? f.raw.len - 4 : f.raw.len - 1)
                       : static_cast<std::uint8_t>(f.raw.len - 1);
      return;
    case GarbageKind::kOutOfRange:
      for (const protocol::FieldSpec& field : spec.fields) {
        const protocol::RawRange r = protocol::raw_range(field);
        if (r.max >= type_max(field.type)) continue;
        const std::uint64_t raw = static_cast<std::uint64_t>(r.max + 1);
        for (int i = 0; i < type_bytes(field.type); ++i) f.raw.data[field.byte_offset + i] = static_cast<std::uint8_t>(raw >> (8 * i));
        return;
      }
      return;
    case GarbageKind::kFrozenCounter:
      for (const protocol::FieldSpec& field : spec.fields)
        if (std::strcmp(field.name, "counter") == 0) f.raw.data[field.byte_offset] = frozen_counter;
      return;
    case GarbageKind::kNone:
    case GarbageKind::kRandom: return;
  }
}

}  // namespace strider::plant
