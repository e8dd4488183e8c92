// libFuzzer target: the candump log reader (drivers/can/candump_log.h). Any line is accepted
// or rejected with a reason, never crashes; an accepted line formats back to a line that
// parses to the same frame (id, format, length and payload).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "drivers/can/candump_log.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  strider::can::CandumpRecord rec;
  std::string why;
  if (!strider::can::parse_candump_line(line, rec, &why)) {
    FUZZ_CHECK(!why.empty(), "a rejected line must come with a reason");
    return 0;
  }
  const std::string again = strider::can::format_candump_line(rec.frame, rec.iface.empty() ? "can0" : rec.iface);
  strider::can::CandumpRecord back;
  FUZZ_CHECK(strider::can::parse_candump_line(again, back, &why), "a formatted line must parse");
  FUZZ_CHECK(back.frame.raw.can_id == rec.frame.raw.can_id && back.frame.fd == rec.frame.fd &&
                 back.frame.raw.len == rec.frame.raw.len,
             "id, format and length survive format + parse");
  FUZZ_CHECK(std::memcmp(back.frame.raw.data, rec.frame.raw.data, rec.frame.raw.len <= 64 ? rec.frame.raw.len : 64) == 0,
             "payload survives format + parse");
  return 0;
}
