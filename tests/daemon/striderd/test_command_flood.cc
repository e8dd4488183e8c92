// A command flood (issue 13): striderd in this process on the real-time clock, strider-plant
// on the real-time clock on a fresh virtual bus, the daemon started damped (--start-damped): on
// this shared 2-core host the real-time replies miss their 0.8 ms deadline now and then
// (node_silent), which would damp a standing robot whatever the flood does, so the servo runs
// its full cycle (SYNC, feedback, checks, damping law, leg commands) in damp. In one run: 3 s
// without commands, 4 s of dds_test_sender flooding strider/command at 10 kHz (valid damp
// commands, every 10th one invalid), 3 s without again. The daemon keeps control (stays in
// damp, never estop or anything else, its 1 kHz servo cycles kept), validates every command and
// counts every rejected one, reports rejects at a bounded rate, and its real-time threads make
// no allocation while flooded. The
// servo's wakeup latency p99 with and without the flood is printed (docs/safety.md records
// it) and held only to a gross bound: the machine is shared, 2 cores, and the flood sender
// takes one of them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "daemon/config/daemon_config.h"
#include "daemon/striderd/daemon.h"
#include "daemon/striderd/telemetry_loop.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/plant_process.h"
#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"
#include "tools/scenario/child_process.h"

namespace strider::daemon {
namespace {

using Clock = std::chrono::steady_clock;

// The servo's latency bins and cycle count at one moment.
struct Sample {
  std::array<std::uint64_t, LatencyHistogram::kMaxUs + 2> bins{};
  std::uint64_t cycles = 0;
  Clock::time_point at;
};

Sample sample(const Daemon& d) {
  Sample s;
  s.at = Clock::now();
  s.cycles = d.servo_stats().cycles.load();
  for (int i = 0; i <= LatencyHistogram::kMaxUs + 1; ++i) s.bins[i] = d.servo_stats().latency_us.bin(i);
  return s;
}

struct Phase {
  std::uint64_t count = 0;
  double p50_us = 0, p99_us = 0, cycles_per_s = 0;
};

// The histogram of the samples between a and b (and of c..d if given), its p50 / p99 (bin upper edges).
Phase phase(const std::vector<std::pair<const Sample*, const Sample*>>& spans) {
  std::array<std::uint64_t, LatencyHistogram::kMaxUs + 2> h{};
  Phase p;
  double wall = 0.0;
  std::uint64_t cycles = 0;
  for (const auto& [a, b] : spans) {
    for (std::size_t i = 0; i < h.size(); ++i) h[i] += b->bins[i] - a->bins[i];
    wall += std::chrono::duration<double>(b->at - a->at).count();
    cycles += b->cycles - a->cycles;
  }
  for (const auto n : h) p.count += n;
  const auto pct = [&](double q) {
    std::uint64_t acc = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      acc += h[i];
      if (static_cast<double>(acc) >= q * static_cast<double>(p.count)) return static_cast<double>(i + 1);
    }
    return static_cast<double>(h.size());
  };
  p.p50_us = pct(0.50);
  p.p99_us = pct(0.99);
  p.cycles_per_s = wall > 0 ? static_cast<double>(cycles) / wall : 0.0;
  return p;
}

TEST(CommandFlood, TenKilohertzOnStriderCommandLeavesTheServoInControl) {
  const DaemonConfig cfg = load_daemon_config(test::source_path("config/striderd.yaml"));
  const std::string base = "virtual:flood_" + std::to_string(getpid()) + "?bitrate=0";
  const std::string dir = (std::filesystem::temp_directory_path() / ("strider_flood_" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string sender = "flood-" + std::to_string(getpid());
  DaemonOptions opt;
  opt.bus_uri = base;
  opt.clock = "realtime";
  opt.log_dir = dir;
  opt.dds_domain = 1 + static_cast<int>(getpid() % 200);
  opt.accept_sender = sender;
  opt.start_damped = true;

  test::PlantProcess plant(base, {"--clock", "realtime"});
  Daemon d(cfg, opt);
  d.start();
  // Damped once the nodes run.
  const auto until = Clock::now() + std::chrono::seconds(120);
  while (!(d.heartbeat().state == SupervisorState::kDamp && d.servo_stats().cycles.load() > 1000)) {
    ASSERT_TRUE(plant.running()) << "strider-plant exited";
    ASSERT_LT(Clock::now(), until) << "not running damped within 120 s, state " << to_string(d.heartbeat().state);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // The state is watched every 5 ms through all phases: it must stay damp.
  bool left_damp = false;
  SupervisorState seen = SupervisorState::kDamp;
  const auto watch = [&](double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      const SupervisorState s = d.heartbeat().state;
      if (s != SupervisorState::kDamp) left_damp = true, seen = s;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  };

  const Sample a0 = sample(d);
  watch(3.0);
  const Sample a1 = sample(d);

  const std::uint64_t received0 = d.commands_received(), rejected0 = d.commands_rejected();
  const std::array<int, 3> tid = d.realtime_tids();
  std::array<std::size_t, 3> alloc0{};
  for (int i = 0; i < 3; ++i) alloc0[i] = test::allocation_count_of_thread(tid[i]);
  scenario::ChildProcess flood({test::binary_path("bin/dds_test_sender"), "flood", std::to_string(opt.dds_domain),
                                cfg.dds_config_xml, sender, "4"},
                               dir + "/flood.log");
  // The flood phase starts with the first commands received.
  const auto start_until = Clock::now() + std::chrono::seconds(30);
  while (d.commands_received() == received0) {
    ASSERT_TRUE(flood.running()) << "the flood sender exited: " << flood.log_tail(4);
    ASSERT_LT(Clock::now(), start_until) << "no flood command received within 30 s";
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const Sample b0 = sample(d);
  const auto flood_until = Clock::now() + std::chrono::seconds(60);
  while (flood.running()) {
    watch(0.05);
    ASSERT_LT(Clock::now(), flood_until) << "the flood sender did not finish";
  }
  const Sample b1 = sample(d);
  std::array<std::size_t, 3> alloc1{};
  for (int i = 0; i < 3; ++i) alloc1[i] = test::allocation_count_of_thread(tid[i]);
  EXPECT_EQ(flood.status(), 0) << flood.log_tail(4);
  // Every command delivered (reliable, keep-all) has been taken once the acks came back.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::uint64_t received = d.commands_received() - received0, rejected = d.commands_rejected() - rejected0;

  const Sample c0 = sample(d);
  watch(3.0);
  const Sample c1 = sample(d);
  EXPECT_TRUE(plant.running());
  d.request_stop();
  d.join();

  long valid = 0, invalid = 0;
  double secs = 0, rate = 0;
  const std::string out = test::read_text(dir + "/flood.log");
  ASSERT_EQ(std::sscanf(out.c_str() + out.find("flood:"), "flood: %ld valid, %ld invalid in %lf s (%lf Hz)", &valid, &invalid,
                        &secs, &rate),
            4)
      << out;
  const Phase quiet = phase({{&a0, &a1}, {&c0, &c1}}), flooded = phase({{&b0, &b1}});
  std::printf("flood: %ld commands in %.2f s (%.0f Hz), %llu received, %llu rejected\n"
              "servo without flood: %.0f cycles/s, latency p50 %.0f us, p99 %.0f us (%llu wakeups)\n"
              "servo with flood:    %.0f cycles/s, latency p50 %.0f us, p99 %.0f us (%llu wakeups)\n",
              valid + invalid, secs, rate, static_cast<unsigned long long>(received),
              static_cast<unsigned long long>(rejected), quiet.cycles_per_s, quiet.p50_us, quiet.p99_us,
              static_cast<unsigned long long>(quiet.count), flooded.cycles_per_s, flooded.p50_us, flooded.p99_us,
              static_cast<unsigned long long>(flooded.count));
  RecordProperty("flood_rate_hz", std::to_string(rate));
  RecordProperty("servo_p99_quiet_us", std::to_string(quiet.p99_us));
  RecordProperty("servo_p99_flood_us", std::to_string(flooded.p99_us));

  // The flood happened: the sender kept a sizeable fraction of 10 kHz (a gross bound: it
  // shares 2 cores with the daemon and the plant).
  EXPECT_GT(rate, 3000.0);
  // Every command was taken and validated; every invalid one rejected and counted.
  EXPECT_EQ(received, static_cast<std::uint64_t>(valid + invalid));
  EXPECT_EQ(rejected, static_cast<std::uint64_t>(invalid));
  // The daemon kept control: in damp throughout (the valid commands ask for it; no command
  // moved it anywhere else).
  EXPECT_FALSE(left_damp) << "left damp: " << to_string(seen);
  // No allocation in the servo thread while flooded (THOC and MPC are idle in damp; their
  // ticks are test_daemon_alloc's).
  EXPECT_EQ(alloc1[0] - alloc0[0], 0u) << "the servo thread allocated during the flood";
  // The telemetry thread did not starve the servo: its 1 kHz releases kept (a gross bound: at
  // load 15 the servo ran 905 cycles/s without and 825 with the flood, whose sender takes a
  // core; a servo waiting on the intake would lose most of its cycles) ...
  EXPECT_GT(flooded.cycles_per_s, 0.75 * quiet.cycles_per_s);
  // ... and its late tail within a gross bound (test_telemetry_stall's: a servo waiting on the
  // intake would lose milliseconds, this catches it; the figures themselves are a measurement).
  EXPECT_LE(flooded.p99_us, 4.0 * quiet.p99_us + 2000.0);
  // Rejects are reported at a bounded rate: at most kRejectReportsPerS one by one and one
  // summary per second of flood, however many were rejected.
  int reject_lines = 0, summaries = 0;
  {
    std::ifstream in(dir + "/faults.log");
    std::string line;
    while (std::getline(in, line))
      if (line.find(",command,") != std::string::npos) {
        ++reject_lines;
        if (line.find("more commands rejected") != std::string::npos) ++summaries;
      }
  }
  const double windows = secs + 2.0;
  EXPECT_LE(reject_lines, static_cast<int>((TelemetryLoop::kRejectReportsPerS + 1) * windows));
  EXPECT_GE(summaries, 1) << "no summary of the unreported rejects";
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace strider::daemon
