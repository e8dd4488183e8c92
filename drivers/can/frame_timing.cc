#include "drivers/can/frame_timing.h"

#include <cmath>

namespace strider::can {
namespace {
double floor_div4(double x) { return std::floor(x / 4.0); }
}  // namespace

FrameBits frame_bits(bool fd, bool brs, unsigned len, bool extended_id) {
  const double n = len;
  if (!fd) {
    // SOF + ID(11) + RTR + IDE + r0 + DLC(4) + data + CRC(15); worst case a stuff bit after
    // every 4 bits following the first 5 equal ones.
    const double stuffable = (extended_id ? 54.0 : 34.0) + 8.0 * n;
    return {stuffable + floor_div4(stuffable - 1.0) + 13.0, 0.0};
  }
  // Arbitration: SOF + ID(11) + RRS + IDE + FDF + res + BRS (+ SRR, 18 id bits for 29-bit ids).
  // Stuffing bounded separately per rate region (over-counts by at most one bit).
  const double arb = extended_id ? 36.0 : 17.0;
  const double arb_stuffed = arb + floor_div4(arb - 1.0);
  const double dyn = 5.0 + 8.0 * n;  // ESI + DLC(4) + data
  const double dyn_stuffed = dyn + floor_div4(dyn);
  const double crc = len > 16 ? 21.0 : 17.0;
  const double fixed_stuff = floor_div4(4.0 + crc + 3.0);  // ceil((stuff count + crc) / 4)
  const double data_phase = dyn_stuffed + 4.0 + crc + fixed_stuff + 1.0;  // + CRC delimiter
  const double tail = 12.0;  // ACK slot + delimiter, EOF(7), intermission(3)
  if (!brs) return {arb_stuffed + data_phase + tail, 0.0};
  return {arb_stuffed + tail, data_phase};
}

int64_t frame_time_ns(const FrameBits& b, double bitrate, double dbitrate) {
  if (bitrate <= 0) return 0;
  const double data_rate = dbitrate > 0 ? dbitrate : bitrate;
  const double s = b.nominal_bits / bitrate + b.data_bits / data_rate;
  return static_cast<int64_t>(std::llround(s * 1e9));
}

}  // namespace strider::can
