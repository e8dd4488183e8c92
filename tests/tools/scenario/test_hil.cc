// Hardware in the loop (label hil): strider-plant and striderd as separate processes on a
// fresh virtual CAN bus, the command profile over DDS strider/command, metrics from the
// plant's ground truth. The same thresholds as the SIL closed-loop tests (test_closed_loop.cc).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "daemon/supervisor/fault.h"
#include "tests/support/test_paths.h"
#include "tests/tools/scenario/hil_test_util.h"

namespace strider::scenario {
namespace {

// The first `rows` rows of a CSV file without its wall-clock columns (names ending in _us:
// solve times).
std::string without_timing_columns(const std::string& path, std::size_t rows) {
  std::ifstream in(path);
  std::string line, out;
  std::vector<bool> keep;
  for (std::size_t n = 0; n <= rows && std::getline(in, line); ++n) {
    std::stringstream ss(line);
    std::string cell;
    std::size_t i = 0;
    const bool header = keep.empty();
    while (std::getline(ss, cell, ',')) {
      if (header) keep.push_back(!(cell.size() > 3 && cell.compare(cell.size() - 3, 3, "_us") == 0));
      if (i < keep.size() && keep[i]) out += cell + ',';
      ++i;
    }
    out += '\n';
  }
  return out;
}

// Paper case B in lockstep HIL: the three pushes (30 N s +x, 57.5 N s +y, 75 N s -z at 1 m/s)
// survived and the speed regained within 3 s, as in SIL.
TEST(Hil, PaperCaseBLockstep) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_b.yaml"));
  const HilResult r = run_hil(sc, test_hil::options());
  ASSERT_EQ(r.error, "");
  ASSERT_TRUE(r.run.completed);
  EXPECT_NE(r.transport.find("virtual:"), std::string::npos);
  EXPECT_FALSE(r.run.metrics.fell) << "fell at " << r.run.metrics.fall_time_s.value_or(-1.0);
  ASSERT_EQ(r.run.metrics.disturbances.size(), 3u);
  const double impulses_Ns[3] = {30.0, 57.5, 75.0};
  for (int k = 0; k < 3; ++k) {
    const DisturbanceOutcome& d = r.run.metrics.disturbances[k];
    EXPECT_NEAR(d.disturbance.impulse_Ns(), impulses_Ns[k], 1e-9);
    EXPECT_TRUE(d.survived) << "push of " << impulses_Ns[k] << " N s";
    ASSERT_TRUE(d.recovery_s.has_value()) << "push of " << impulses_Ns[k] << " N s: speed not regained";
    EXPECT_LE(*d.recovery_s, 3.0) << "push of " << impulses_Ns[k] << " N s";
  }
  EXPECT_NEAR(r.run.metrics.height_mean_m, 0.75, 0.02);
  // The controller columns of log.csv come from the daemon (100 Hz rows, estimates present).
  ASSERT_GT(r.run.log.size(), 100u);
  EXPECT_GT(r.run.log.back().z_est_m, 0.6);
}

// Paper case A to 1.5 m/s (paper_case_a_short.yaml) in lockstep HIL, SIL's thresholds.
TEST(Hil, PaperCaseATo1p5Lockstep) {
  const Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_a_short.yaml"));
  const HilResult r = run_hil(sc, test_hil::options());
  ASSERT_EQ(r.error, "");
  ASSERT_TRUE(r.run.completed);
  const Metrics& m = r.run.metrics;
  EXPECT_FALSE(m.fell) << "fell at " << m.fall_time_s.value_or(-1.0);
  EXPECT_NEAR(m.height_mean_m, 0.75, 0.02);
  EXPECT_GT(m.height_min_m, 0.73);
  EXPECT_LE(m.roll_abs_max_rad, 0.05);
  EXPECT_GE(m.max_tracked_speed_mps, 1.5 - 1e-9);
  EXPECT_NEAR(m.vx_mean_last2s_mps, 1.5, 0.1);
}

// Two lockstep runs of one scenario give byte-identical ground truth and controller logs:
// THOC and MPC are released by the servo's tick count and their results used at fixed ticks.
TEST(Hil, LockstepRunsAreIdentical) {
  const Scenario sc = parse_scenario(R"(
name: hil_determinism
duration_s: 2.5
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 1.5, vx: 0.8, shape: quintic}
  - {t: 2.5, vx: 0.8}
disturbances:
  - {t0: 1.8, t1: 1.9, force_N: [0, 150, 0]}
)", "hil_determinism");
  const HilOptions a = test_hil::options("_a"), b = test_hil::options("_b");
  const HilResult ra = run_hil(sc, a), rb = run_hil(sc, b);
  ASSERT_EQ(ra.error, "");
  ASSERT_EQ(rb.error, "");
  const std::string ta = test_hil::read_text(a.out_dir + "/truth.csv"), tb = test_hil::read_text(b.out_dir + "/truth.csv");
  ASSERT_GT(ta.size(), 100000u);
  EXPECT_TRUE(ta == tb) << "ground truth logs differ";
  // The daemon's log too, but for its solve times (wall clock), up to the plant's end (its
  // last tick, after the plant stopped, waits in vain for feedback).
  const std::size_t rows = 250;  // 100 Hz over 2.5 s
  const std::string da = without_timing_columns(a.out_dir + "/daemon/striderd.csv", rows),
                    db = without_timing_columns(b.out_dir + "/daemon/striderd.csv", rows);
  ASSERT_GT(da.size(), 10000u);
  EXPECT_TRUE(da == db) << "daemon logs differ";
  EXPECT_FALSE(ra.run.metrics.fell);
}

// A short real-time HIL run (CLOCK_MONOTONIC in both processes, SCHED_FIFO where permitted):
// the real-time clock path runs end to end and the daemon records its timing; it walks.
// This host is a shared VM without a real-time kernel: a stall of a few ms can make a bus
// miss 3 SYNCs, and then the node-silent check must damp (HilFaults tests it in lockstep).
// Such a run is repeated once; if the second stalls too, the test checks the safety reaction
// instead of the walk (and says so): damping in the tick of the fault, the daemon running on.
TEST(Hil, RealtimeRunWalksAndRecordsTiming) {
  const Scenario sc = parse_scenario(R"(
name: hil_realtime
duration_s: 4.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 2.0, vx: 0.6, shape: quintic}
  - {t: 4.0, vx: 0.6}
)", "hil_realtime");
  HilResult r;
  double stall = -1.0, damp = -1.0;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    HilOptions o = test_hil::options(attempt == 1 ? "_1" : "_2");
    o.realtime = true;
    r = run_hil(sc, o);
    const auto log = test_hil::read_fault_log(o.out_dir);
    stall = test_hil::first_time(log, static_cast<int>(daemon::FaultCode::kNodeSilent));
    // The plant's clock, started at the first SYNC, runs slightly ahead of the daemon's tick
    // count: when it stops at the end, the last milliseconds miss their replies. Not a stall.
    if (stall > sc.duration_s - 0.1) stall = -1.0;
    damp = test_hil::first_time(log, static_cast<int>(daemon::FaultCode::kStateChange), "-> damp");
    if (stall < 0.0) break;
    std::printf("real-time run %d: a node missed 3 SYNCs at t = %.3f s (host stall): damped at %.3f s\n", attempt,
                stall, damp);
  }
  ASSERT_EQ(r.error, "");
  EXPECT_TRUE(r.run.completed);
  ASSERT_FALSE(r.run.log.empty());
  const std::string& t = r.daemon_timing_json;
  for (const char* key : {"\"servo_latency_us\"", "\"thoc_latency_us\"", "\"mpc_latency_us\"", "\"servo_compute_us\"",
                          "\"thoc_compute_us\"", "\"mpc_compute_us\"", "\"overruns\"", "\"mpc_plan_age_ms\""})
    EXPECT_NE(t.find(key), std::string::npos) << key;
  const auto count_of = [&](const char* key) {
    const auto k = t.find(key);
    if (k == std::string::npos) return -1.0;
    return std::stod(t.substr(t.find("\"count\": ", k) + 9));
  };
  EXPECT_GT(count_of("\"servo_latency_us\""), 3500.0);  // about 4000 servo wakeups
  EXPECT_NE(t.find("\"clock\": \"realtime\""), std::string::npos);
  if (stall >= 0.0) {
    std::printf("real-time run: both runs met a host stall; checking the safety reaction, not the walk\n");
    EXPECT_GE(damp, stall);
    EXPECT_LE(damp - stall, 0.003 + 1e-6);
    return;
  }
  EXPECT_FALSE(r.run.metrics.fell) << "fell at " << r.run.metrics.fall_time_s.value_or(-1.0);
  // Walked: 0.6 m/s for the last 2 s (ramp included) moves the base forward by more than 0.3 m.
  EXPECT_GT(r.run.log.back().truth.p_WB.x() - r.run.log.front().truth.p_WB.x(), 0.3);
  // About 2000 THOC and 400 MPC releases.
  EXPECT_GT(count_of("\"thoc_compute_us\""), 1700.0);
  EXPECT_GT(count_of("\"mpc_compute_us\""), 340.0);
}

// A child that dies mid-run ends the run with a clear message, and what was recorded is kept.
TEST(Hil, DaemonExitEndsTheRunWithAClearMessage) {
  const Scenario sc = parse_scenario(R"(
name: hil_daemon_exit
duration_s: 3.0
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
)", "hil_daemon_exit");
  HilOptions o = test_hil::options();
  o.daemon_args = {"--duration", "0.5"};  // the daemon leaves after 0.5 s of its time
  const HilResult r = run_hil(sc, o);
  EXPECT_NE(r.error.find("striderd exited"), std::string::npos) << r.error;
  EXPECT_FALSE(r.run.completed);
  EXPECT_FALSE(r.run.log.empty()) << "the rows before the exit are kept";
  // The report is still written, naming the error.
  write_report(o.out_dir, sc, r.run, "hil", "lockstep", ReportExtras{r.transport, r.daemon_timing_json, r.error});
  EXPECT_NE(test_hil::read_text(o.out_dir + "/report.json").find("\"error\": \"striderd exited"), std::string::npos);
}

}  // namespace
}  // namespace strider::scenario
