// Node and sensor faults in lockstep HIL (labels hil, fault): each is injected by strider-plant
// into a walking robot, and the daemon damps within its documented reaction time, logs the
// fault with its time, cause and source, and keeps running and logging to the end.
// Times come from the daemon's faults.log (daemon time = plant time in lockstep).
// docs/safety.md has the table of faults; test_hil_faults_system covers the bus, the solvers,
// the estimator and process restarts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "control/robot/load_robot_config.h"
#include "daemon/supervisor/fault.h"
#include "daemon/supervisor/sensor_plausibility.h"
#include "tests/support/test_paths.h"
#include "tests/tools/scenario/hil_test_util.h"

namespace strider::scenario {
namespace {

using daemon::FaultCode;
using test_hil::code;
using test_hil::damp_time;
using test_hil::first_line;
using test_hil::first_time;
constexpr double kPeriod = test_hil::kServoPeriod_s;
constexpr double kOnset = 1.5;     // s: walking at 0.5 m/s by then
constexpr double kDuration = 2.2;  // s
constexpr double kShortOnset = 1.2;     // s: walking (stepping, accelerating) by then
constexpr double kShortDuration = 1.6;  // s

// CAN-map node index of a node name (config/can/can_map.yaml order).
int node_index(const std::string& name) {
  static const char* kNodes[] = {"l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "r_hip_yaw",
                                 "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch", "imu"};
  for (int i = 0; i < 11; ++i)
    if (name == kNodes[i]) return i;
  return -1;
}

// One node fault: plant option `option NODE@T[:arg]`; the daemon must raise `expect` for that
// node (with `why` in its text) within `within_s` of the onset and damp in the same tick.
struct NodeFaultCase {
  std::string option, node, arg;
  FaultCode expect;
  std::string why;
  double within_s;
  double early_s = 0.0;  ///< may be seen this much before the onset (lockstep ordering, see the reboot test)
};

std::vector<test_hil::FaultLine> run_node_fault(const NodeFaultCase& c, int expected_source) {
  HilOptions o = test_hil::options();
  o.plant_args = {c.option, c.node + "@" + std::to_string(kShortOnset) + (c.arg.empty() ? "" : ":" + c.arg)};
  const HilResult r = run_hil(test_hil::fault_walk(kShortDuration), o);
  test_hil::expect_daemon_kept_running(r, kShortDuration);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const test_hil::FaultLine* f = first_line(log, code(c.expect));
  EXPECT_NE(f, nullptr) << "no " << daemon::to_string(c.expect) << " fault";
  if (!f) return log;
  EXPECT_GE(f->t_s, kShortOnset - c.early_s - 1e-9) << "raised before the onset: " << f->text;
  EXPECT_LE(f->t_s - kShortOnset, c.within_s + 1e-6) << f->text;
  EXPECT_EQ(f->source, expected_source) << f->text;
  EXPECT_NE(f->text.find(c.why), std::string::npos) << "cause: '" << f->text << "', expected it to name " << c.why;
  test_hil::expect_damped_at(log, f->t_s);
  return log;
}

TEST(HilFaults, SilencedValveNodeDampsWithinThreePeriods) {
  HilOptions o = test_hil::options();
  o.plant_args = {"--silence", "l_knee@" + std::to_string(kOnset)};
  const HilResult r = run_hil(test_hil::fault_walk(kDuration), o);
  test_hil::expect_daemon_kept_running(r, kDuration);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_fault = first_time(log, code(FaultCode::kNodeSilent));
  const double t_damp = damp_time(log);
  ASSERT_GE(t_fault, kOnset) << "no node_silent fault after the onset";
  EXPECT_LE(t_fault - kOnset, 3 * kPeriod + 1e-6);  // 3 missing TPDOs (safety.node_silent_periods)
  EXPECT_GE(t_damp, t_fault);
  EXPECT_LE(t_damp - kOnset, 3 * kPeriod + 1e-6);
  const test_hil::FaultLine* f = first_line(log, code(FaultCode::kNodeSilent));
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->source, 3) << "l_knee is CAN-map node 3";
  EXPECT_NE(f->text.find("stopped sending"), std::string::npos) << f->text;
}

TEST(HilFaults, StaleImuDampsWithinThreePeriodsAndIsReported) {
  HilOptions o = test_hil::options();
  o.plant_args = {"--silence", "imu@" + std::to_string(kOnset)};
  const HilResult r = run_hil(test_hil::fault_walk(kDuration), o);
  test_hil::expect_daemon_kept_running(r, kDuration);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_stale = first_time(log, code(FaultCode::kImuStale));
  const double t_damp = damp_time(log);
  // The IMU's last sample is from the onset's previous tick; older than 5 ms (safety.imu_max_age_s)
  // 6 ticks later. The node-silent check (3 missing TPDOs) has damped before that.
  ASSERT_GE(t_stale, kOnset);
  EXPECT_LE(t_stale - kOnset, 0.005 + 2 * kPeriod + 1e-6);
  ASSERT_GE(t_damp, kOnset);
  EXPECT_LE(t_damp - kOnset, 3 * kPeriod + 1e-6);
}

TEST(HilFaults, SilencedFootMotorDampsWithinThreePeriods) {
  run_node_fault({"--silence", "l_ankle_pitch", "", FaultCode::kNodeSilent, "stopped sending", 3 * kPeriod},
                 node_index("l_ankle_pitch"));
}

// A node reboots (power glitch): boot-up, then pre-operational without feedback, its state
// lost. The daemon damps on the boot-up, starts the node again (NMT start) and stays damped.
// The plant reboots it on stepping to the onset, right after answering the previous SYNC, so
// the boot-up may reach the daemon in the tick before the onset.
TEST(HilFaults, RebootedNodeDampsAndIsStartedAgainWhileTheRobotStaysDamped) {
  const auto log = run_node_fault(
      {"--reboot", "r_knee", "", FaultCode::kNodeRebooted, "booted while running", kPeriod, kPeriod}, node_index("r_knee"));
  // Its feedback came back: any node_silent after the boot-up was cleared again.
  bool silent = false;
  for (const auto& l : log)
    if (l.code == code(FaultCode::kNodeSilent) && l.t_s >= kShortOnset - kPeriod) silent = l.active;
  EXPECT_FALSE(silent) << "the node's feedback never came back after NMT start";
}

// Heartbeat loss alone: r_hip_roll stops its producer heartbeat (50 Hz, on plant times that
// are multiples of 20 ms) and keeps sending its TPDOs. The daemon times it out after
// can.node_heartbeat_timeout_s = 50 ms without one: the last heartbeat came 0..20 ms before
// the onset, so 30..51 ms after it (one tick earlier when the heartbeat, sent as the plant
// steps, reaches the daemon still collecting the previous tick). No node_silent: its feedback
// never stopped.
TEST(HilFaults, HeartbeatLossAloneDampsAfterTheHeartbeatTimeout) {
  const auto log = run_node_fault(
      {"--no-heartbeat", "r_hip_roll", "", FaultCode::kNodeHeartbeatLost, "heartbeat lost", 0.050 + 2 * kPeriod},
      node_index("r_hip_roll"));
  const double t = first_time(log, code(FaultCode::kNodeHeartbeatLost));
  EXPECT_GE(t - kShortOnset, 0.030 - kPeriod - 1e-6) << "timed out before 50 ms without a heartbeat";
  EXPECT_LT(first_time(log, code(FaultCode::kNodeSilent)), 0.0) << "its TPDOs went on: not a silent node";
}

// An EMCY frame (CiA 301 0x7300 sensor error, strider fault code 3 encoder fault) from a valve
// node while walking: the node reports a fault of its own and may no longer follow its
// set-points, so the daemon damps in the tick it arrives (as for a reboot, possibly the tick
// before the onset step). The fault text carries the error and fault codes.
TEST(HilFaults, EmcyFromANodeDampsInTheTickItArrives) {
  run_node_fault({"--emcy", "l_hip_pitch", "0x7300:3", FaultCode::kNodeEmcy, "EMCY 0x7300 (strider fault code 3)", kPeriod,
                  kPeriod},
                 node_index("l_hip_pitch"));
}

// Garbage: the node keeps sending, every TPDO1 is refused (and counted) by RobotBus, and the
// node counts as missing: node_silent after 3 cycles, its cause the codec's refusal.
TEST(HilFaults, WrongDlcFramesCountAsMissingAndDamp) {
  run_node_fault({"--garbage", "r_knee", "dlc", FaultCode::kNodeSilent, "wrong_dlc", 3 * kPeriod}, node_index("r_knee"));
}

TEST(HilFaults, OutOfRangeFieldFramesCountAsMissingAndDamp) {
  run_node_fault({"--garbage", "l_hip_pitch", "range", FaultCode::kNodeSilent, "out_of_range", 3 * kPeriod},
                 node_index("l_hip_pitch"));
}

TEST(HilFaults, FrozenCounterFramesCountAsMissingAndDamp) {
  run_node_fault({"--garbage", "l_hip_roll", "frozen", FaultCode::kNodeSilent, "stale_counter", 3 * kPeriod},
                 node_index("l_hip_roll"));
}

// A TPDO1 one cycle late arrives after the next SYNC with the old counter: refused as stale,
// so a node whose frames miss their deadline is a missing node (in real time the deadline is
// can.feedback_timeout_s after SYNC; in lockstep the next SYNC).
TEST(HilFaults, FeedbackPastItsDeadlineCountsAsMissingAndDamps) {
  run_node_fault({"--delay", "r_hip_yaw", "", FaultCode::kNodeSilent, "stale_counter", 3 * kPeriod},
                 node_index("r_hip_yaw"));
}

// Stuck sensor: l_knee's node keeps sending with an advancing counter, its values frozen. Both
// chamber pressures repeat bit for bit; with the robot YAML's noise (20 kPa on 6.1 kPa steps)
// N identical samples (N from stuck_sample_count, 6 for 1000 h between false alarms) are a
// fault: N - 1 periods after the onset (the first frozen sample repeats the last live one).
TEST(HilFaults, StuckPressureSensorIsDetectedFromItsRepeatsAndDamps) {
  const robot::RobotConfig robot = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  const robot::PressureSensorSpec& p = robot.sensors.pressure;
  const int n = daemon::stuck_sample_count(p.noise_std_Pa, p.resolution_Pa, p.rate_Hz, 8, 1000.0);
  EXPECT_EQ(n, 6) << "docs/safety.md and config/striderd.yaml quote 6 samples";
  run_node_fault({"--stuck", "l_knee", "", FaultCode::kSensorStuck, "frozen", (n - 1) * kPeriod}, 3);  // joint 3
}

// A transducer offset of +25 MPa: the reading is above supply (21 MPa) + margin (2 MPa).
TEST(HilFaults, ChamberPressureAboveSupplyDampsInTheTickItArrives) {
  run_node_fault({"--pressure-offset", "r_hip_pitch", "25e6", FaultCode::kPressureImplausible, "MPa", kPeriod},
                 6);  // joint 6 (kHydraulicJointNames order)
}

// An open-wire transducer reads below its range (the wire carries down to -0.1 MPa).
TEST(HilFaults, ChamberPressureBelowTheTransducerRangeDamps) {
  run_node_fault({"--pressure-offset", "l_hip_yaw", "-30e6", FaultCode::kPressureImplausible, "MPa", kPeriod}, 0);
}

TEST(HilFaults, EstopFromWalkDampsWithinThreePeriods) {
  HilOptions o = test_hil::options();
  o.estop_at_s = kOnset;
  const HilResult r = run_hil(test_hil::fault_walk(kDuration), o);
  test_hil::expect_daemon_kept_running(r, kDuration);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_estop = first_time(log, code(FaultCode::kOperatorEstop));
  const double t_state = first_time(log, code(FaultCode::kStateChange), "walk -> estop");
  ASSERT_GE(t_estop, kOnset);
  EXPECT_LE(t_estop - kOnset, 3 * kPeriod + 1e-6);  // applied at its t_apply, in lockstep exactly then
  EXPECT_NEAR(t_state, t_estop, 1e-9);
  // Latched: the commands after it (estop too) never bring it back to walk.
  EXPECT_LT(first_time(log, code(FaultCode::kStateChange), "estop -> "), 0.0);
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
  test_hil::use_config_copy(o, (dir / "strider_soft.yaml").string());

  const HilResult r = run_hil(test_hil::fault_walk(kDuration), o);
  test_hil::expect_daemon_kept_running(r, kDuration);
  const auto log = test_hil::read_fault_log(o.out_dir);
  const double t_fault = first_time(log, code(FaultCode::kJointLimit));
  ASSERT_GE(t_fault, 0.0) << "no joint_limit fault";
  const double t_damp = damp_time(log);
  EXPECT_GE(t_damp, t_fault);
  EXPECT_LE(t_damp - t_fault, 3 * kPeriod + 1e-6);
  const test_hil::FaultLine* f = first_line(log, code(FaultCode::kJointLimit));
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->source, 3) << "l_knee is joint 3";
}

}  // namespace
}  // namespace strider::scenario
