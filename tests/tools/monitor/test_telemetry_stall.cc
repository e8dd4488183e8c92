// A stalled subscriber never delays a real-time thread (issue 12): striderd and strider-plant
// on the real-time clock; for a few seconds nobody but this test listens, then three
// strider-monitor subscribers (two recorders and a live view) are stopped with SIGSTOP (they
// neither read nor acknowledge: the reliable strider/faults writer holds what they miss) while
// rejected commands keep strider/faults busy. The servo's latency histogram, taken from the
// per-second windows of strider/timing, must look the same in both phases: compared as ratios
// within this one run (the machine is shared: no absolute wall-time thresholds).
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/tools/monitor/telemetry_rig.h"

namespace strider::monitor::test {
namespace {

struct Phase {
  double cycles_per_s = 0.0;           // servo cycles run per second of wall time
  double median_p99_us = 0.0;          // median over the windows of the window's latency p99
  double overrun_fraction = 0.0;
  int windows = 0;
};

// The windows with daemon time in [from_s, to_s).
Phase summarise(const std::vector<dds::DaemonTimingMsg>& t, double from_s, double to_s) {
  Phase p;
  std::vector<double> p99;
  double n = 0.0, wall = 0.0;
  std::uint64_t over0 = 0, over1 = 0, cyc0 = 0, cyc1 = 0;
  bool first = true;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1].t_s < from_s || t[i].t_s >= to_s) continue;
    if (first) {
      over0 = t[i - 1].servo.overruns;
      cyc0 = t[i - 1].servo.cycles;
      first = false;
    }
    over1 = t[i].servo.overruns;
    cyc1 = t[i].servo.cycles;
    n += static_cast<double>(t[i].servo.latency_window_us.count);
    wall += t[i].window_s;
    p99.push_back(t[i].servo.latency_window_us.p99_us);
  }
  p.windows = static_cast<int>(p99.size());
  if (p99.empty()) return p;
  std::sort(p99.begin(), p99.end());
  p.median_p99_us = p99[p99.size() / 2];
  p.cycles_per_s = n / wall;
  p.overrun_fraction = cyc1 > cyc0 ? static_cast<double>(over1 - over0) / static_cast<double>(cyc1 - cyc0) : 0.0;
  return p;
}

char proc_state(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string s;
  std::getline(in, s);
  const std::size_t close = s.rfind(')');
  return close == std::string::npos || close + 2 >= s.size() ? '?' : s[close + 2];
}

TEST(TelemetryStall, StalledSubscribersLeaveTheServoLatencyUnchanged) {
  TelemetryRig rig(RigOptions{"realtime", "telemetry_stall"});
  ASSERT_TRUE(rig.pump_until(60.0, [&] { return rig.timing.size() >= 2; })) << rig.error();

  // Phase A: only this test's subscriber, 4 timing windows.
  const double a0 = rig.timing.back().t_s;
  const std::size_t ta = rig.timing.size();
  ASSERT_TRUE(rig.pump_until(30.0, [&] { return rig.timing.size() >= ta + 4; })) << rig.error();
  const double a1 = rig.timing.back().t_s;

  // Phase B: three subscribers that stop, and fault traffic on the reliable topic.
  std::vector<scenario::ChildProcess> stalled;
  stalled.push_back(rig.monitor("rec1", {"record", rig.dir() + "/rec1.jsonl"}));
  stalled.push_back(rig.monitor("rec2", {"record", rig.dir() + "/rec2.jsonl"}));
  stalled.push_back(rig.monitor("live", {"--period", "0.2"}));
  scenario::ChildProcess faults = rig.monitor("cmd_bad", {"cmd", "--vx", "10", "--rate", "50", "--sender", rig.sender()});
  // They are subscribed and receiving before they stop: the recordings and the live view's
  // output grow (stdio flushes every 4 KiB: ~3 state lines).
  const auto size_of = [&](const std::string& f) {
    std::error_code ec;
    const auto n = std::filesystem::file_size(rig.dir() + f, ec);
    return ec ? 0u : static_cast<std::uintmax_t>(n);
  };
  ASSERT_TRUE(rig.pump_until(30.0, [&] {
    return size_of("/rec1.jsonl") > 0 && size_of("/rec2.jsonl") > 0 && size_of("/live.log") > 2000;
  })) << "the stalled subscribers never received: " << rig.error();
  const std::size_t tb = rig.timing.size();
  ASSERT_TRUE(rig.pump_until(20.0, [&] { return rig.timing.size() >= tb + 1; })) << rig.error();
  for (auto& c : stalled) ASSERT_TRUE(c.send_signal(SIGSTOP)) << c.name() << " exited early: " << c.log_tail(5);
  const double b0 = rig.timing.back().t_s;
  const std::size_t tb2 = rig.timing.size();
  const std::size_t faults_before = rig.faults.size();
  ASSERT_TRUE(rig.pump_until(30.0, [&] { return rig.timing.size() >= tb2 + 4; })) << rig.error();
  const double b1 = rig.timing.back().t_s;
  for (auto& c : stalled) EXPECT_EQ(proc_state(c.pid()), 'T') << c.name() << " was not stopped";
  // 50 rejected commands a second, reported one by one for the first 10 of each second plus
  // one summary (TelemetryLoop::kRejectReportsPerS): about 11 events a second on the reliable
  // topic over the 4 windows.
  EXPECT_GT(rig.faults.size(), faults_before + 30) << "the rejected commands did not reach strider/faults";
  for (auto& c : stalled) c.send_signal(SIGKILL);
  faults.send_signal(SIGKILL);

  const Phase A = summarise(rig.timing, a0, a1 + 1e-9), B = summarise(rig.timing, b0, b1 + 1e-9);
  std::printf("servo: no subscriber: %.0f cycles/s, window p99 median %.0f us, overruns %.4f (%d windows)\n"
              "       3 stalled:     %.0f cycles/s, window p99 median %.0f us, overruns %.4f (%d windows)\n",
              A.cycles_per_s, A.median_p99_us, A.overrun_fraction, A.windows, B.cycles_per_s, B.median_p99_us,
              B.overrun_fraction, B.windows);
  ASSERT_GE(A.windows, 3);
  ASSERT_GE(B.windows, 3);
  // The servo kept its 1 kHz releases (a blocked servo would run fewer cycles per second) ...
  EXPECT_GT(B.cycles_per_s, 0.9 * A.cycles_per_s);
  // ... and no burst of overruns: a servo that waited on DDS (a blocked reliable write waits
  // up to 100 ms) would lose cycles and overrun in bursts. The late tail itself is compared
  // only against a gross bound: on this shared 2-core machine one phase's p99 moved from 119 to
  // 714 us with nothing stalled in the servo (a full ctest -j2 beside it), so the side-by-side
  // figures are a measurement (docs/telemetry.md), and the test catches waits of milliseconds.
  EXPECT_LE(B.median_p99_us, 4.0 * A.median_p99_us + 2000.0);
  EXPECT_LE(B.overrun_fraction, 2.0 * A.overrun_fraction + 0.05);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(rig.dir());
}

}  // namespace
}  // namespace strider::monitor::test
