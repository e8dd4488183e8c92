// Worst-case bus load of the strider schedule from the codec table and config/can/can_map.yaml:
// every bus must stay under 60 %. Frame bit counts are checked against the classic-CAN
// worst-case formula of Davis et al. (2007) and against hand counts for CAN FD.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "drivers/can/frame_timing.h"
#include "drivers/protocol/bus_load.h"
#include "tests/support/test_paths.h"

namespace strider::protocol {
namespace {

TEST(BusLoad, ClassicFrameBitsMatchTheWorstCaseFormula) {
  // Davis, Burns, Bril, Lukkien: C = (55 + 10 n) bit times for 11-bit ids, i.e.
  // 8n + 47 + floor((34 + 8n - 1) / 4) including the 3-bit intermission.
  for (unsigned n = 0; n <= 8; ++n) {
    const double expected = 8.0 * n + 47.0 + std::floor((34.0 + 8.0 * n - 1.0) / 4.0);
    const can::FrameBits b = can::frame_bits(false, false, n);
    EXPECT_EQ(b.nominal_bits, expected) << n;
    EXPECT_EQ(b.data_bits, 0.0);
  }
  EXPECT_EQ(can::frame_bits(false, false, 8).nominal_bits, 135.0);  // the textbook 8-byte value
}

TEST(BusLoad, FdFrameBitsMatchHandCount) {
  // 16 bytes, 11-bit id, BRS: nominal 17 arbitration + 4 stuff + 12 tail = 33 bits; data phase
  // ESI+DLC+data = 133 bits + 33 stuff, stuff count 4, CRC-17 with 6 fixed stuff bits, CRC
  // delimiter 1 = 194 bits.
  const can::FrameBits b16 = can::frame_bits(true, true, 16);
  EXPECT_EQ(b16.nominal_bits, 33.0);
  EXPECT_EQ(b16.data_bits, 194.0);
  // 32 bytes: 261 + 65 stuff + 4 + CRC-21 + 7 fixed + 1 = 359.
  EXPECT_EQ(can::frame_bits(true, true, 32).data_bits, 359.0);
  // At 1 / 5 Mbit/s the 16-byte feedback PDO takes 33 us + 38.8 us.
  EXPECT_EQ(can::frame_time_ns(b16, 1e6, 5e6), 71800);
}

TEST(BusLoad, EveryBusUnderSixtyPercent) {
  const CanMap map = load_can_map(test::source_path("config/can/can_map.yaml"));
  const std::vector<BusLoad> loads = compute_bus_load(map);
  ASSERT_EQ(loads.size(), map.buses.size());
  for (const BusLoad& bl : loads) {
    // Recompute independently of compute_bus_load: the cyclic SYNC/commands/feedback and the
    // budgeted event frames, straight from the table.
    double total = 0;
    auto add = [&](FrameKind k) {
      const FrameSpec& s = frame_spec(k);
      total += static_cast<double>(can::frame_time_ns(can::frame_bits(s.fd, s.fd, s.len), bl.bitrate, bl.dbitrate)) *
               1e-9 * (1e6 / s.period_us);
    };
    const int b = map.find_bus(bl.bus);
    add(FrameKind::kSync);
    add(FrameKind::kNmt);
    add(FrameKind::kHeartbeat);
    for (const LegSpec& leg : map.legs)
      if (leg.bus == b) add(FrameKind::kLegCommand);
    for (const NodeSpec& n : map.nodes) {
      if (n.bus != b) continue;
      add(feedback_kind(n.kind));
      add(FrameKind::kHeartbeat);
      add(FrameKind::kEmcy);
    }
    EXPECT_NEAR(bl.total, total, 1e-12) << bl.bus;
    std::printf("bus %-10s %.0f/%.0f bit/s: worst-case load %.1f %% (%zu frame streams)\n", bl.bus.c_str(), bl.bitrate,
                bl.dbitrate, 100.0 * bl.total, bl.items.size());
    EXPECT_LT(bl.total, 0.60) << bl.bus;
  }
}

// The check can fail: all nodes on one bus at the same bitrates are far over the limit.
TEST(BusLoad, OneSharedBusWouldBeOverloaded) {
  CanMap map = load_can_map(test::source_path("config/can/can_map.yaml"));
  for (NodeSpec& n : map.nodes) n.bus = 0;
  for (LegSpec& l : map.legs) l.bus = 0;
  map.buses.resize(1);
  const std::vector<BusLoad> loads = compute_bus_load(map);
  EXPECT_GT(loads[0].total, 0.60);
}

}  // namespace
}  // namespace strider::protocol
