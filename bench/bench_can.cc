// CAN layer costs: codec encode / decode of the 1 kHz frames and one-way frame latency over
// the virtual bus (hub process, emulation off) between two nodes of this process.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <string>

#include "drivers/can/open_can_bus.h"
#include "drivers/protocol/codecs.h"

namespace {

using namespace strider;

void BM_EncodeDecodeValveFeedback(benchmark::State& state) {
  protocol::ValveFeedback v;
  v.pos_rad = 0.3;
  v.p_A_Pa = 12e6;
  can::CanFrame f;
  for (auto _ : state) {
    v.counter = protocol::next_counter(v.counter);
    protocol::encode(v, 0x11, f);
    benchmark::DoNotOptimize(protocol::decode(f, 0x11, v));
  }
}
BENCHMARK(BM_EncodeDecodeValveFeedback);

void BM_EncodeDecodeLegCommand(benchmark::State& state) {
  protocol::LegCommand c;
  can::CanFrame f;
  for (auto _ : state) {
    protocol::encode(c, 0x10, f);
    benchmark::DoNotOptimize(protocol::decode(f, 0x10, c));
  }
}
BENCHMARK(BM_EncodeDecodeLegCommand);

// Send on node A, receive on node B: socket write, hub wake-up and fan-out, socket read.
void BM_VirtualBusOneWayLatency(benchmark::State& state) {
  const std::string uri = "virtual:bench" + std::to_string(::getpid()) + "?bitrate=0";
  auto a = can::open_can_bus(uri);
  auto b = can::open_can_bus(uri);
  uint8_t d[16] = {};
  const can::CanFrame out = can::make_frame(0x191, d, 16, true);
  can::CanFrame in;
  for (auto _ : state) {
    a->send(out);
    if (b->receive(in, 1000000000LL) != can::CanStatus::kOk) state.SkipWithError("frame lost");
  }
}
BENCHMARK(BM_VirtualBusOneWayLatency)->UseRealTime();

// A 1 kHz servo cycle on one leg bus: SYNC out, 5 feedback frames back, leg command out.
// Arg 0: the device sends the 5 frames one by one; 1: in one send_batch (as strider-plant).
void BM_VirtualBusServoCycle(benchmark::State& state) {
  const bool batched = state.range(0) != 0;
  const std::string uri = "virtual:benchcyc" + std::to_string(::getpid()) + "?bitrate=0";
  auto ctl = can::open_can_bus(uri);
  auto dev = can::open_can_bus(uri);
  uint8_t d[32] = {};
  const can::CanFrame sync = can::make_frame(0x080, d, 1, false);
  const can::CanFrame fb = can::make_frame(0x191, d, 16, true);
  const can::CanFrame cmd = can::make_frame(0x210, d, 32, true);
  const can::CanFrame fbs[5] = {fb, fb, fb, fb, fb};
  can::CanStatus status[5];
  can::CanFrame in;
  for (auto _ : state) {
    ctl->send(sync);
    dev->receive(in, 1000000000LL);
    if (batched) dev->send_batch(fbs, status);
    else
      for (int i = 0; i < 5; ++i) dev->send(fb);
    for (int i = 0; i < 5; ++i) ctl->receive(in, 1000000000LL);
    ctl->send(cmd);
    dev->receive(in, 1000000000LL);
  }
}
BENCHMARK(BM_VirtualBusServoCycle)->Arg(0)->Arg(1)->UseRealTime();

}  // namespace
