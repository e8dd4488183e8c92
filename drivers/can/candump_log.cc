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
  // Digits only, and at most 10 of them for the seconds: the timestamp must fit int64 ns
  // (9.2e9 s, year 2262), so that no sign, space or overflow gets through strtoll.
  const auto all_digits = [](const std::string& t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
  };
  const std::string secs = line.substr(1, dot - 1);
  if (!all_digits(secs) || secs.size() > 10) return fail(error, "bad timestamp seconds (expected 1 to 10 digits)");
  if (!all_digits(frac)) return fail(error, "bad timestamp microseconds");
  const long long sec = std::strtoll(secs.c_str(), nullptr, 10);
  const long long usec = std::strtoll(frac.c_str(), nullptr, 10);
  if (sec > 9000000000LL) return fail(error, "timestamp seconds past 9e9 (int64 ns)");
  out.timestamp_ns = (sec * 1000000LL + usec) * 1000LL;
  p = close + 1;
  while (p < line.size() && line[p] == ' ') ++p;
  const std::size_t sp = line.find(' ', p);
  if (sp == std::string::npos) return fail(error, "expected interface name and frame");
  out.iface = line.substr(p, sp - p);
  // A Linux interface name: 1 to 15 (IFNAMSIZ - 1) printable characters, no '/' or ':'.
  if (out.iface.empty() || out.iface.size() > 15) return fail(error, "expected an interface name of 1 to 15 characters");
  for (const char ch : out.iface)
    if (!std::isgraph(static_cast<unsigned char>(ch)) || ch == '/' || ch == ':')
      return fail(error, "interface name with a control, space, '/' or ':' character");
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
    // candump -L writes a 29-bit id, or an error frame's class with CAN_ERR_FLAG; the RTR and
    // EFF flag bits are never part of the digits (a remote frame is "ID#R").
    if (id & CAN_ERR_FLAG) {
      if (id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) return fail(error, "error-frame id with EFF or RTR flag bits");
    } else if (id > CAN_EFF_MASK) {
      return fail(error, "extended id above 0x1FFFFFFF");
    } else {
      id |= CAN_EFF_FLAG;
    }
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
