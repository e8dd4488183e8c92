// Safety transitions in lockstep HIL (labels hil, fault): a fault or an operator estop takes
// the walking robot to the damping state within 3 servo periods (1 ms each), the fault is
// logged with its time and cause, and the daemon keeps running and reporting to the end.
// Times come from the daemon's faults.log (daemon time = plant time in lockstep).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "daemon/supervisor/fault.h"
#include "tests/support/test_paths.h"
#include "tests/tools/scenario/hil_test_util.h"

namespace strider::scenario {
namespace {

using daemon::FaultCode;
constexpr double kPeriod = 0.001;
constexpr double kOnset = 1.5;   // s: walking at 0.5 m/s by then

Scenario walk() {
  return parse_scenario(R"(
name: hil_fault
duration_s: 2.2
height_m: 0.75
controller: mpc_thoc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.5, shape: quintic}
  - {t: 2.2, vx: 0.5}
)", "hil_fault");
}

// The run ended normally (the daemon exited 0 on SIGTERM at the end) and logged past the fault.
void expect_daemon_kept_running(const HilResult& r) {
  EXPECT_EQ(r.error, "") << "the daemon or the plant did not finish cleanly";
  ASSERT_FALSE(r.run.log.empty());
  EXPECT_GT(r.run.log.back().truth.t_s, 2.1) << "the daemon's log stops early";
}

// Damping reached in the tick of the state change; returns its time (-1 if none).
double damp_time(const std::vector<test_hil::FaultLine>& log, const std::string& to = "-> damp") {
  return test_hil::first_time(log, static_cast<int>(FaultCode::kStateChange), to);
}

TEST(HilFaults, SilencedValveNodeDampsWithinThreePeriods) {
  HilOptions o = test_hil::options();
  o.plant_args = {"--silence", "l_knee@" + std::to_string(kOnset)};
  const HilResult r = run_hil(walk(), o);
  expect_daemon_kept_running(r);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_fault = test_hil::first_time(log, static_cast<int>(FaultCode::kNodeSilent));
  const double t_damp = damp_time(log);
  ASSERT_GE(t_fault, kOnset) << "no node_silent fault after the onset";
  EXPECT_LE(t_fault - kOnset, 3 * kPeriod + 1e-6);  // 3 missing TPDOs (safety.node_silent_periods)
  EXPECT_GE(t_damp, t_fault);
  EXPECT_LE(t_damp - kOnset, 3 * kPeriod + 1e-6);
  for (const auto& l : log)
    if (l.code == static_cast<int>(FaultCode::kNodeSilent) && l.active) {
      EXPECT_EQ(l.source, 3) << "l_knee is CAN-map node 3";
      break;
    }
}

TEST(HilFaults, StaleImuDampsWithinThreePeriodsAndIsReported) {
  HilOptions o = test_hil::options();
  o.plant_args = {"--silence", "imu@" + std::to_string(kOnset)};
  const HilResult r = run_hil(walk(), o);
  expect_daemon_kept_running(r);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_stale = test_hil::first_time(log, static_cast<int>(FaultCode::kImuStale));
  const double t_damp = damp_time(log);
  // The IMU's last sample is from the onset's previous tick; older than 5 ms (safety.imu_max_age_s)
  // 6 ticks later. The node-silent check (3 missing TPDOs) has damped before that.
  ASSERT_GE(t_stale, kOnset);
  EXPECT_LE(t_stale - kOnset, 0.005 + 2 * kPeriod + 1e-6);
  ASSERT_GE(t_damp, kOnset);
  EXPECT_LE(t_damp - kOnset, 3 * kPeriod + 1e-6);
}

TEST(HilFaults, EstopFromWalkDampsWithinThreePeriods) {
  HilOptions o = test_hil::options();
  o.estop_at_s = kOnset;
  const HilResult r = run_hil(walk(), o);
  expect_daemon_kept_running(r);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_estop = test_hil::first_time(log, static_cast<int>(FaultCode::kOperatorEstop));
  const double t_state = test_hil::first_time(log, static_cast<int>(FaultCode::kStateChange), "walk -> estop");
  ASSERT_GE(t_estop, kOnset);
  EXPECT_LE(t_estop - kOnset, 3 * kPeriod + 1e-6);  // applied at its t_apply, in lockstep exactly then
  EXPECT_NEAR(t_state, t_estop, 1e-9);
  // Latched: the commands after it (estop too) never bring it back to walk.
  EXPECT_LT(test_hil::first_time(log, static_cast<int>(FaultCode::kStateChange), "estop -> "), 0.0);
}

// The daemon's robot file has a tighter l_knee limit than the plant's (a soft limit): walking
// flexes the knee past it, and the daemon damps in the tick it sees that.
TEST(HilFaults, JointPastItsLimitDampsInTheSameTick) {
  HilOptions o = test_hil::options();
  namespace fs = std::filesystem;
  const fs::path dir = o.out_dir;
  // URDF copy with l_knee's upper limit 1.26 rad (standing 1.29, walking up to 1.34; the
  // check adds safety.joint_limit_margin_rad = 0.05).
  std::ifstream urdf_in(test::source_path("config/robot/strider.urdf"));
  std::stringstream urdf;
  urdf << urdf_in.rdbuf();
  std::string u = urdf.str();
  const auto knee = u.find("<joint name=\"l_knee\"");
  ASSERT_NE(knee, std::string::npos);
  const auto lim = u.find("upper=\"", knee);
  const auto end = u.find('"', lim + 7);
  u.replace(lim, end - lim + 1, "upper=\"1.2600\"");
  std::ofstream(dir / "strider_soft.urdf") << u;
  std::ifstream robot_in(test::source_path("config/robot/strider.yaml"));
  std::stringstream robot;
  robot << robot_in.rdbuf();
  const std::string rob = std::regex_replace(robot.str(), std::regex("urdf: strider.urdf"),
                                             "urdf: " + (dir / "strider_soft.urdf").string());
  std::ofstream(dir / "strider_soft.yaml") << rob;
  std::ifstream cfg_in(o.daemon_config);
  std::stringstream cfg;
  cfg << cfg_in.rdbuf();
  const std::string conf_dir = test::source_path("config");
  std::string c = std::regex_replace(cfg.str(), std::regex("robot: robot/strider.yaml"),
                                     "robot: " + (dir / "strider_soft.yaml").string());
  c = std::regex_replace(c, std::regex("controller: controller/"), "controller: " + conf_dir + "/controller/");
  c = std::regex_replace(c, std::regex("can_map: can/"), "can_map: " + conf_dir + "/can/");
  c = std::regex_replace(c, std::regex("config: dds/"), "config: " + conf_dir + "/dds/");
  o.daemon_config = (dir / "striderd_soft.yaml").string();
  std::ofstream(o.daemon_config) << c;

  const HilResult r = run_hil(walk(), o);
  expect_daemon_kept_running(r);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_fault = test_hil::first_time(log, static_cast<int>(FaultCode::kJointLimit));
  ASSERT_GE(t_fault, 0.0) << "no joint_limit fault";
  const double t_damp = damp_time(log);
  EXPECT_GE(t_damp, t_fault);
  EXPECT_LE(t_damp - t_fault, 3 * kPeriod + 1e-6);
  for (const auto& l : log)
    if (l.code == static_cast<int>(FaultCode::kJointLimit) && l.active) {
      EXPECT_EQ(l.source, 3) << "l_knee is joint 3";
      break;
    }
}

}  // namespace
}  // namespace strider::scenario
