// striderd's DDS surface end to end (issue 12), with strider-plant in lockstep HIL: every
// telemetry topic with plausible values, strider-monitor --once --json and the live view in an
// 80x24 tmux, commands through `strider-monitor cmd` (speed change, out-of-range rejection,
// deadman, estop from walk), and record -> plot with the plotted numbers equal to the live ones.
// One daemon for the suite: the tests run in this file's order (estop last: it is final).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "control/controller/load_controller_settings.h"
#include "daemon/telemetry/bounded_string.h"
#include "tests/support/test_paths.h"
#include "tests/tools/monitor/telemetry_rig.h"

namespace strider::monitor::test {
namespace {

constexpr double kMassKg = 45.0;  // ARCHITECTURE.md: 45 kg total
constexpr double kG = 9.81;
// Each foot's normal-force bound (eq. 14a): mpc.fz_max_N of striderd.yaml's controller settings.
double fz_max_N() {
  static const double fz =
      controller::load_controller_settings(::strider::test::source_path("config/controller/default.yaml")).mpc.fz_max_N;
  return fz;
}
// Fault codes (daemon/supervisor/fault.h).
constexpr std::uint32_t kCommandRejected = 10, kDeadman = 11, kOperatorEstop = 15;

std::unique_ptr<TelemetryRig> g_rig;

class TelemetryHil : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    g_rig = std::make_unique<TelemetryRig>(RigOptions{"lockstep", "telemetry_hil"});
    // Standing: the daemon stands up on its own (no operator command needed).
    ready_ = g_rig->pump_until(120.0, [] {
      return !g_rig->state.empty() && g_rig->state.back().mode == dds::RobotMode::kStand && !g_rig->timing.empty();
    });
    if (!ready_) ready_error_ = g_rig->error();
  }
  static void TearDownTestSuite() {
    const std::string dir = g_rig->dir();
    g_rig.reset();
    if (!::testing::Test::HasFailure() && ::testing::UnitTest::GetInstance()->Passed()) std::filesystem::remove_all(dir);
  }
  void SetUp() override { ASSERT_TRUE(ready_) << "striderd never stood: " << ready_error_; }
  TelemetryRig& rig() { return *g_rig; }

  static inline bool ready_ = false;
  static inline std::string ready_error_;
};

bool has_fault(const TelemetryRig& r, std::uint32_t code, double after_s, const char* text = nullptr) {
  for (const dds::FaultEventMsg& f : r.faults)
    if (f.code == code && f.active && f.t_s >= after_s &&
        (!text || std::string(dds::bounded_view(f.text)).find(text) != std::string::npos))
      return true;
  return false;
}

TEST_F(TelemetryHil, EveryTopicArrivesWithPlausibleValues) {
  const std::size_t s0 = rig().state.size(), c0 = rig().controller.size(), t0 = rig().timing.size();
  // 0.6 s of daemon time standing, and at least two timing samples (1 Hz wall clock).
  ASSERT_TRUE(rig().pump_daemon_time(0.6)) << rig().error();
  ASSERT_TRUE(rig().pump_until(10.0, [&] { return rig().timing.size() >= t0 + 2; })) << rig().error();

  // strider/state: every dds.state_decimation (2) servo ticks = 500 Hz of daemon time, none
  // lost on loopback (the reader keeps 1000 samples between polls).
  const std::vector<dds::RobotStateMsg> st(rig().state.begin() + static_cast<long>(s0), rig().state.end());
  ASSERT_GT(st.size(), 250u);
  // Every sample is 2 ticks after an earlier one; a sample the daemon's StateRing dropped
  // (telemetry thread behind, counted in strider/timing) or the best-effort reader missed
  // leaves a gap of a multiple of 2. On a quiet host none are lost; a loaded one loses a few.
  long missing = 0;
  for (std::size_t i = 1; i < st.size(); ++i) {
    const long d = static_cast<long>(st[i].tick - st[i - 1].tick);
    ASSERT_TRUE(d >= 2 && d % 2 == 0) << "state ticks " << st[i - 1].tick << " then " << st[i].tick;
    missing += d / 2 - 1;
  }
  EXPECT_LE(missing, static_cast<long>(st.size()) / 10) << "more than 10 % of the state samples lost";
  EXPECT_NEAR(st[1].t_s - st[0].t_s, 0.002, 1e-9);
  for (const dds::RobotStateMsg& s : st) {
    ASSERT_EQ(s.mode, dds::RobotMode::kStand) << dds::to_string(s.mode) << " at t " << s.t_s;
    EXPECT_GT(s.p_WB_m[2], 0.6);  // nominal 0.75 m
    EXPECT_LT(s.p_WB_m[2], 0.9);
    EXPECT_LT(std::abs(s.rpy_WB_rad[0]), 0.1);
    EXPECT_LT(std::abs(s.rpy_WB_rad[1]), 0.1);
    EXPECT_EQ(s.cmd_vx_mps, 0.0);
    EXPECT_GT(s.t_publish_unix_ns, 1'600'000'000'000'000'000LL);
    for (int j = 0; j < 8; ++j) {
      EXPECT_TRUE(std::isfinite(s.q_rad[j]) && std::isfinite(s.qd_radps[j]) && std::isfinite(s.tau_meas_Nm[j]));
      EXPECT_GT(s.p_A_Pa[j], 0.0);      // supply 21 MPa, return ~0: chamber pressures in between
      EXPECT_LT(s.p_A_Pa[j], 30e6);
    }
    // Estimated contact forces carry the robot's weight; stepping in place, each touchdown's
    // impact adds to it for a few ms (the shipped gait: up to 2.1 m g per sample, 105 mm swings).
    const double fz = s.f_c_est_W[3] + s.f_c_est_W[7];
    EXPECT_GT(fz, 0.5 * kMassKg * kG) << "t " << s.t_s;
    EXPECT_LT(fz, 2.5 * kMassKg * kG) << "t " << s.t_s;
  }

  // strider/controller: 100 Hz (every 10 ticks). "stand" steps in place, so per sample only
  // the bounds of the friction-cone QP hold (0 <= f_z <= fz_max per foot, eq. 14a, for the MPC
  // wrench and for MPC + THOC's relaxation); averaged over the steps the MPC wrench carries
  // the weight. Solves ok.
  const std::vector<dds::ControllerStateMsg> ct(rig().controller.begin() + static_cast<long>(c0), rig().controller.end());
  ASSERT_GT(ct.size(), 50u);
  for (std::size_t i = 1; i < ct.size(); ++i) EXPECT_EQ(ct[i].tick - ct[i - 1].tick, 10);
  double fz_mean = 0.0;
  for (const dds::ControllerStateMsg& c : ct) {
    for (int f = 0; f < 2; ++f) {
      const double fz = c.f_mpc_W[4 * f + 3], total = fz + c.delta_f_c_W[4 * f + 3];
      EXPECT_GE(fz, -1e-6) << "t " << c.t_s;
      EXPECT_LE(fz, fz_max_N() + 1e-6) << "t " << c.t_s;
      EXPECT_GE(total, -1e-6) << "t " << c.t_s;
      EXPECT_LE(total, fz_max_N() + 1e-6) << "t " << c.t_s;
    }
    fz_mean += (c.f_mpc_W[3] + c.f_mpc_W[7]) / static_cast<double>(ct.size());
    EXPECT_GT(c.mpc_solve_us, 0.0);
    EXPECT_GT(c.thoc_solve_us, 0.0);
    EXPECT_EQ(c.mpc_status, 0);
    EXPECT_EQ(c.thoc_status, 0);
    EXPECT_GT(c.foothold_W_m[1], c.foothold_W_m[4]);  // left foothold left of the right one (y)
    for (double e : c.task_error) EXPECT_TRUE(std::isfinite(e) && e >= 0.0);
    // The plant's pump is the robot config's 21 MPa: the servo's estimate stays inside its
    // deadband and the configured pressure is the one in use.
    EXPECT_EQ(c.supply_pressure_Pa, 21.0e6) << "t " << c.t_s;
  }
  EXPECT_NEAR(fz_mean, kMassKg * kG, 0.2 * kMassKg * kG);

  // strider/timing: the three threads' cycle counts in their rate ratio (lockstep: THOC and
  // MPC released by the servo's tick count), compute times measured, window counts summing.
  const dds::DaemonTimingMsg& tm = rig().timing.back();
  EXPECT_GT(tm.servo.cycles, 500u);
  EXPECT_NEAR(static_cast<double>(tm.thoc.cycles) / static_cast<double>(tm.servo.cycles), 0.5, 0.1);
  EXPECT_NEAR(static_cast<double>(tm.mpc.cycles) / static_cast<double>(tm.servo.cycles), 0.1, 0.03);
  EXPECT_GT(tm.servo.compute_us.p50_us, 0.0);
  EXPECT_GE(tm.servo.compute_us.p99_us, tm.servo.compute_us.p50_us);
  // Every cycle is timed. The two counters are read one after the other while the servo thread
  // runs (it records the compute time, then counts the cycle): a tick can fall in between (seen
  // once in 8 runs under load: count 5398, cycles 5397), more if the telemetry thread is
  // preempted there.
  EXPECT_NEAR(static_cast<double>(tm.servo.compute_us.count), static_cast<double>(tm.servo.cycles),
              2.0 + 0.01 * static_cast<double>(tm.servo.cycles));
  EXPECT_GT(tm.window_s, 0.5);
  EXPECT_GT(tm.servo.compute_window_us.count, 0u);
  EXPECT_LT(tm.servo.compute_window_us.count, tm.servo.compute_us.count);
  // Drops are counted, never blocking (the servo's StateRing push); a loaded host drops some.
  EXPECT_LE(tm.state_samples_dropped, tm.servo.cycles / 2 / 10);
}

TEST_F(TelemetryHil, OnceJsonPrintsOneSampleOfEachTopic) {
  std::string out;
  ASSERT_EQ(rig().run_monitor("once", {"--once", "--json", "--timeout", "20"}, 60.0, &out), 0) << out;
  const std::size_t line = out.find("{\"state\": {");
  ASSERT_NE(line, std::string::npos) << out;
  const std::string json = out.substr(line);
  for (const char* k : {"\"mode\": \"stand\"", "\"controller\": {\"tick\": ", "\"timing\": {\"t_s\": ",
                        "\"servo\": {\"cycles\": ", "\"f_mpc_W\": [", "\"faults\": ["})
    EXPECT_NE(json.find(k), std::string::npos) << k << " missing in " << json;
  // The same numbers as the live subscription: the height printed is a height we received.
  const std::size_t p = json.find("\"p_WB_m\": [");
  ASSERT_NE(p, std::string::npos);
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(json.c_str() + p, "\"p_WB_m\": [%lf, %lf, %lf]", &x, &y, &z), 3);
  EXPECT_GT(z, 0.6);
  EXPECT_LT(z, 0.9);
}

TEST_F(TelemetryHil, LiveViewFitsAn80x24Terminal) {
  const std::string sock = "strider_" + std::to_string(getpid());
  const std::string mon = ::strider::test::binary_path("bin/strider-monitor") + " --dds-domain " +
                          std::to_string(rig().domain()) + " --dds-config " +
                          ::strider::test::source_path("config/dds/loopback.xml");
  const std::string start = "tmux -L " + sock + " -f /dev/null new-session -d -x 80 -y 24 '" + mon + "'";
  ASSERT_EQ(std::system(start.c_str()), 0) << "tmux missing? (scripts/install-deps installs it): " << start;
  std::string screen;
  const auto capture = [&] {
    screen.clear();
    std::FILE* p = ::popen(("tmux -L " + sock + " capture-pane -p").c_str(), "r");
    if (!p) return;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) screen += buf;
    ::pclose(p);
  };
  // Until the view has state and timing (timing: 1 Hz) on screen.
  const bool shown = rig().pump_until(30.0, [&] {
    capture();
    return screen.find("mode stand") != std::string::npos && screen.find("servo ") != std::string::npos &&
           screen.find("waiting") == std::string::npos;
  });
  std::system(("tmux -L " + sock + " kill-server").c_str());
  ASSERT_TRUE(shown) << rig().error() << "\nscreen:\n" << screen;
  std::istringstream in(screen);
  std::string l;
  int lines = 0;
  while (std::getline(in, l)) {
    ++lines;
    EXPECT_LT(l.size(), 80u) << "line " << lines << " wraps: " << l;
  }
  EXPECT_LE(lines, 24);
  for (const char* k : {"commanded", "estimated", "height", "roll", "pitch", "yaw", "left", "right", "stance",
                        "thoc", "mpc", "overruns", "faults"})
    EXPECT_NE(screen.find(k), std::string::npos) << k << " missing:\n" << screen;
}

TEST_F(TelemetryHil, OutOfRangeCommandIsRejectedWithAFaultEvent) {
  const double t0 = rig().now_daemon_s();
  // command.max_vx_mps is 3.0 (config/striderd.yaml).
  ASSERT_EQ(rig().run_monitor("cmd_bad", {"cmd", "--vx", "10", "--duration", "0.3", "--sender", rig().sender()}, 30.0),
            0);
  ASSERT_TRUE(rig().pump_until(10.0, [&] { return has_fault(rig(), kCommandRejected, t0, "vx_mps"); }))
      << rig().error();
  ASSERT_TRUE(rig().pump_daemon_time(0.2)) << rig().error();
  for (const dds::RobotStateMsg& s : rig().state)
    if (s.t_s >= t0) {
      EXPECT_NE(s.mode, dds::RobotMode::kWalk) << "walked on a rejected command at t " << s.t_s;
      EXPECT_EQ(s.cmd_vx_mps, 0.0);
    }
}

// Walks at 0.3 then 0.7 m/s through `cmd`, recording everything; then record -> plot.
TEST_F(TelemetryHil, CommandChangesWalkingSpeedAndRecordingRoundTrips) {
  const std::string file = rig().dir() + "/run.jsonl";
  scenario::ChildProcess rec = rig().monitor("record", {"record", file});
  rig().pump_until(1.0, [] { return false; });  // 1 s wall for the recorder's discovery (times out by design)
  const std::size_t first_live = rig().state.size();

  scenario::ChildProcess slow = rig().monitor("cmd_slow", {"cmd", "--vx", "0.3", "--sender", rig().sender()});
  ASSERT_TRUE(rig().pump_until(30.0, [&] { return rig().state.back().mode == dds::RobotMode::kWalk; })) << rig().error();
  ASSERT_TRUE(rig().pump_daemon_time(1.5)) << rig().error();
  const double v_slow = rig().mean_vx_heading(0.5);
  EXPECT_NEAR(rig().state.back().cmd_vx_mps, 0.3, 1e-12);
  EXPECT_GT(v_slow, 0.1);
  EXPECT_LT(v_slow, 0.5);

  scenario::ChildProcess fast = rig().monitor("cmd_fast", {"cmd", "--vx", "0.7", "--sender", rig().sender()});
  slow.send_signal(SIGKILL);
  ASSERT_TRUE(rig().pump_until(30.0, [&] { return rig().state.back().cmd_vx_mps == 0.7; })) << rig().error();
  ASSERT_TRUE(rig().pump_daemon_time(1.5)) << rig().error();
  const double v_fast = rig().mean_vx_heading(0.5);
  EXPECT_EQ(rig().state.back().mode, dds::RobotMode::kWalk);
  EXPECT_GT(v_fast, v_slow + 0.2) << "slow " << v_slow << " fast " << v_fast;
  EXPECT_GT(v_fast, 0.4);
  fast.send_signal(SIGINT);  // leaves walk with one stand command
  ASSERT_TRUE(fast.wait(10.0));
  EXPECT_EQ(fast.status(), 0);
  ASSERT_TRUE(rig().pump_until(20.0, [&] { return rig().state.back().mode == dds::RobotMode::kStand; })) << rig().error();

  // record: SIGINT flushes and closes; plot: the plotted numbers are the live ones.
  rec.send_signal(SIGINT);
  ASSERT_TRUE(rec.wait(10.0));
  ASSERT_EQ(rec.status(), 0) << rec.log_tail(5);
  const std::string out = rig().dir() + "/plots";
  ASSERT_EQ(rig().run_monitor("plot", {"plot", file, "--out", out}, 120.0), 0);
  for (const char* png : {"velocity.png", "height.png", "attitude.png", "contact_forces.png"})
    EXPECT_GT(std::ifstream(out + "/" + png, std::ios::binary | std::ios::ate).tellg(), 10000) << png;

  // plot_state.csv: t_s,tick,mode,vx_cmd_mps,vx_est_mps,...,z_est_m (column 9),...
  std::ifstream csv(out + "/plot_state.csv");
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.rfind("t_s,tick,mode,vx_cmd_mps,vx_est_mps,", 0), 0u) << line;
  std::map<long long, std::vector<std::string>> rows;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 15u) << line;
    rows[std::stoll(f[1])] = f;
  }
  // The live samples since the walk started are in the recording, with the same numbers
  // (10 significant digits in the recording).
  // Best effort, keep last 1: the recorder and this reader may each miss a sample the other
  // got, so the samples both hold are compared, and they must be nearly all of them.
  int compared = 0, live = 0;
  for (std::size_t i = first_live; i < rig().state.size(); ++i) {
    const dds::RobotStateMsg& s = rig().state[i];
    ++live;
    const auto it = rows.find(s.tick);
    if (it == rows.end()) continue;
    const std::vector<std::string>& f = it->second;
    EXPECT_EQ(f[2], dds::to_string(s.mode));
    EXPECT_NEAR(std::stod(f[0]), s.t_s, 1e-9 * std::max(1.0, s.t_s));
    EXPECT_NEAR(std::stod(f[3]), s.cmd_vx_mps, 1e-9);
    EXPECT_NEAR(std::stod(f[4]), vx_heading(s), 1e-8);
    EXPECT_NEAR(std::stod(f[9]), s.p_WB_m[2], 1e-9);
    EXPECT_NEAR(std::stod(f[13]), s.f_c_est_W[3], 1e-9 * std::max(1.0, std::abs(s.f_c_est_W[3])));
    ++compared;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GE(compared, 0.9 * live) << "the recording lacks more than 10 % of the live samples";
}

TEST_F(TelemetryHil, DeadmanStopsTheRobot) {
  scenario::ChildProcess walk = rig().monitor("cmd_deadman", {"cmd", "--vx", "0.5", "--sender", rig().sender()});
  ASSERT_TRUE(rig().pump_until(30.0, [&] { return rig().state.back().mode == dds::RobotMode::kWalk; })) << rig().error();
  ASSERT_TRUE(rig().pump_daemon_time(1.0)) << rig().error();
  // The remote dies without a word: no stand command, only silence.
  walk.send_signal(SIGKILL);
  ASSERT_TRUE(walk.wait(5.0));
  ASSERT_TRUE(rig().pump_daemon_time(0.0)) << rig().error();
  const double t_kill = rig().now_daemon_s();
  ASSERT_TRUE(rig().pump_until(30.0, [&] { return rig().state.back().mode == dds::RobotMode::kStand; })) << rig().error();
  const double t_stand = rig().now_daemon_s();
  // The telemetry loop writes the faults it has popped before the state samples it pops next, so
  // the stand's state sample can come a telemetry period before the deadman's fault event.
  EXPECT_TRUE(rig().pump_until(5.0, [&] { return has_fault(rig(), kDeadman, t_kill - 0.6); }))
      << "no deadman fault event on strider/faults after t " << t_kill - 0.6 << " s: " << rig().error();
  // The last command reached the daemon at most a deadman earlier than the kill was seen here;
  // command.deadman_s = 0.5 s later it stops (lockstep: the daemon runs on while we look).
  EXPECT_LT(t_stand - t_kill, 0.5 + 0.3);
  EXPECT_EQ(rig().state.back().cmd_vx_mps, 0.0);
  ASSERT_TRUE(rig().pump_daemon_time(1.0)) << rig().error();
  EXPECT_LT(std::abs(rig().mean_vx_heading(0.3)), 0.15) << "still moving after the deadman";
}

TEST_F(TelemetryHil, EstopWorksFromWalk) {
  scenario::ChildProcess walk = rig().monitor("cmd_walk", {"cmd", "--vx", "0.4", "--sender", rig().sender()});
  ASSERT_TRUE(rig().pump_until(30.0, [&] { return rig().state.back().mode == dds::RobotMode::kWalk; })) << rig().error();
  ASSERT_TRUE(rig().pump_daemon_time(0.3)) << rig().error();
  const double t0 = rig().now_daemon_s();
  ASSERT_EQ(rig().run_monitor("cmd_estop", {"cmd", "--estop", "--sender", rig().sender()}, 30.0), 0);
  ASSERT_TRUE(rig().pump_until(20.0, [&] { return rig().state.back().mode == dds::RobotMode::kEstop; })) << rig().error();
  ASSERT_TRUE(rig().pump_until(10.0, [&] { return has_fault(rig(), kOperatorEstop, t0); })) << rig().error();
  // Walk commands keep coming: estop stays.
  ASSERT_TRUE(rig().pump_daemon_time(0.3)) << rig().error();
  EXPECT_EQ(rig().state.back().mode, dds::RobotMode::kEstop);

  // strider/faults is transient-local keep-all: a monitor started now still gets every fault
  // event of the run (the rejection, the deadman, the estop), in order.
  std::string out;
  ASSERT_EQ(rig().run_monitor("once_late", {"--once", "--json", "--timeout", "20"}, 60.0, &out), 0) << out;
  const std::size_t rejected = out.find("command_rejected: "), deadman = out.find("deadman: "),
                    estop = out.find("operator_estop: ");
  ASSERT_NE(rejected, std::string::npos) << out;
  ASSERT_NE(deadman, std::string::npos) << out;
  ASSERT_NE(estop, std::string::npos) << out;
  EXPECT_LT(rejected, deadman);
  EXPECT_LT(deadman, estop);
  EXPECT_NE(out.find("\"mode\": \"estop\""), std::string::npos);
}

}  // namespace
}  // namespace strider::monitor::test
