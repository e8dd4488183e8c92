#include "drivers/protocol/field_codec.h"

#include <cmath>
#include <cstring>

namespace strider::protocol {
namespace {

int type_bytes(FieldType t) {
  switch (t) {
    case FieldType::kU8: return 1;
    case FieldType::kU16:
    case FieldType::kI16: return 2;
    case FieldType::kU32:
    case FieldType::kI32: return 4;
  }
  return 0;
}

RawRange type_range(FieldType t) {
  switch (t) {
    case FieldType::kU8: return {0, 255};
    case FieldType::kU16: return {0, 65535};
    case FieldType::kI16: return {-32768, 32767};
    case FieldType::kU32: return {0, 4294967295LL};
    case FieldType::kI32: return {-2147483648LL, 2147483647LL};
  }
  return {0, 0};
}

}  // namespace

RawRange raw_range(const FieldSpec& f) {
  // A tiny relative slack keeps e.g. 1.0 / (1/32767) = 32767 from rounding down to 32766.
  constexpr double kSlack = 1e-9;
  const RawRange t = type_range(f.type);
  const double lo = std::ceil((f.min - f.offset) / f.scale - kSlack);
  const double hi = std::floor((f.max - f.offset) / f.scale + kSlack);
  RawRange r{static_cast<int64_t>(lo), static_cast<int64_t>(hi)};
  if (r.min < t.min) r.min = t.min;
  if (r.max > t.max) r.max = t.max;
  return r;
}

CodecError put_field(const FieldSpec& f, double phys, uint8_t* data) {
  if (!std::isfinite(phys)) return CodecError::kNotFinite;
  const RawRange r = raw_range(f);
  const double raw_d = std::nearbyint((phys - f.offset) / f.scale);
  CodecError status = CodecError::kOk;
  int64_t raw;
  if (raw_d < static_cast<double>(r.min)) {
    raw = r.min;
    status = CodecError::kOutOfRange;
  } else if (raw_d > static_cast<double>(r.max)) {
    raw = r.max;
    status = CodecError::kOutOfRange;
  } else {
    raw = static_cast<int64_t>(raw_d);
  }
  const uint64_t u = static_cast<uint64_t>(raw);
  for (int i = 0; i < type_bytes(f.type); ++i) data[f.byte_offset + i] = static_cast<uint8_t>(u >> (8 * i));
  return status;
}

int64_t get_raw(const FieldSpec& f, const uint8_t* data) {
  uint64_t u = 0;
  const int n = type_bytes(f.type);
  for (int i = 0; i < n; ++i) u |= static_cast<uint64_t>(data[f.byte_offset + i]) << (8 * i);
  switch (f.type) {
    case FieldType::kI16: return static_cast<int16_t>(static_cast<uint16_t>(u));
    case FieldType::kI32: return static_cast<int32_t>(static_cast<uint32_t>(u));
    default: return static_cast<int64_t>(u);
  }
}

CodecError get_field(const FieldSpec& f, const uint8_t* data, double& phys) {
  const int64_t raw = get_raw(f, data);
  const RawRange r = raw_range(f);
  if (raw < r.min || raw > r.max) return CodecError::kOutOfRange;
  phys = static_cast<double>(raw) * f.scale + f.offset;
  return CodecError::kOk;
}

CodecError check_frame(const can::CanFrame& f, const FrameSpec& spec, uint8_t node_or_group) {
  if (f.is_error() || f.is_rtr() || f.is_extended()) return CodecError::kWrongFormat;
  const uint32_t id = f.id();
  const uint32_t want = cob_id(spec, node_or_group);
  if (id != want) {
    // Same function code (base + 1..127) but another node: wrong node, else wrong frame kind.
    const bool same_function = spec.addressing != Addressing::kFixed && id > spec.cob_base && id <= spec.cob_base + 127u;
    return same_function ? CodecError::kWrongNode : CodecError::kWrongId;
  }
  if (f.fd != spec.fd) return CodecError::kWrongFormat;
  if (f.raw.len != spec.len) return CodecError::kWrongDlc;
  return CodecError::kOk;
}

void init_frame(const FrameSpec& spec, uint8_t node_or_group, can::CanFrame& out) {
  std::memset(&out.raw, 0, sizeof(out.raw));
  out.raw.can_id = cob_id(spec, node_or_group);
  out.raw.len = spec.len;
  out.fd = spec.fd;
  out.raw.flags = spec.fd ? CANFD_BRS : 0;
  out.timestamp_ns = 0;
}

CodecError put_fields(const FrameSpec& spec, const double* values, can::CanFrame& out) {
  CodecError worst = CodecError::kOk;
  for (std::size_t i = 0; i < spec.fields.size(); ++i) {
    const CodecError e = put_field(spec.fields[i], values[i], out.raw.data);
    if (e == CodecError::kNotFinite) return e;
    if (e != CodecError::kOk) worst = e;
  }
  return worst;
}

CodecError get_fields(const can::CanFrame& f, const FrameSpec& spec, uint8_t node_or_group, double* values) {
  const CodecError e = check_frame(f, spec, node_or_group);
  if (e != CodecError::kOk) return e;
  for (std::size_t i = 0; i < spec.fields.size(); ++i) {
    const CodecError fe = get_field(spec.fields[i], f.raw.data, values[i]);
    if (fe != CodecError::kOk) return fe;
  }
  return CodecError::kOk;
}

}  // namespace strider::protocol
