#include "tests/daemon/telemetry/test_patterns.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

#include "daemon/telemetry/bounded_string.h"

namespace strider::dds::test {
namespace {

// Special values cycled through one field: signed zero, denormal, extremes, a long mantissa.
double special(int i) {
  constexpr double kValues[] = {-0.0, std::numeric_limits<double>::denorm_min(), -1.7976931348623157e308,
                                0.1, 1.0 / 3.0, -2.5};
  return kValues[i % 6];
}

void diff_double(std::string& out, const char* name, double a, double b) {
  if (std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b))
    out += std::string(name) + ": " + std::to_string(a) + " != " + std::to_string(b) + "; ";
}

template <std::size_t N>
void diff_text(std::string& out, const char* name, const char (&a)[N], const char (&b)[N]) {
  if (bounded_view(a) != bounded_view(b))
    out += std::string(name) + ": '" + std::string(bounded_view(a)) + "' != '" + std::string(bounded_view(b)) + "'; ";
}

}  // namespace

OperatorCommandMsg command_pattern(const std::string& sender, int i) {
  OperatorCommandMsg c;
  c.seq = static_cast<std::uint32_t>(i);
  copy_bounded(c.sender_id, sender);
  c.vx_mps = 0.01 * i - 0.3;
  c.vy_mps = special(i);
  c.wz_radps = std::nextafter(0.5, 1.0) * i;
  c.mode = static_cast<CommandMode>(i % 4);
  c.t_apply_s = (i % 5 == 0) ? -1.0 : 0.002 * i;
  c.deadline_s = (i % 3 == 0) ? 0.0 : 0.25;
  return c;
}

FaultEventMsg fault_pattern(const std::string& source, int i) {
  FaultEventMsg f;
  f.t_s = 0.001 * i + 1.0 / 7.0;
  copy_bounded(f.source, source);
  f.code = 0x1000u + static_cast<std::uint32_t>(i);
  f.active = (i % 2) == 0;
  copy_bounded(f.text, "fault " + std::to_string(i) + ": chamber pressure sensor out of range (A side)");
  return f;
}

std::string compare(const OperatorCommandMsg& expected, const OperatorCommandMsg& got) {
  std::string d;
  if (expected.seq != got.seq) d += "seq: " + std::to_string(expected.seq) + " != " + std::to_string(got.seq) + "; ";
  diff_text(d, "sender_id", expected.sender_id, got.sender_id);
  diff_double(d, "vx_mps", expected.vx_mps, got.vx_mps);
  diff_double(d, "vy_mps", expected.vy_mps, got.vy_mps);
  diff_double(d, "wz_radps", expected.wz_radps, got.wz_radps);
  if (expected.mode != got.mode) d += "mode differs; ";
  diff_double(d, "t_apply_s", expected.t_apply_s, got.t_apply_s);
  diff_double(d, "deadline_s", expected.deadline_s, got.deadline_s);
  return d;
}

std::string compare(const FaultEventMsg& expected, const FaultEventMsg& got) {
  std::string d;
  diff_double(d, "t_s", expected.t_s, got.t_s);
  diff_text(d, "source", expected.source, got.source);
  if (expected.code != got.code) d += "code: " + std::to_string(expected.code) + " != " + std::to_string(got.code) + "; ";
  if (expected.active != got.active) d += "active differs; ";
  diff_text(d, "text", expected.text, got.text);
  return d;
}

}  // namespace strider::dds::test
