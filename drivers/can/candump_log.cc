#include "drivers/can/candump_log.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace strider::can {
namespace {

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

bool fail(std::string* error, const std::string& why) {
  if (error != nullptr) *error = why;
  return false;
}

}  // namespace

std::string format_candump_line(const CanFrame& f, const std::string& iface) {
  char buf[256];
  const int64_t us = f.timestamp_ns / 1000;
  int n = std::snprintf(buf, sizeof(buf), "(%010lld.%06lld) %s ", static_cast<long long>(us / 1000000),
                        static_cast<long long>(us % 1000000), iface.c_str());
  std::string s(buf, static_cast<std::size_t>(n));
  const uint32_t id = f.raw.can_id;
  if (id & (CAN_EFF_FLAG | CAN_ERR_FLAG)) n = std::snprintf(buf, sizeof(buf), "%08X", id & (CAN_EFF_MASK | CAN_ERR_FLAG));
  else n = std::snprintf(buf, sizeof(buf), "%03X", id & CAN_SFF_MASK);
  s.append(buf, static_cast<std::size_t>(n));
  if (f.fd) {
    n = std::snprintf(buf, sizeof(buf), "##%X", f.raw.flags & 0x0F);
    s.append(buf, static_cast<std::size_t>(n));
  } else {
    s += '#';
    if (id & CAN_RTR_FLAG) {
      s += 'R';
      return s;
    }
  }
  for (unsigned i = 0; i < f.raw.len; ++i) {
    std::snprintf(buf, sizeof(buf), "%02X", f.raw.data[i]);
    s.append(buf, 2);
  }
  return s;
}

bool parse_candump_line(const std::string& line, CandumpRecord& out, std::string* error) {
  out = CandumpRecord{};
  std::size_t p = 0;
  if (line.empty() || line[0] != '(') return fail(error, "expected '(' timestamp");
  const std::size_t close = line.find(')');
  const std::size_t dot = line.find('.');
  if (close == std::string::npos || dot == std::string::npos || dot > close) return fail(error, "expected (SECONDS.MICROS)");
  const std::string frac = line.substr(dot + 1, close - dot - 1);
  if (frac.size() != 6) return fail(error, "expected 6 fractional digits in the timestamp");
  char* end = nullptr;
  const long long sec = std::strtoll(line.c_str() + 1, &end, 10);
  if (end != line.c_str() + dot) return fail(error, "bad timestamp seconds");
  const long long usec = std::strtoll(frac.c_str(), &end, 10);
  if (*end != '\0') return fail(error, "bad timestamp microseconds");
  out.timestamp_ns = (sec * 1000000LL + usec) * 1000LL;
  p = close + 1;
  while (p < line.size() && line[p] == ' ') ++p;
  const std::size_t sp = line.find(' ', p);
  if (sp == std::string::npos) return fail(error, "expected interface name and frame");
  out.iface = line.substr(p, sp - p);
  p = sp + 1;
  const std::size_t hash = line.find('#', p);
  if (hash == std::string::npos) return fail(error, "expected ID#DATA");
  const std::size_t id_len = hash - p;
  if (id_len != 3 && id_len != 8) return fail(error, "expected a 3 or 8 hex digit id");
  uint32_t id = 0;
  for (std::size_t i = p; i < hash; ++i) {
    const int h = hex(line[i]);
    if (h < 0) return fail(error, "bad hex digit in id");
    id = id << 4 | static_cast<uint32_t>(h);
  }
  if (id_len == 8) {
    if (!(id & CAN_ERR_FLAG)) id |= CAN_EFF_FLAG;
  } else if (id > CAN_SFF_MASK) {
    return fail(error, "standard id above 0x7FF");
  }
  CanFrame& f = out.frame;
  f.raw.can_id = id;
  f.timestamp_ns = out.timestamp_ns;
  p = hash + 1;
  std::size_t data_end = line.size();
  while (data_end > p && std::isspace(static_cast<unsigned char>(line[data_end - 1]))) --data_end;
  if (p < data_end && line[p] == '#') {
    f.fd = true;
    if (p + 1 >= data_end || hex(line[p + 1]) < 0) return fail(error, "expected FD flags digit after ##");
    f.raw.flags = static_cast<uint8_t>(hex(line[p + 1]));
    p += 2;
  } else if (p < data_end && (line[p] == 'R' || line[p] == 'r')) {
    f.raw.can_id |= CAN_RTR_FLAG;
    return true;
  }
  const std::size_t digits = data_end - p;
  if (digits % 2 != 0) return fail(error, "odd number of data hex digits");
  const std::size_t len = digits / 2;
  if (!valid_payload_len(f.fd, static_cast<unsigned>(len))) return fail(error, "invalid payload length");
  for (std::size_t i = 0; i < len; ++i) {
    const int hi = hex(line[p + 2 * i]), lo = hex(line[p + 2 * i + 1]);
    if (hi < 0 || lo < 0) return fail(error, "bad hex digit in data");
    f.raw.data[i] = static_cast<uint8_t>(hi << 4 | lo);
  }
  f.raw.len = static_cast<uint8_t>(len);
  return true;
}

}  // namespace strider::can
