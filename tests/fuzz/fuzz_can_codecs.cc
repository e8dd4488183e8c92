// libFuzzer target: CAN frame decoders. Input: byte 0 = flags (bit 0: CAN FD, bits 1-2: id
// near one of strider's COB-ID bases or raw), bytes 1-4 = id, byte 5 = DLC byte, the rest =
// payload. Every decoder must accept or reject without reading past the payload (ASan) and
// whatever it accepts must be within the protocol's ranges (decode_all).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "tests/fuzz/decode_all.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 6) return 0;
  strider::can::CanFrame f;
  f.fd = (data[0] & 1) != 0;
  uint32_t id = 0;
  std::memcpy(&id, data + 1, 4);
  static const uint32_t kBases[] = {0x000, 0x080, 0x180, 0x200, 0x700};
  const unsigned mode = (data[0] >> 1) & 3;
  f.raw.can_id = mode == 3 ? id : kBases[id % 5] + ((id >> 8) & 0x7F);
  f.raw.len = data[5];
  const size_t n = size - 6 < sizeof(f.raw.data) ? size - 6 : sizeof(f.raw.data);
  std::memcpy(f.raw.data, data + 6, n);
  strider::fuzz::decode_all(f, [](const char* what) { FUZZ_CHECK(false, what); });
  return 0;
}
