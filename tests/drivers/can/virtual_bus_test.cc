// The virtual CAN bus across processes (fork): delivery to every other node, per-sender
// order, receive-own, filters, every fault kind, bitrate emulation, queue overflow, node
// and hub death, batched sends and deliveries, and an allocation-free send / receive path.
#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <signal.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/frame_timing.h"
#include "drivers/can/open_can_bus.h"
#include "drivers/can/virtual/virtual_can_bus.h"
#include "tests/support/alloc_counter.h"

namespace strider::can {
namespace {

constexpr int64_t kSecond = 1000000000LL;

int64_t mono_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * kSecond + ts.tv_nsec;
}

// A bus name unique to this test process and test, so parallel ctest runs never share a hub.
std::string uri(const std::string& tag, const std::string& query = "bitrate=0") {
  return "virtual:t" + std::to_string(::getpid()) + "-" + tag + (query.empty() ? "" : "?" + query);
}

CanFrame frame(uint32_t id, uint32_t value, unsigned len = 4) {
  uint8_t d[8] = {};
  std::memcpy(d, &value, sizeof(value));
  return make_frame(id, d, len, false);
}
uint32_t value_of(const CanFrame& f) {
  uint32_t v = 0;
  std::memcpy(&v, f.raw.data, sizeof(v));
  return v;
}

// Runs fn in a child process; returns its pid. The child opens its own bus (never the parent's).
template <typename Fn>
pid_t run_child(Fn fn) {
  const pid_t pid = ::fork();
  if (pid == 0) _exit(fn());
  return pid;
}
int wait_child(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 100 + WTERMSIG(st);
}

TEST(VirtualBus, TwoProcessesEchoInOrder) {
  const std::string u = uri("echo");
  auto bus = open_can_bus(u);
  const pid_t child = run_child([&] {
    auto b = open_can_bus(u);
    b->set_filters(std::vector<CanFilter>{{0x100, 0x7FF, false}});
    if (b->send(frame(0x7FF, 0)) != CanStatus::kOk) return 3;  // on the bus
    for (int i = 0; i < 200; ++i) {
      CanFrame f;
      if (b->receive(f, 5 * kSecond) != CanStatus::kOk) return 1;
      if (b->send(frame(0x200, value_of(f))) != CanStatus::kOk) return 2;
    }
    return 0;
  });
  CanFrame f;
  ASSERT_EQ(bus->receive(f, 5 * kSecond), CanStatus::kOk);
  ASSERT_EQ(f.id(), 0x7FFu);
  for (uint32_t i = 0; i < 200; ++i) {
    ASSERT_EQ(bus->send(frame(0x100, i)), CanStatus::kOk);
    ASSERT_EQ(bus->receive(f, 5 * kSecond), CanStatus::kOk) << i;
    EXPECT_EQ(f.id(), 0x200u);
    EXPECT_EQ(value_of(f), i);  // per-sender order and content preserved
    EXPECT_GT(f.timestamp_ns, 0);
  }
  EXPECT_EQ(wait_child(child), 0);
}

TEST(VirtualBus, ThreeProcessesEveryFrameReachesEveryOtherNode) {
  const std::string u = uri("three");
  auto bus = open_can_bus(u);
  constexpr int kN = 300;
  // Child A counts B's frames and sends its own; child B sends only. Both start on a GO frame.
  int pipe_fd[2];
  ASSERT_EQ(::pipe(pipe_fd), 0);
  auto sender = [&](uint32_t id, bool count_other) {
    auto b = open_can_bus(u);
    char c = 'r';
    if (::write(pipe_fd[1], &c, 1) != 1) return 9;
    CanFrame f;
    while (b->receive(f, 5 * kSecond) == CanStatus::kOk && f.id() != 0x001) {}
    int other = 0;
    for (uint32_t i = 0; i < kN; ++i) {
      while (b->send(frame(id, i)) == CanStatus::kNoBuffer) ::usleep(100);
      while (count_other && b->poll(f) == CanStatus::kOk)
        if (f.id() == 0x302) ++other;
    }
    while (count_other && other < kN && b->receive(f, 5 * kSecond) == CanStatus::kOk)
      if (f.id() == 0x302) ++other;
    return count_other && other != kN ? 3 : 0;
  };
  const pid_t a = run_child([&] { return sender(0x301, true); });
  const pid_t b = run_child([&] { return sender(0x302, false); });
  char c;
  ASSERT_EQ(::read(pipe_fd[0], &c, 1), 1);
  ASSERT_EQ(::read(pipe_fd[0], &c, 1), 1);
  ASSERT_EQ(bus->send(frame(0x001, 0)), CanStatus::kOk);
  uint32_t next[2] = {0, 0};
  CanFrame f;
  while (next[0] < kN || next[1] < kN) {
    ASSERT_EQ(bus->receive(f, 5 * kSecond), CanStatus::kOk) << next[0] << " " << next[1];
    const int s = f.id() == 0x301 ? 0 : 1;
    EXPECT_EQ(value_of(f), next[s]) << "sender " << s;  // each sender's frames arrive in order
    next[s] = value_of(f) + 1;
  }
  EXPECT_EQ(wait_child(a), 0);
  EXPECT_EQ(wait_child(b), 0);
  ::close(pipe_fd[0]);
  ::close(pipe_fd[1]);
}

// Lockstep: SYNC, then every device reply before the next SYNC. With the devices in one
// process (as the plant emulates them) the reply order is the send order in every cycle, also
// with bitrate emulation on (arbitration only reorders frames of different senders).
// The plant answers one bus's SYNC either frame by frame or with one send_batch: same order.
class LockstepReplyOrder : public ::testing::TestWithParam<bool> {};

TEST_P(LockstepReplyOrder, IsDeterministic) {
  const bool batched = GetParam();
  const std::string u = uri(batched ? "lockstep-batch" : "lockstep", "bitrate=1000000&dbitrate=5000000");
  auto ctl = open_can_bus(u);
  const uint32_t replies[] = {0x195, 0x191, 0x194, 0x192, 0x193, 0x715};  // deliberately not id-sorted
  const pid_t plant = run_child([&] {
    auto b = open_can_bus(u);
    b->send(frame(0x7FF, 0));  // ready
    CanFrame f;
    std::vector<CanFrame> out;
    std::vector<CanStatus> status(std::size(replies));
    for (int cycle = 0; cycle < 100; ++cycle) {
      do {
        if (b->receive(f, 5 * kSecond) != CanStatus::kOk) return 1;
      } while (f.id() != 0x080);
      out.clear();
      for (uint32_t id : replies) out.push_back(frame(id, value_of(f), 8));
      if (!batched) {
        for (const CanFrame& r : out) b->send(r);
      } else if (b->send_batch(out, status) != out.size()) {
        return 2;
      }
    }
    return 0;
  });
  CanFrame f;
  ASSERT_EQ(ctl->receive(f, 5 * kSecond), CanStatus::kOk);
  ASSERT_EQ(f.id(), 0x7FFu);
  for (uint32_t cycle = 0; cycle < 100; ++cycle) {
    ASSERT_EQ(ctl->send(frame(0x080, cycle, 1)), CanStatus::kOk);
    for (uint32_t id : replies) {
      ASSERT_EQ(ctl->receive(f, 5 * kSecond), CanStatus::kOk);
      EXPECT_EQ(f.id(), id) << "cycle " << cycle;
      EXPECT_EQ(f.raw.data[0], cycle & 0xFF);
    }
  }
  EXPECT_EQ(wait_child(plant), 0);
}

INSTANTIATE_TEST_SUITE_P(VirtualBus, LockstepReplyOrder, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "SendBatch" : "Send"; });

// A batch is transmitted as that many send()s: every frame, in order, to every other node
// (not back to the sender), each through the receiver's filters; more frames than one
// packet holds are split over several.
TEST(VirtualBus, SendBatchReachesEveryOtherNodeInOrderThroughFilters) {
  const std::string u = uri("batch");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  auto c = open_can_bus(u);
  ASSERT_EQ(c->set_filters(std::vector<CanFilter>{{0x180, 0x780, false}}), CanStatus::kOk);  // 0x180..0x1FF
  constexpr int kN = 2 * wire::kMaxBatchFrames + 5;
  std::vector<CanFrame> out;
  for (int i = 0; i < kN; ++i) out.push_back(frame(i % 2 == 0 ? 0x181 + i : 0x281 + i, static_cast<uint32_t>(i)));
  std::vector<CanStatus> status(kN, CanStatus::kIoError);
  ASSERT_EQ(a->send_batch(out, status), static_cast<std::size_t>(kN));
  for (CanStatus s : status) EXPECT_EQ(s, CanStatus::kOk);
  EXPECT_EQ(a->status().counters.tx_frames, static_cast<uint64_t>(kN));
  CanFrame f;
  for (int i = 0; i < kN; ++i) {
    ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk) << i;
    EXPECT_EQ(value_of(f), static_cast<uint32_t>(i));
    EXPECT_EQ(f.id(), out[i].id());
    EXPECT_GT(f.timestamp_ns, 0);
  }
  EXPECT_EQ(b->receive(f, 50000000), CanStatus::kTimeout);
  for (int i = 0; i < kN; i += 2) {
    ASSERT_EQ(c->receive(f, kSecond), CanStatus::kOk) << i;
    EXPECT_EQ(value_of(f), static_cast<uint32_t>(i));
  }
  EXPECT_EQ(c->receive(f, 50000000), CanStatus::kTimeout);
  EXPECT_EQ(c->status().counters.rx_frames, static_cast<uint64_t>((kN + 1) / 2));
  EXPECT_EQ(a->receive(f, 50000000), CanStatus::kTimeout);  // own frames not echoed
}

// Each frame of a batch gets send()'s own verdict: an invalid frame is refused alone, and a
// bus-off node refuses them all.
TEST(VirtualBus, SendBatchChecksEachFrame) {
  const std::string u = uri("batchcheck");
  auto a = open_can_bus(u + "&fd=0");
  auto b = open_can_bus(u);
  CanFrame fd_frame = frame(0x102, 2);
  fd_frame.fd = true;
  CanFrame long_frame = frame(0x103, 3);
  long_frame.raw.len = 12;  // not a classic length
  const std::vector<CanFrame> out = {frame(0x101, 1), fd_frame, long_frame, frame(0x104, 4)};
  std::vector<CanStatus> status(out.size());
  EXPECT_EQ(a->send_batch(out, status), 2u);
  EXPECT_EQ(status, (std::vector<CanStatus>{CanStatus::kOk, CanStatus::kInvalidFrame, CanStatus::kInvalidFrame, CanStatus::kOk}));
  CanFrame f;
  ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(value_of(f), 1u);
  ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(value_of(f), 4u);
  auto* va = dynamic_cast<VirtualCanBus*>(a.get());
  ASSERT_NE(va, nullptr);
  ASSERT_EQ(va->set_bus_off(true), CanStatus::kOk);
  while (a->poll(f) == CanStatus::kOk) {}  // the hub's bus-off notice
  ASSERT_EQ(a->status().state, BusState::kBusOff);
  EXPECT_EQ(a->send_batch({out.data(), 1}, status), 0u);
  EXPECT_EQ(status[0], CanStatus::kBusOff);
}

// Fault rules and the transmit queue act on each frame of a batch: a silencing rule removes
// its id only, and with slow bit timing a batch larger than the queue loses the excess,
// counted as no-buffer drops on the sender.
TEST(VirtualBus, SendBatchFramesMeetRulesAndQueueOneByOne) {
  {
    const std::string u = uri("batchrule");
    auto a = open_can_bus(u);
    auto b = open_can_bus(u);
    VirtualFaultRule silence;
    silence.enabled = silence.silent = true;
    silence.id = 0x192;
    silence.mask = 0x7FF;
    ASSERT_EQ(dynamic_cast<VirtualCanBus&>(*a).set_fault_rule(1, silence), CanStatus::kOk);
    const std::vector<CanFrame> out = {frame(0x191, 1), frame(0x192, 2), frame(0x193, 3)};
    std::vector<CanStatus> status(out.size());
    ASSERT_EQ(a->send_batch(out, status), 3u);  // accepted by the controller, not transmitted
    CanFrame f;
    ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
    EXPECT_EQ(f.id(), 0x191u);
    ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
    EXPECT_EQ(f.id(), 0x193u);
    EXPECT_EQ(b->receive(f, 50000000), CanStatus::kTimeout);
  }
  {
    const std::string u = uri("batchqueue", "bitrate=50000&txqueue=4");
    auto a = open_can_bus(u);
    auto b = open_can_bus(u);
    std::vector<CanFrame> out;
    for (uint32_t i = 0; i < 20; ++i) out.push_back(frame(0x200, i, 8));
    std::vector<CanStatus> status(out.size());
    ASSERT_EQ(a->send_batch(out, status), out.size());
    std::vector<uint32_t> got;
    CanFrame f;
    while (b->receive(f, 200000000) == CanStatus::kOk) got.push_back(value_of(f));
    ASSERT_GE(got.size(), 4u);   // the queue's 4 (one of them possibly already on the bus)
    ASSERT_LT(got.size(), 20u);  // 20 frames of ~2.2 ms each do not fit a 4-frame queue
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], i);  // the first ones, in order
    while (a->poll(f) == CanStatus::kOk) {}  // the hub's drop notices carry its totals
    EXPECT_EQ(a->status().counters.tx_no_buffer, 20u - got.size());
  }
}

// The hub hands a node everything delivered in one of its wakeups as one packet: after the
// first frame of a 5-frame batch the descriptor is quiet, the other 4 are already here.
TEST(VirtualBus, HubDeliversABurstInOnePacket) {
  const std::string u = uri("burst");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  std::vector<CanFrame> out;
  for (uint32_t i = 0; i < 5; ++i) out.push_back(frame(0x181 + i, i));
  std::vector<CanStatus> status(out.size());
  ASSERT_EQ(a->send_batch(out, status), out.size());
  pollfd p{b->native_handle(), POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 1000), 1);
  CanFrame f;
  ASSERT_EQ(b->poll(f), CanStatus::kOk);
  EXPECT_EQ(value_of(f), 0u);
  p.revents = 0;
  EXPECT_EQ(::poll(&p, 1, 50), 0);  // no second packet
  for (uint32_t i = 1; i < 5; ++i) {
    ASSERT_EQ(b->poll(f), CanStatus::kOk);
    EXPECT_EQ(value_of(f), i);
  }
  EXPECT_EQ(b->poll(f), CanStatus::kTimeout);
}

TEST(VirtualBus, ReceiveOwnIsOffByDefaultAndCanBeEnabled) {
  const std::string u = uri("own");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  CanFrame f;
  ASSERT_EQ(a->send(frame(0x123, 7)), CanStatus::kOk);
  ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(a->receive(f, 50000000), CanStatus::kTimeout);  // own frame not echoed
  ASSERT_EQ(a->set_receive_own(true), CanStatus::kOk);
  ASSERT_EQ(a->send(frame(0x124, 8)), CanStatus::kOk);
  ASSERT_EQ(a->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(f.id(), 0x124u);
  ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(f.id(), 0x124u);
}

TEST(VirtualBus, FiltersFollowSocketCanSemantics) {
  const std::string u = uri("filter");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  // TPDO1 range 0x181..0x1FF plus exactly 0x080; and an inverted filter on a third node.
  ASSERT_EQ(b->set_filters(std::vector<CanFilter>{{0x180, 0x780, false}, {0x080, 0x7FF, false}}), CanStatus::kOk);
  auto c = open_can_bus(u);
  ASSERT_EQ(c->set_filters(std::vector<CanFilter>{{0x080, 0x7FF, true}}), CanStatus::kOk);
  const uint32_t ids[] = {0x080, 0x181, 0x1FF, 0x200, 0x281, 0x700, 0x17F};
  for (uint32_t id : ids) ASSERT_EQ(a->send(frame(id, id)), CanStatus::kOk);
  std::vector<uint32_t> got_b, got_c;
  CanFrame f;
  while (b->receive(f, 100000000) == CanStatus::kOk) got_b.push_back(f.id());
  while (c->receive(f, 100000000) == CanStatus::kOk) got_c.push_back(f.id());
  EXPECT_EQ(got_b, (std::vector<uint32_t>{0x080, 0x181, 0x1FF}));
  EXPECT_EQ(got_c, (std::vector<uint32_t>{0x181, 0x1FF, 0x200, 0x281, 0x700, 0x17F}));
}

TEST(VirtualBus, DropProbability) {
  const std::string u = uri("drop", "bitrate=0&drop=0.3&seed=42");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  constexpr int kN = 2000;
  for (int i = 0; i < kN; ++i) {
    while (a->send(frame(0x100, static_cast<uint32_t>(i))) == CanStatus::kNoBuffer) ::usleep(100);
  }
  int got = 0;
  uint32_t last = 0;
  CanFrame f;
  while (b->receive(f, 200000000) == CanStatus::kOk) {
    if (got > 0) {
      EXPECT_GT(value_of(f), last);  // survivors stay in order
    }
    last = value_of(f);
    ++got;
  }
  EXPECT_EQ(b->status().counters.rx_overflow, 0u);  // nothing lost but by the fault
  // Binomial(2000, 0.7): sd = sqrt(2000 * 0.21) = 20.5; +-100 is about 5 sd.
  EXPECT_NEAR(got, 0.7 * kN, 100);
}

TEST(VirtualBus, CorruptFlipsExactlyOnePayloadBit) {
  const std::string u = uri("corrupt", "bitrate=0&corrupt=1");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  for (uint32_t i = 0; i < 100; ++i) {
    const CanFrame sent = frame(0x100, i * 2654435761u, 8);
    ASSERT_EQ(a->send(sent), CanStatus::kOk);
    CanFrame f;
    ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
    int diff = 0;
    for (int k = 0; k < 8; ++k) diff += __builtin_popcount(f.raw.data[k] ^ sent.raw.data[k]);
    EXPECT_EQ(diff, 1);
    EXPECT_EQ(f.id(), 0x100u);
  }
}

TEST(VirtualBus, DelayAddsLatencyAndKeepsOrder) {
  const std::string u = uri("delay", "bitrate=0&delay_us=3000");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  for (uint32_t i = 0; i < 20; ++i) {
    const int64_t t0 = mono_ns();
    ASSERT_EQ(a->send(frame(0x100, i)), CanStatus::kOk);
    CanFrame f;
    ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
    // The hub holds the frame 3 ms after its (zero) bit time; delivery can only be later.
    EXPECT_GE(mono_ns() - t0, 3000000);
    EXPECT_EQ(value_of(f), i);
  }
}

TEST(VirtualBus, SilencedNodeByRuleAndByUri) {
  const std::string u = uri("silent");
  auto ctl = open_can_bus(u);
  auto dev = open_can_bus(u);
  auto* vctl = dynamic_cast<VirtualCanBus*>(ctl.get());
  ASSERT_NE(vctl, nullptr);
  // Silence CANopen node 0x11: every COB-ID whose low 7 bits are 0x11.
  VirtualFaultRule r;
  r.enabled = true;
  r.id = 0x11;
  r.mask = 0x7F;
  r.silent = true;
  ASSERT_EQ(vctl->set_fault_rule(1, r), CanStatus::kOk);
  for (uint32_t id : {0x191u, 0x711u, 0x192u, 0x712u}) ASSERT_EQ(dev->send(frame(id, id)), CanStatus::kOk);
  std::vector<uint32_t> got;
  CanFrame f;
  while (ctl->receive(f, 100000000) == CanStatus::kOk) got.push_back(f.id());
  EXPECT_EQ(got, (std::vector<uint32_t>{0x192, 0x712}));
  // A node opened with silent=1 transmits nothing at all.
  auto mute = open_can_bus(u + "&silent=1");
  ASSERT_EQ(mute->send(frame(0x123, 1)), CanStatus::kOk);
  EXPECT_EQ(ctl->receive(f, 100000000), CanStatus::kTimeout);
}

TEST(VirtualBus, BusOffRefusesSendsReportsErrorFrameAndRecovers) {
  const std::string u = uri("busoff");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  ASSERT_EQ(a->set_error_mask(CAN_ERR_BUSOFF), CanStatus::kOk);
  auto* va = dynamic_cast<VirtualCanBus*>(a.get());
  ASSERT_EQ(va->set_bus_off(true), CanStatus::kOk);
  CanFrame f;
  ASSERT_EQ(a->receive(f, kSecond), CanStatus::kOk);
  EXPECT_TRUE(f.is_error());
  EXPECT_TRUE(f.raw.can_id & CAN_ERR_BUSOFF);
  EXPECT_EQ(a->status().state, BusState::kBusOff);
  EXPECT_EQ(a->status().counters.bus_off_events, 1u);
  EXPECT_EQ(a->send(frame(0x100, 1)), CanStatus::kBusOff);
  EXPECT_EQ(b->receive(f, 50000000), CanStatus::kTimeout);
  // The other node is unaffected.
  ASSERT_EQ(b->send(frame(0x101, 2)), CanStatus::kOk);
  ASSERT_EQ(a->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(f.id(), 0x101u);
  ASSERT_EQ(va->set_bus_off(false), CanStatus::kOk);
  EXPECT_EQ(a->status().state, BusState::kErrorActive);
  ASSERT_EQ(a->send(frame(0x100, 3)), CanStatus::kOk);
  ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(value_of(f), 3u);
  // busoff=1 in a URI starts that node bus-off.
  auto c = open_can_bus(u + "&busoff=1");
  EXPECT_EQ(c->send(frame(0x100, 4)), CanStatus::kBusOff);
}

// 125 kbit/s, classic 8-byte frames: 135 worst-case bits = 1.08 ms each. Sent back to back,
// they leave the bus one bit time apart.
TEST(VirtualBus, BitrateEmulationSpacesFramesByTheirBitTime) {
  const std::string u = uri("rate", "bitrate=125000");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  constexpr int kN = 80;
  const double bit_time_ns = static_cast<double>(frame_time_ns(frame_bits(false, false, 8), 125000, 125000));
  ASSERT_NEAR(bit_time_ns, 1.08e6, 1.0);
  const int64_t t_start = mono_ns();
  for (uint32_t i = 0; i < kN; ++i) ASSERT_EQ(a->send(frame(0x100, i, 8)), CanStatus::kOk);
  std::vector<double> arrival;
  std::vector<int64_t> stamp;
  CanFrame f;
  for (int i = 0; i < kN; ++i) {
    ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
    arrival.push_back(static_cast<double>(mono_ns() - t_start));
    stamp.push_back(f.timestamp_ns);
  }
  // Timestamps are the emulated end-of-frame times: one frame time apart (+-2 ns rounding) while
  // the hub has the next frame queued, never closer. A sender descheduled for more than a frame
  // time (the sanitizer stage on 2 busy cores) lets the bus go idle, and the next frame then
  // starts when it arrives: a longer gap, which the emulation must show. Most gaps are exact.
  int exact = 0;
  for (int i = 1; i < kN; ++i) {
    const double gap = static_cast<double>(stamp[i] - stamp[i - 1]);
    EXPECT_GE(gap, bit_time_ns - 2.0) << "frame " << i << " overlaps the one before";
    if (std::abs(gap - bit_time_ns) <= 2.0) ++exact;
  }
  EXPECT_GE(exact, (kN - 1) * 3 / 4) << "of " << kN - 1 << " gaps exactly one frame time";
  // Wall-clock arrivals: least-squares slope of arrival time over frame index. Scheduling
  // jitter of the hub and the receiver (up to a few ms when the 2 shared cores are busy) enters
  // each point once, so over 80 frames (86 ms) the slope error stays within a few percent;
  // allow 10 %. The hub schedules in emulated time, so wake-up lateness does not accumulate.
  double mi = 0, mt = 0;
  for (int i = 0; i < kN; ++i) {
    mi += i;
    mt += arrival[i];
  }
  mi /= kN;
  mt /= kN;
  double sit = 0, sii = 0;
  for (int i = 0; i < kN; ++i) {
    sit += (i - mi) * (arrival[i] - mt);
    sii += (i - mi) * (i - mi);
  }
  EXPECT_NEAR(sit / sii, bit_time_ns, 0.10 * bit_time_ns);
}

// An overloaded schedule: 64 frames into an 8-frame transmit queue at 125 kbit/s overflow;
// the drops are counted as ENOBUFS-like errors at the sender and delivered + dropped = sent.
TEST(VirtualBus, OverloadDropsAreCountedAsNoBuffer) {
  const std::string u = uri("overload", "bitrate=125000&txqueue=8");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  constexpr int kN = 64;
  for (uint32_t i = 0; i < kN; ++i) a->send(frame(0x100, i, 8));
  int got = 0;
  CanFrame f;
  while (b->receive(f, 200000000) == CanStatus::kOk) ++got;
  a->poll(f);  // takes in the hub's drop notices
  const uint64_t dropped = a->status().counters.tx_no_buffer;
  EXPECT_GT(dropped, 0u);
  EXPECT_LT(got, kN);
  EXPECT_EQ(static_cast<uint64_t>(got) + dropped, static_cast<uint64_t>(kN));
}

TEST(VirtualBus, SurvivesNodeDeath) {
  const std::string u = uri("nodedeath");
  auto a = open_can_bus(u);
  const pid_t victim = run_child([&] {
    auto b = open_can_bus(u);
    for (uint32_t i = 0;; ++i) {
      b->send(frame(0x300, i));
      ::usleep(200);
    }
    return 0;
  });
  CanFrame f;
  ASSERT_EQ(a->receive(f, 5 * kSecond), CanStatus::kOk);
  ::kill(victim, SIGKILL);
  EXPECT_EQ(wait_child(victim), 100 + SIGKILL);
  while (a->receive(f, 50000000) == CanStatus::kOk) {}  // drain what it sent before dying
  auto c = open_can_bus(u);
  ASSERT_EQ(c->send(frame(0x301, 5)), CanStatus::kOk);
  ASSERT_EQ(a->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(f.id(), 0x301u);
}

TEST(VirtualBus, RecoversWhenTheHubDies) {
  const std::string u = uri("hubdeath");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  const pid_t hub = dynamic_cast<VirtualCanBus*>(a.get())->hub_pid();
  ASSERT_GT(hub, 0);
  ASSERT_EQ(::kill(hub, SIGKILL), 0);
  CanFrame f;
  EXPECT_EQ(a->receive(f, kSecond), CanStatus::kDisconnected);
  EXPECT_FALSE(a->status().connected);
  // Both nodes reconnect (one starts a new hub) within the 100 ms retry interval.
  bool ok = false;
  for (int i = 0; i < 50 && !ok; ++i) {
    ::usleep(20000);
    a->poll(f);
    b->poll(f);
    ok = a->status().connected && b->status().connected && a->send(frame(0x100, 9)) == CanStatus::kOk &&
         b->receive(f, 200000000) == CanStatus::kOk;
  }
  EXPECT_TRUE(ok);
  EXPECT_NE(dynamic_cast<VirtualCanBus*>(a.get())->hub_pid(), hub);
}

// Opening a bus retries every step: here a listener that holds the hub's address but answers
// no hello (as a hub exiting on its linger timeout does) is replaced by a real hub while the
// opener waits, and the open succeeds.
TEST(VirtualBus, OpenOutlastsAHubThatAnswersNoHello) {
  const std::string u = uri("nohello");
  const std::string name = "t" + std::to_string(::getpid()) + "-nohello";
  sockaddr_un addr;
  const std::size_t len = wire::socket_address(name, &addr);
  const int fake = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  ASSERT_GE(fake, 0);
  ASSERT_EQ(::bind(fake, reinterpret_cast<const sockaddr*>(&addr), static_cast<socklen_t>(len)), 0);
  ASSERT_EQ(::listen(fake, 8), 0);
  const pid_t closer = run_child([fake] {  // accepts and hangs up for 400 ms, then frees the address
    const int64_t end = mono_ns() + 400000000LL;
    while (mono_ns() < end) {
      pollfd p{fake, POLLIN, 0};
      if (::poll(&p, 1, 10) == 1) {
        const int c = ::accept(fake, nullptr, nullptr);
        if (c >= 0) ::close(c);
      }
    }
    ::close(fake);
    return 0;
  });
  ::close(fake);
  std::unique_ptr<CanBus> a;
  ASSERT_NO_THROW(a = open_can_bus(u));
  EXPECT_EQ(wait_child(closer), 0);
  auto b = open_can_bus(u);
  ASSERT_EQ(a->send(frame(0x101, 7)), CanStatus::kOk);
  CanFrame f;
  ASSERT_EQ(b->receive(f, kSecond), CanStatus::kOk);
  EXPECT_EQ(value_of(f), 7u);
}

TEST(VirtualBus, SendAndReceiveDoNotAllocate) {
  const std::string u = uri("alloc");
  auto a = open_can_bus(u);
  auto b = open_can_bus(u);
  const CanFrame out = frame(0x100, 1, 8);
  CanFrame in;
  ASSERT_EQ(a->send(out), CanStatus::kOk);  // warm up
  ASSERT_EQ(b->receive(in, kSecond), CanStatus::kOk);
  const CanFrame batch[3] = {out, out, out};
  CanStatus status[3];
  test::AllocationGuard guard;
  for (int i = 0; i < 200; ++i) {
    a->send(out);
    b->receive(in, kSecond);
    b->poll(in);
    (void)a->status();
    a->send_batch(batch, status);
    for (int k = 0; k < 3; ++k) b->receive(in, kSecond);
  }
  EXPECT_EQ(guard.count(), 0u);
}

TEST(OpenCanBus, RejectsBadUrisWithAClearMessage) {
  auto message = [](const std::string& u) {
    try {
      open_can_bus(u);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message("vcan0").find("missing scheme"), std::string::npos);
  EXPECT_NE(message("tcp:robot").find("unknown scheme 'tcp'"), std::string::npos);
  EXPECT_NE(message("virtual:").find("missing bus name"), std::string::npos);
  EXPECT_NE(message("virtual:a b").find("bus name"), std::string::npos);
  EXPECT_NE(message("virtual:x?bogus=1").find("unknown key 'bogus'"), std::string::npos);
  EXPECT_NE(message("virtual:x?drop=2").find("key 'drop'"), std::string::npos);
  EXPECT_NE(message("virtual:x?bitrate=fast").find("key 'bitrate'"), std::string::npos);
}

}  // namespace
}  // namespace strider::can
