// Bus, solver and estimator faults in lockstep HIL (labels hil, fault): the controller's CAN
// bus goes bus-off and comes back, MPC or THOC solves fail (test hook), the IMU's rate gyro
// fails (estimator divergence). Each: the daemon reacts within its documented time, logs the
// fault with time and cause, keeps running, and stays damped until an operator stand.
// docs/safety.md has the table of faults.
#include <gtest/gtest.h>

#include <string>

#include "daemon/supervisor/fault.h"
#include "tests/tools/scenario/hil_test_util.h"

namespace strider::scenario {
namespace {

namespace th = test_hil;
using daemon::FaultCode;
constexpr double kPeriod = th::kServoPeriod_s;
constexpr double kOnset = 1.2;     // s: walking (stepping, accelerating) by then
constexpr double kDuration = 1.6;  // s

// The left leg's bus goes bus-off for the controller for 0.3 s (wall) and comes back. In
// lockstep the plant's clock stops meanwhile (no SYNC reaches it); the daemon's tick waits for
// the missing feedback (can.lockstep_reply_timeout_s), sees the bus-off (and, counted, the
// recovery) in that tick, damps, and goes on one SYNC ahead of the plant.
TEST(HilFaultsSystem, BusOffDampsAndRecoveryIsReportedButDampingStays) {
  HilOptions o = th::options();
  o.plant_args = {"--bus-off", "left_leg@" + std::to_string(kOnset) + ":0.3"};
  const HilResult r = run_hil(th::fault_walk(kDuration), o);
  // The daemon's clock ran ahead of the plant's while the bus was off, so its log and the
  // plant's truth no longer align by time: only a clean end is checked here.
  EXPECT_EQ(r.error, "") << "the daemon or the plant did not finish cleanly";
  const auto log = th::read_fault_log(o.out_dir);
  const th::FaultLine* off = th::first_line(log, th::code(FaultCode::kBusOff));
  ASSERT_NE(off, nullptr) << "no bus_off fault";
  EXPECT_EQ(off->source, 0) << "left_leg is CAN-map bus 0";
  // The plant steps to kOnset (and the hub takes the bus off) right after answering the SYNC
  // of kOnset - 1 ms, so the daemon may still be collecting that tick's feedback when the
  // error frame arrives: seen in that tick or one of the next two.
  EXPECT_GE(off->t_s, kOnset - kPeriod - 1e-9);
  EXPECT_LE(off->t_s - kOnset, 2 * kPeriod + 1e-6) << "seen at the first drain after the hub's error frame";
  th::expect_damped_at(log, off->t_s);
  bool recovered = false;
  for (const auto& l : log)
    if (l.code == th::code(FaultCode::kBusOff) && !l.active && l.t_s > off->t_s) recovered = true;
  EXPECT_TRUE(recovered) << "bus_off never cleared after the bus came back";
}

// A solver failing every solve from kOnset (striderd.yaml test_hooks `hook`): the controller
// goes on with the last good result for `tolerated` solves of `period_s`, then the supervisor
// damps. The fault comes after more than `tolerated` failures (the first within one solver
// period of the onset, each seen by the servo through THOC within `seen_within_s`).
void expect_bounded_fallback_then_damp(const std::string& hook, FaultCode fault, int tolerated, double period_s,
                                       double seen_within_s) {
  HilOptions o = th::options();
  th::use_config_copy(o, "", "test_hooks:\n  " + hook + ": " + std::to_string(kOnset) + "\n");
  const HilResult r = run_hil(th::fault_walk(kDuration), o);
  th::expect_daemon_kept_running(r, kDuration);
  const auto log = th::read_fault_log(o.out_dir);
  const double t = th::first_time(log, th::code(fault));
  ASSERT_GE(t, 0.0) << "no " << daemon::to_string(fault) << " fault";
  EXPECT_GE(t - kOnset, tolerated * period_s - 1e-6) << "damped before the bounded fallback ran out";
  EXPECT_LE(t - kOnset, (tolerated + 1) * period_s + seen_within_s + 1e-6);
  th::expect_damped_at(log, t);
}

// MPC: safety.mpc_fail_ticks = 5 solves of 10 ms on the last good plan (SrbMpc keeps its last
// good wrenches on a QP failure).
TEST(HilFaultsSystem, MpcFailuresFallBackToTheLastPlanForABoundedTimeThenDamp) {
  expect_bounded_fallback_then_damp("inject_mpc_failure_from_s", FaultCode::kMpcFailed, 5, 0.010, 4 * kPeriod);
}

// THOC: safety.thoc_fail_ticks = 10 solves of 2 ms on the last good torques.
TEST(HilFaultsSystem, ThocFailuresFallBackToTheLastTorquesForABoundedTimeThenDamp) {
  expect_bounded_fallback_then_damp("inject_thoc_failure_from_s", FaultCode::kThocFailed, 10, 0.002, 3 * kPeriod);
}

// Estimator divergence: the IMU's x rate gyro fails with a 20 rad/s offset. The orientation
// filter follows the gyro above its 0.16 Hz crossover (an attitude jump of the IMU's own
// quaternion is filtered out: kp = 1/s), so the estimated roll runs away at ~20 rad/s and
// passes safety.max_abs_roll_pitch_rad (0.8 rad) after ~40 ms; the implausible-estimate
// check damps in that tick.
TEST(HilFaultsSystem, EstimatorDivergenceFromAGyroFaultDamps) {
  HilOptions o = th::options();
  o.plant_args = {"--gyro-bias", "imu@" + std::to_string(kOnset) + ":20"};
  const HilResult r = run_hil(th::fault_walk(kDuration), o);
  th::expect_daemon_kept_running(r, kDuration);
  const auto log = th::read_fault_log(o.out_dir);
  const double t = th::first_time(log, th::code(FaultCode::kEstimatorImplausible));
  ASSERT_GE(t, kOnset - 1e-9) << "no estimator_implausible fault after the onset";
  EXPECT_GE(t - kOnset, 0.030) << "faster than the injected rate can turn the estimate";
  EXPECT_LE(t - kOnset, 0.060 + 1e-6);
  th::expect_damped_at(log, t);
}

}  // namespace
}  // namespace strider::scenario
