// SocketCAN backend on a real kernel vcan interface (run inside the qemu VM by
// scripts/vcan-vm; interface from STRIDER_CAN_IFACE, default vcan0). Covers send / receive
// between two sockets, receive-own, filters, non-blocking timeouts, kernel timestamps,
// CAN FD, error frames with bus-off tracking, and ENOBUFS handling (STRIDER_CAN_SMALL_TXQ=1).
#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "drivers/can/open_can_bus.h"

namespace strider::can {
namespace {

constexpr int64_t kMs = 1000000;

std::string iface() {
  const char* e = std::getenv("STRIDER_CAN_IFACE");
  return e != nullptr && *e != '\0' ? e : "vcan0";
}
std::unique_ptr<CanBus> open_bus(const std::string& query = "") {
  return open_can_bus("socketcan:" + iface() + (query.empty() ? "" : "?" + query));
}
int64_t now_ns(clockid_t c) {
  timespec ts;
  clock_gettime(c, &ts);
  return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}
CanFrame classic(uint32_t id, uint8_t fill, unsigned len = 8) {
  uint8_t d[8];
  std::memset(d, fill, sizeof(d));
  return make_frame(id, d, len, false);
}
// Sends, waiting out a full transmit queue (the VM's small-txq run drains vcan0 at 1000
// frames/s through a one-frame queue, so bursts see ENOBUFS); gives up after 2 s.
CanStatus send_retry(CanBus& b, const CanFrame& f) {
  CanStatus s = CanStatus::kNoBuffer;
  for (int i = 0; i < 2000 && s == CanStatus::kNoBuffer; ++i) {
    s = b.send(f);
    if (s == CanStatus::kNoBuffer) ::usleep(1000);
  }
  return s;
}
// Drains whatever is pending (e.g. frames of an earlier test still queued).
void drain(CanBus& b) {
  CanFrame f;
  while (b.poll(f) == CanStatus::kOk) {}
}

TEST(SocketCan, SendAndReceiveBetweenTwoSockets) {
  std::printf("SocketCAN on %s\n", iface().c_str());
  auto a = open_bus();
  auto b = open_bus();
  EXPECT_EQ(a->name(), iface());
  const int64_t t0 = now_ns(CLOCK_REALTIME);
  for (uint8_t i = 0; i < 50; ++i) ASSERT_EQ(send_retry(*a, classic(0x100 + i, i, i % 9)), CanStatus::kOk);
  for (uint8_t i = 0; i < 50; ++i) {
    CanFrame f;
    ASSERT_EQ(b->receive(f, 1000 * kMs), CanStatus::kOk) << int(i);
    EXPECT_EQ(f.id(), 0x100u + i);
    EXPECT_EQ(f.raw.len, i % 9);
    EXPECT_FALSE(f.fd);
    for (unsigned k = 0; k < f.raw.len; ++k) EXPECT_EQ(f.raw.data[k], i);
    // SO_TIMESTAMPNS: kernel receive time on CLOCK_REALTIME, after we started sending.
    EXPECT_GE(f.timestamp_ns, t0 - 1000 * kMs);
    EXPECT_LE(f.timestamp_ns, now_ns(CLOCK_REALTIME) + 1000 * kMs);
  }
  CanFrame f;
  EXPECT_EQ(a->poll(f), CanStatus::kTimeout);  // own frames are off by default
  EXPECT_EQ(a->status().counters.tx_frames, 50u);  // frames refused with ENOBUFS and retried are not counted
  EXPECT_EQ(b->status().counters.rx_frames, 50u);
}

TEST(SocketCan, ReceiveOwnWhenEnabled) {
  auto a = open_bus("own=1");
  ASSERT_EQ(send_retry(*a, classic(0x321, 0xAA)), CanStatus::kOk);
  CanFrame f;
  ASSERT_EQ(a->receive(f, 1000 * kMs), CanStatus::kOk);
  EXPECT_EQ(f.id(), 0x321u);
}

TEST(SocketCan, KernelFiltersPassOnlyMatchingIds) {
  auto a = open_bus();
  auto b = open_bus();
  ASSERT_EQ(b->set_filters(std::vector<CanFilter>{{0x180, 0x780, false}, {0x080, 0x7FF, false}}), CanStatus::kOk);
  auto c = open_bus();
  ASSERT_EQ(c->set_filters(std::vector<CanFilter>{{0x080, 0x7FF, true}}), CanStatus::kOk);
  for (uint32_t id : {0x080u, 0x181u, 0x1FFu, 0x200u, 0x281u, 0x700u, 0x17Fu}) ASSERT_EQ(send_retry(*a, classic(id, 1)), CanStatus::kOk);
  std::vector<uint32_t> got_b, got_c;
  CanFrame f;
  while (b->receive(f, 100 * kMs) == CanStatus::kOk) got_b.push_back(f.id());
  while (c->receive(f, 100 * kMs) == CanStatus::kOk) got_c.push_back(f.id());
  EXPECT_EQ(got_b, (std::vector<uint32_t>{0x080, 0x181, 0x1FF}));
  EXPECT_EQ(got_c, (std::vector<uint32_t>{0x181, 0x1FF, 0x200, 0x281, 0x700, 0x17F}));
}

TEST(SocketCan, ReceiveTimesOutWithoutBlockingForever) {
  auto a = open_bus();
  drain(*a);
  CanFrame f;
  int64_t t0 = now_ns(CLOCK_MONOTONIC);
  EXPECT_EQ(a->poll(f), CanStatus::kTimeout);
  EXPECT_LT(now_ns(CLOCK_MONOTONIC) - t0, 50 * kMs);  // poll returns at once (generous for a TCG VM)
  t0 = now_ns(CLOCK_MONOTONIC);
  EXPECT_EQ(a->receive(f, 100 * kMs), CanStatus::kTimeout);
  const int64_t dt = now_ns(CLOCK_MONOTONIC) - t0;
  EXPECT_GE(dt, 100 * kMs);
  EXPECT_LT(dt, 2000 * kMs);  // emulated VM: wide upper bound, only "not forever" matters
}

TEST(SocketCan, CanFdFramesWithBitRateSwitch) {
  auto a = open_bus();
  auto b = open_bus();
  ASSERT_TRUE(a->fd_enabled()) << iface() << " must have MTU 72 (CANFD_MTU) for the strider protocol";
  uint8_t d[64];
  for (int i = 0; i < 64; ++i) d[i] = static_cast<uint8_t>(i * 7);
  for (unsigned len : {12u, 16u, 24u, 32u, 64u}) {
    ASSERT_EQ(send_retry(*a, make_frame(0x190, d, len, true)), CanStatus::kOk);
    CanFrame f;
    ASSERT_EQ(b->receive(f, 1000 * kMs), CanStatus::kOk);
    EXPECT_TRUE(f.fd);
    EXPECT_EQ(f.raw.len, len);
    EXPECT_TRUE(f.raw.flags & CANFD_BRS);
    EXPECT_EQ(std::memcmp(f.raw.data, d, len), 0);
  }
  EXPECT_EQ(a->send(make_frame(0x190, d, 13, true)), CanStatus::kInvalidFrame);  // not an FD length
  auto classic_only = open_bus("fd=0");
  EXPECT_FALSE(classic_only->fd_enabled());
  EXPECT_EQ(classic_only->send(make_frame(0x190, d, 16, true)), CanStatus::kInvalidFrame);
}

// vcan has no controller, so error frames are injected as the kernel would deliver them
// (CAN_ERR_FLAG frames reach sockets whose CAN_RAW_ERR_FILTER selects their class).
TEST(SocketCan, ErrorFramesReportBusOffAndRestart) {
  auto injector = open_bus();
  auto b = open_bus();
  auto quiet = open_bus();  // no error classes requested: tracks bus-off, delivers nothing
  ASSERT_EQ(b->set_error_mask(CAN_ERR_BUSOFF | CAN_ERR_RESTARTED), CanStatus::kOk);
  CanFrame err = classic(0, 0, CAN_ERR_DLC);
  err.raw.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  ASSERT_EQ(send_retry(*injector, err), CanStatus::kOk);
  CanFrame f;
  ASSERT_EQ(b->receive(f, 1000 * kMs), CanStatus::kOk);
  EXPECT_TRUE(f.is_error());
  EXPECT_TRUE(f.raw.can_id & CAN_ERR_BUSOFF);
  EXPECT_EQ(b->status().state, BusState::kBusOff);
  EXPECT_EQ(b->status().counters.bus_off_events, 1u);
  EXPECT_EQ(b->send(classic(0x100, 1)), CanStatus::kBusOff);
  EXPECT_EQ(quiet->receive(f, 100 * kMs), CanStatus::kTimeout);
  EXPECT_EQ(quiet->status().state, BusState::kBusOff);
  EXPECT_EQ(quiet->status().counters.error_frames, 1u);
  err.raw.can_id = CAN_ERR_FLAG | CAN_ERR_RESTARTED;
  ASSERT_EQ(send_retry(*injector, err), CanStatus::kOk);
  ASSERT_EQ(b->receive(f, 1000 * kMs), CanStatus::kOk);
  EXPECT_TRUE(f.raw.can_id & CAN_ERR_RESTARTED);
  EXPECT_EQ(b->status().state, BusState::kErrorActive);
  EXPECT_EQ(send_retry(*b, classic(0x100, 1)), CanStatus::kOk);
}

// With a tiny, slowly drained txqueue (VM run with STRIDER_CAN_SMALL_TXQ=1: txqueuelen 1 drained
// at 1000 frames/s) a burst must hit ENOBUFS; every refused frame must come back as kNoBuffer
// (never an I/O error or a throw), be counted, and the socket must keep working. Without the
// variable vcan sends instantly and the burst must pass without loss.
TEST(SocketCan, NoBufferIsCountedAndNotFatal) {
  const bool small_txq = std::getenv("STRIDER_CAN_SMALL_TXQ") != nullptr &&
                         std::string(std::getenv("STRIDER_CAN_SMALL_TXQ")) == "1";
  auto a = open_bus();
  auto b = open_bus();
  uint64_t no_buffer = 0, ok = 0;
  uint8_t d[64] = {};
  for (int burst = 0; burst < 20; ++burst) {
    for (int i = 0; i < 500; ++i) {
      const CanStatus s = a->send(make_frame(0x100, d, a->fd_enabled() ? 64 : 8, a->fd_enabled()));
      if (s == CanStatus::kOk) ++ok;
      else if (s == CanStatus::kNoBuffer) ++no_buffer;
      else FAIL() << "send returned " << to_string(s);
    }
    drain(*b);
  }
  std::printf("burst of 10000: %llu sent, %llu ENOBUFS (small txqueue: %d)\n",
              static_cast<unsigned long long>(ok), static_cast<unsigned long long>(no_buffer), small_txq ? 1 : 0);
  EXPECT_EQ(a->status().counters.tx_no_buffer, no_buffer);
  EXPECT_EQ(a->status().counters.tx_frames, ok);
  EXPECT_EQ(a->status().counters.io_errors, 0u);
  if (small_txq) {
    EXPECT_GT(no_buffer, 0u);
  } else {
    EXPECT_EQ(no_buffer, 0u);
  }
  // Still usable afterwards.
  drain(*b);
  ASSERT_EQ(send_retry(*a, classic(0x555, 5)), CanStatus::kOk);
  CanFrame f;
  bool seen = false;
  while (!seen && b->receive(f, 1000 * kMs) == CanStatus::kOk) seen = f.id() == 0x555;
  EXPECT_TRUE(seen);
}

TEST(SocketCan, MissingInterfaceIsAClearError) {
  try {
    open_can_bus("socketcan:nosuchcan9");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("socketcan:nosuchcan9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strider::can
