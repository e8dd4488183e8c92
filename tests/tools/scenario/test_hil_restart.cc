// Process faults in lockstep HIL (labels hil, fault): strider-plant killed mid-walk and
// started again on the same buses, striderd killed mid-walk and started again while the plant
// runs. The processes are the test's (HilProcesses); the operator sends commands on receipt
// every 10 ms of wall time and keeps asking for walk throughout. docs/safety.md has the table.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "daemon/supervisor/fault.h"
#include "tests/tools/scenario/hil_processes.h"
#include "tests/tools/scenario/hil_test_util.h"

namespace strider::scenario {
namespace {

namespace th = test_hil;
using daemon::FaultCode;
constexpr double kPeriod = th::kServoPeriod_s;
constexpr double kOnset = 1.2;      // s: walking at 0.5 m/s by then (fault_walk's profile)
constexpr double kWallBudget = 120; // s: any single wait; a loaded 2-core host is slow, never this slow

const th::FaultLine* first_after(const std::vector<th::FaultLine>& log, int code, double t_s, bool active,
                                 const std::string& text = "") {
  for (const th::FaultLine& l : log)
    if (l.code == code && l.active == active && l.t_s >= t_s - 1e-9 && l.text.find(text) != std::string::npos) return &l;
  return nullptr;
}

// The state lines (code 17) of a fault log, in order ("walk -> damp", ...).
std::vector<th::FaultLine> state_lines(const std::vector<th::FaultLine>& log) {
  std::vector<th::FaultLine> v;
  for (const th::FaultLine& l : log)
    if (l.code == th::code(FaultCode::kStateChange)) v.push_back(l);
  return v;
}

// Mean forward base velocity (ground truth) over plant time [t0, t1].
double mean_vx(const std::vector<TruthSample>& truth, double t0, double t1, int* n_out = nullptr) {
  double sum = 0.0;
  int n = 0;
  for (const TruthSample& s : truth)
    if (s.t_s >= t0 && s.t_s <= t1) sum += s.v_WB_W.x(), ++n;
  if (n_out) *n_out = n;
  return n > 0 ? sum / n : 0.0;
}

// The plant is killed mid-walk (--kill-at: SIGKILL at plant time kOnset, after answering the
// SYNC before it); the daemon follows the runner's timed walk (as run_hil plays it) until then.
// In lockstep the daemon's clock was the plant's; with nobody answering, its ticks fall back to
// the real-time period. Every node misses its TPDOs: node_silent after 3 periods, damping in
// that tick. A new plant on the same buses boots its nodes: the daemon sees boot-ups of nodes
// that were operational (node_rebooted), starts them again, their feedback returns, and it
// stays damped although the operator asks for walk. Leaving damping takes an explicit
// operator stand; on the restarted robot, which has fallen under damping by then, the
// supervisor refuses it (stand_refused: the base is not upright, or a joint resting on its
// stop keeps flickering past its limit margin), or, where a stand is taken, the controller's
// plausibility checks damp it again at once: it never stands.
TEST(HilRestart, PlantKilledMidWalkDampsAndARestartedPlantNeedsAnOperatorStand) {
  HilOptions o = th::options();
  const Scenario walk = th::fault_walk(kOnset + 1.0);
  th::HilProcesses h(o);
  h.start_plant("first", {"--kill-at", std::to_string(kOnset)});
  h.start_daemon("run", {"--timed-commands", "--auto-stand"});
  ASSERT_TRUE(h.play_timed(walk, kOnset + 0.1)) << "striderd did not subscribe to strider/command";
  const std::string run = h.dir("run");

  ASSERT_TRUE(h.plant().wait(kWallBudget)) << "the plant did not reach its kill time";
  EXPECT_EQ(h.plant().status(), 128 + SIGKILL) << h.plant().log_tail(4);
  ASSERT_TRUE(h.wait_until([&] { return th::first_time(th::read_fault_log(run), th::code(FaultCode::kNodeSilent)) >= 0; },
                           kWallBudget))
      << "no node_silent after the plant was killed";
  // Without a plant the daemon goes on (real-time paced; at the timed stream's end it waits
  // command_wait_s for more, then free-runs) and keeps reporting its state.
  dds::RobotStateMsg s0, s1;
  ASSERT_TRUE(h.wait_until([&] { return h.latest_state(s0) && s0.t_s > kOnset + 0.2; }, kWallBudget));
  ASSERT_TRUE(h.wait_until([&] { return h.latest_state(s1) && s1.t_s > s0.t_s + 0.2; }, kWallBudget))
      << "the daemon's clock stopped without a plant";
  EXPECT_EQ(s1.mode, dds::RobotMode::kDamp);
  EXPECT_TRUE(h.daemon().running());
  h.operator_sends(dds::CommandMode::kWalk, [](double) { return 0.5; });  // on receipt from now

  // The plant comes back (a new process: the robot powered on again at its start pose).
  const double t_restart = s1.t_s;
  h.start_plant("second", {"--seed", "2"});  // runs until the test stops it
  // The boot-ups: the daemon damps on (stays in) node_rebooted while the operator asks for walk.
  ASSERT_TRUE(h.wait_until(
      [&] { return first_after(th::read_fault_log(run), th::code(FaultCode::kNodeRebooted), t_restart, true) != nullptr; },
      kWallBudget))
      << "the restarted plant's boot-ups were not seen";
  // Under damping the restarted robot sinks and sits down (0.7 s of plant time: knees past
  // their limits, base at 0.2 m). The operator keeps asking for walk for 1.2 s of daemon time,
  // then asks for stand.
  {
    const double t_boot = first_after(th::read_fault_log(run), th::code(FaultCode::kNodeRebooted), t_restart, true)->t_s;
    ASSERT_TRUE(h.wait_for_daemon_time(t_boot + 1.2, kWallBudget));
  }
  const long walks_sent = h.commands_sent();
  h.operator_sends(dds::CommandMode::kStand, [](double) { return 0.0; });
  dds::RobotStateMsg s2;
  ASSERT_TRUE(h.latest_state(s2));
  EXPECT_EQ(s2.mode, dds::RobotMode::kDamp) << "left damping on its own";
  const double t_stand = s2.t_s;
  EXPECT_GT(walks_sent, 10) << "the operator did not ask for walk while the plant was away";
  // The operator's commands reach the lockstep daemon when its telemetry thread (normal
  // scheduling, below the lockstep's SCHED_FIFO threads) gets the CPU: waited for, not timed.
  const auto stand_seen = [&] {
    const auto l = th::read_fault_log(run);
    return first_after(l, th::code(FaultCode::kStandRefused), t_stand, true) != nullptr ||
           first_after(l, th::code(FaultCode::kStateChange), t_stand, true, "damp -> stand_up") != nullptr;
  };
  ASSERT_TRUE(h.wait_until(stand_seen, kWallBudget)) << "the operator's stand never reached the supervisor";
  // Standing for longer than safety.stand_clear_s (0.2 s): a fault's hold has run out.
  ASSERT_TRUE(h.latest_state(s2));
  ASSERT_TRUE(h.wait_for_daemon_time(s2.t_s + 0.6, kWallBudget));
  EXPECT_EQ(h.plant().terminate(10.0), 0) << h.plant().log_tail(4);
  EXPECT_EQ(h.daemon().terminate(10.0), 0) << "striderd did not exit cleanly on SIGTERM:\n" << h.daemon().log_tail(8);

  const auto log = th::read_fault_log(run);
  const double t_silent = th::first_time(log, th::code(FaultCode::kNodeSilent));
  EXPECT_GE(t_silent, kOnset - 1e-9);
  EXPECT_LE(t_silent - kOnset, 3 * kPeriod + 1e-6) << "3 missing TPDOs (safety.node_silent_periods)";
  const auto states = state_lines(log);
  // Walking at the kill ("stand -> walk", or "stand_up -> walk" when the walk request waited
  // for the stand-up); damp in the tick of node_silent; nothing else until the operator's stand.
  std::size_t k = states.size();
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].t_s < kOnset && states[i].text.size() > 8 &&
        states[i].text.compare(states[i].text.size() - 8, 8, " -> walk") == 0)
      k = i;
  ASSERT_LT(k, states.size()) << "never walked before the kill";
  const th::FaultLine* back = first_after(log, th::code(FaultCode::kNodeSilent), t_restart, false);
  ASSERT_NE(back, nullptr) << "the restarted plant's feedback did not come back";
  const th::FaultLine* boot = first_after(log, th::code(FaultCode::kNodeRebooted), t_restart, true);
  ASSERT_NE(boot, nullptr);
  ASSERT_GE(states.size(), k + 2) << "expected walk -> damp";
  EXPECT_EQ(states[k + 1].text, "walk -> damp");
  EXPECT_NEAR(states[k + 1].t_s, t_silent, 1e-9) << "damping must start in the tick node_silent is detected";
  // Nothing until the operator's stand, through the restart and the walk requests ...
  if (states.size() > k + 2) {
    EXPECT_GT(states[k + 2].t_s, t_stand - 1e-9) << "left damping before the operator's stand: " << states[k + 2].text;
  }
  // ... then the stand is refused while the base is not upright or a damping fault was active
  // within stand_clear_s (one stand_refused per reason), or taken, and the controller's
  // plausibility checks (a joint past its limit) damp it in the next tick. It never stands or
  // walks again.
  int refusals = 0;
  for (const auto& l : log)
    if (l.code == th::code(FaultCode::kStandRefused)) {
      EXPECT_GE(l.t_s, t_stand - 1e-9);
      EXPECT_EQ(l.text.rfind("stand refused: ", 0), 0u) << l.text;
      ++refusals;
    }
  int stand_ups = 0;
  for (std::size_t i = k + 2; i < states.size(); ++i) {
    if (states[i].text != "damp -> stand_up") {
      ADD_FAILURE() << "after the restart: " << states[i].text << " at " << states[i].t_s;
      continue;
    }
    ++stand_ups;
    ASSERT_LT(i + 1, states.size()) << "stayed in stand_up";
    EXPECT_EQ(states[i + 1].text, "stand_up -> damp");
    EXPECT_LE(states[i + 1].t_s - states[i].t_s, 2 * kPeriod + 1e-6);
    bool cause = false;
    for (const auto& l : log)
      if (l.active && std::abs(l.t_s - states[i + 1].t_s) < 1e-9 &&
          (l.code == th::code(FaultCode::kEstimatorImplausible) || l.code == th::code(FaultCode::kJointLimit)))
        cause = true;
    EXPECT_TRUE(cause) << "stand_up -> damp at " << states[i + 1].t_s << " without estimator_implausible or joint_limit";
    ++i;
  }
  EXPECT_GE(stand_ups + refusals, 1) << "the operator's stand was neither taken nor refused";
  // Ground truth of the second plant: the damped robot sat down and stayed down.
  const std::vector<TruthSample> second = read_truth_csv(h.dir("second") + "/truth.csv");
  ASSERT_FALSE(second.empty());
  EXPECT_GT(second.back().t_s, 1.2);
  EXPECT_LT(second.back().p_WB.z(), 0.4);
  std::printf("plant killed at %.3f s: node_silent %.3f s, damp %.3f s; restarted plant's boot-up seen at %.3f s, "
              "feedback back at %.3f s; operator stand from %.3f s: %d refusals, %d stand-ups, each damped again; base "
              "height at the end %.2f m\n",
              kOnset, t_silent, states[k + 1].t_s, boot->t_s, back->t_s, t_stand, refusals, stand_ups,
              second.back().p_WB.z());
}

// The daemon is killed mid-walk (SIGKILL) while the plant runs (in lockstep the plant's clock
// stops with the SYNCs), and a new striderd with `second_args` starts on the same buses while
// the operator asks for walk at 0.5 m/s. Returns the new daemon's state lines and the plant's
// truth; v_before / v_after: mean forward base velocity before the kill and over the last 1 s.
struct DaemonRestart {
  std::vector<std::string> states;
  std::vector<TruthSample> truth;
  double v_before = 0.0, v_after = 0.0;
};

DaemonRestart kill_and_restart_daemon(const std::vector<std::string>& second_args) {
  DaemonRestart out;
  HilOptions o = th::options();
  const Scenario walk = th::fault_walk(kOnset + 1.0);
  th::HilProcesses h(o);
  constexpr double kStreamEnd = 1.6;  // s: the first daemon's timed walk (it waits there for more)
  constexpr double kAfter = 2.0;      // s of daemon time under the second daemon
  h.start_plant("plant", {});
  h.start_daemon("first", {"--timed-commands", "--auto-stand"});
  EXPECT_TRUE(h.play_timed(walk, kStreamEnd)) << "striderd did not subscribe to strider/command";
  dds::RobotStateMsg s;
  EXPECT_TRUE(h.wait_for_daemon_time(kStreamEnd - 0.05, kWallBudget)) << h.daemon().log_tail(8);
  EXPECT_TRUE(h.latest_state(s));
  EXPECT_EQ(s.mode, dds::RobotMode::kWalk) << "not walking at the kill";
  EXPECT_TRUE(h.daemon().send_signal(SIGKILL));
  EXPECT_TRUE(h.daemon().wait(10.0));
  EXPECT_EQ(h.daemon().status(), 128 + SIGKILL);

  h.operator_sends(dds::CommandMode::kWalk, [](double) { return 0.5; });
  h.start_daemon("second", second_args);
  EXPECT_TRUE(h.wait_for_daemon_time(kAfter, kWallBudget)) << h.daemon().log_tail(8);
  EXPECT_GT(h.commands_sent(), 10) << "the operator did not ask for walk";
  EXPECT_EQ(h.daemon().terminate(10.0), 0) << "striderd did not exit cleanly on SIGTERM:\n" << h.daemon().log_tail(8);
  EXPECT_EQ(h.plant().terminate(10.0), 0);

  for (const auto& l : state_lines(th::read_fault_log(h.dir("second")))) out.states.push_back(l.text);
  // Plant time = the first daemon's time up to the kill (kStreamEnd at most), then the second's.
  out.truth = read_truth_csv(h.dir("plant") + "/truth.csv");
  if (out.truth.empty()) return out;
  int n_before = 0, n_after = 0;
  out.v_before = mean_vx(out.truth, kOnset, kStreamEnd - 0.1, &n_before);
  const double t_end = out.truth.back().t_s;
  out.v_after = mean_vx(out.truth, t_end - 1.0, t_end, &n_after);
  EXPECT_GT(n_before, 100);
  EXPECT_GT(n_after, 400);
  EXPECT_GT(t_end, kOnset + kAfter - 0.2) << "the plant did not run on under the second daemon";
  EXPECT_GT(out.v_before, 0.3) << "the robot was not walking before the kill";
  std::string seq;
  for (const auto& x : out.states) seq += " | " + x;
  std::printf("second daemon%s:%s; mean vx before the kill %.3f m/s, in the last 1 s %.3f m/s\n",
              second_args.empty() ? "" : (" " + second_args[0]).c_str(), seq.c_str(), out.v_before, out.v_after);
  return out;
}

// striderd started again (by hand, with its defaults) resets the nodes (NMT), starts them and
// comes up in damping although the operator asks for walk: no stand_up, no walk; the robot
// does not walk (ground truth: what moves the base is the damped robot sinking and sitting
// down). systemd/striderd.service passes --start-damped, the same as the default.
TEST(HilRestart, DaemonKilledMidWalkComesBackDampedAndTheRobotDoesNotWalk) {
  const DaemonRestart r = kill_and_restart_daemon({});
  EXPECT_EQ(r.states, (std::vector<std::string>{"init -> wait_nodes", "wait_nodes -> damp"}));
  EXPECT_LT(r.v_after, 0.15) << "the robot moves forward under the restarted daemon";
  RecordProperty("v_before_mps", std::to_string(r.v_before));
  RecordProperty("v_after_mps", std::to_string(r.v_after));
}

// With --auto-stand (for a robot known to be at its start pose, e.g. a fresh plant) striderd
// stands up at once, i.e. controls the robot (and walks on a live walk stream if the robot is
// still on its feet): what the option must not be used for. Asserted only up to stand_up
// (what follows depends on the robot's pose at the kill); the rest is printed, docs/safety.md
// "Process faults" quotes it.
TEST(HilRestart, DaemonRestartedWithAutoStandTakesControlAtOnce) {
  const DaemonRestart r = kill_and_restart_daemon({"--auto-stand"});
  ASSERT_GE(r.states.size(), 2u);
  EXPECT_EQ(r.states[0], "init -> wait_nodes");
  EXPECT_EQ(r.states[1], "wait_nodes -> stand_up");
}

}  // namespace
}  // namespace strider::scenario
