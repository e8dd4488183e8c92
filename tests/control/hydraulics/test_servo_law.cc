// Hydraulic servo law in closed loop with the plant's actuator model at 1 kHz:
// torque steps on a blocked and on a moving joint; saturation and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "control/hydraulics/servo_law.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/hydraulics/hydraulic_actuator.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_paths.h"

namespace strider::hydraulics {
namespace {

const robot::RobotConfig& config() {
  static const robot::RobotConfig cfg = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  return cfg;
}

struct LoopResult {
  double settle_s = -1.0;       ///< last time |tau - tau_des| exceeded the band
  double final_error_Nm = 0.0;
  double max_abs_error_after_settle_Nm = 0.0;
  double rms_error_last_half_Nm = 0.0;   ///< over the second half of the run
};

// 1 kHz loop: servo reads the actuator's exact pressures and the joint state, the
// actuator integrates the next 1 ms. The joint follows q(t) (blocked: constant).
// pump_scale: the plant's supply pressure over the configured one; servo_supply_Pa: the supply
// pressure the servo law is told (set_supply_pressure), if any.
template <class Motion>
LoopResult run_loop(int joint, double tau_des_Nm, double band_Nm, double duration_s, Motion motion,
                    std::optional<robot::ServoLawParams> gains_in = std::nullopt, double pump_scale = 1.0,
                    std::optional<double> servo_supply_Pa = std::nullopt) {
  const robot::ServoLawParams gains = gains_in.value_or(config().servo_law[joint]);
  const auto& act = config().actuators[joint];
  HydraulicServoLaw law(act, gains);
  if (servo_supply_Pa) law.set_supply_pressure(*servo_supply_Pa);
  robot::HydraulicActuatorParams plant_act = act;
  plant_act.supply_pressure_Pa *= pump_scale;
  plant::HydraulicActuator plant(plant_act);
  const double dt = 1e-3;
  LoopResult res;
  double tau = 0.0;
  const int n = static_cast<int>(duration_s / dt);
  double errs[4096];
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const auto [q, qd] = motion(t);
    const auto out = law.update({tau_des_Nm, q, qd, plant.state().p_A_Pa, plant.state().p_B_Pa, qd}, dt);
    tau = plant.step(out.spool, q, qd, dt);
    errs[i] = tau - tau_des_Nm;
    if (std::abs(errs[i]) > band_Nm) res.settle_s = t + dt;
  }
  res.final_error_Nm = errs[n - 1];
  for (int i = static_cast<int>(res.settle_s / dt); i < n; ++i)
    res.max_abs_error_after_settle_Nm = std::max(res.max_abs_error_after_settle_Nm, std::abs(errs[i]));
  for (int i = n / 2; i < n; ++i) res.rms_error_last_half_Nm += errs[i] * errs[i] / (n - n / 2);
  res.rms_error_last_half_Nm = std::sqrt(res.rms_error_last_half_Nm);
  return res;
}

// Band: 2 % of the step - the usual settling criterion. kSettle = 50 ms: the 1 kHz hold
// (0.5 ms) and the 200 Hz spool (~1.1 ms lag) limit the force-loop crossover to ~150 rad/s,
// so the proportional part settles in ~4-5 time constants (~30 ms); the shipped integral
// (ki 7.76 /s, the closed-loop climb's) takes the last 2 % a little slower: the knee's +-150 N m
// steps settle in 40-42 ms. docs/plant.md has the step figures.
constexpr double kSettle_s = 0.050;
TEST(ServoLaw, BlockedKneeTorqueStepSettles) {
  for (const double step : {150.0, -150.0}) {
    const auto r = run_loop(3, step, 3.0, 0.2, [](double) { return std::pair{1.0, 0.0}; });
    EXPECT_GE(r.settle_s, 0.0);
    EXPECT_LT(r.settle_s, kSettle_s) << "step " << step;
    EXPECT_LT(std::abs(r.final_error_Nm), 0.5);        // integrator removes leakage error
  }
}

TEST(ServoLaw, BlockedHipJointsSettle) {
  for (const int j : {0, 1, 2}) {  // hip yaw, roll, pitch
    const auto r = run_loop(j, 50.0, 1.0, 0.2, [](double) { return std::pair{0.1, 0.0}; });
    EXPECT_LT(r.settle_s, kSettle_s) << config().actuators[j].joint;
  }
}

// Moving load: the knee swings q = 1 + 0.5 sin(6 t) (3 rad/s peak) while holding
// 100 N m. Flow compensation supplies the A xdot flow and friction compensation the seal
// friction (up to 80 N + 500 N s/m * 0.15 m/s ~ 155 N ~ 7 N m at the joint); the residual
// error is what the force loop must correct (compressibility, the 1 ms hold, and the
// Coulomb term flipping within 5 mm/s at each reversal: the peak error).
TEST(ServoLaw, MovingKneeTracksTorqueAndFlowAndFrictionCompensationHelp) {
  auto motion = [](double t) { return std::pair{1.0 + 0.5 * std::sin(6.0 * t), 3.0 * std::cos(6.0 * t)}; };
  auto gains = config().servo_law[3];
  gains.flow_compensation = gains.friction_compensation = 1.0;
  const auto with = run_loop(3, 100.0, 12.0, 1.0, motion, gains);
  gains.friction_compensation = 0.0;
  const auto no_friction = run_loop(3, 100.0, 12.0, 1.0, motion, gains);
  gains.flow_compensation = 0.0;
  const auto neither = run_loop(3, 100.0, 12.0, 1.0, motion, gains);
  // 12 N m band after a 50 ms transient (observed peak 9.6 N m at the reversals); rms over
  // the second half 1.4 N m with both compensations, 6.2 without friction's, 20 without either.
  EXPECT_LT(with.settle_s, 0.05);
  EXPECT_LT(with.rms_error_last_half_Nm, 2.0);
  EXPECT_GT(no_friction.rms_error_last_half_Nm, 3.0 * with.rms_error_last_half_Nm)
      << no_friction.rms_error_last_half_Nm << " vs " << with.rms_error_last_half_Nm;
  EXPECT_GT(neither.rms_error_last_half_Nm, 2.0 * no_friction.rms_error_last_half_Nm)
      << neither.rms_error_last_half_Nm << " vs " << no_friction.rms_error_last_half_Nm;
}

// The moving knee above on a pump 15 % low: the flow compensation opened for the configured
// supply pressure passes too little flow, which the PI loop must make up; told the pump's
// pressure it tracks as on the nominal pump (measured rms over the second half, zero delay:
// 0.95 N m nominal, 1.50 on the low pump, 0.94 told; the force-error normaliser keeps the
// configured pressure, so the PI gains act as tuned).
TEST(ServoLaw, FlowCompensationAtTheSetSupplyPressure) {
  auto motion = [](double t) { return std::pair{1.0 + 0.5 * std::sin(6.0 * t), 3.0 * std::cos(6.0 * t)}; };
  auto gains = config().servo_law[3];
  gains.flow_compensation = gains.friction_compensation = 1.0;
  const double p_s = config().actuators[3].supply_pressure_Pa;
  const auto nominal = run_loop(3, 100.0, 12.0, 1.0, motion, gains);
  const auto low = run_loop(3, 100.0, 12.0, 1.0, motion, gains, 0.85);
  const auto told = run_loop(3, 100.0, 12.0, 1.0, motion, gains, 0.85, 0.85 * p_s);
  EXPECT_GT(low.rms_error_last_half_Nm, 1.4 * nominal.rms_error_last_half_Nm)
      << low.rms_error_last_half_Nm << " vs " << nominal.rms_error_last_half_Nm;
  EXPECT_LT(told.rms_error_last_half_Nm, 1.1 * nominal.rms_error_last_half_Nm)
      << told.rms_error_last_half_Nm << " vs " << nominal.rms_error_last_half_Nm;
  HydraulicServoLaw law(config().actuators[3], gains);
  law.set_supply_pressure(std::nan(""));
  EXPECT_EQ(law.supply_pressure_Pa(), p_s);
  law.set_supply_pressure(0.1e6);  // not above the return pressure
  EXPECT_EQ(law.supply_pressure_Pa(), p_s);
}

TEST(ServoLaw, SaturatesAtSpoolLimit) {
  const auto& act = config().actuators[3];
  HydraulicServoLaw law(act, config().servo_law[3]);
  const double mid = 0.5 * (act.supply_pressure_Pa + act.return_pressure_Pa);
  const auto out = law.update({1e5, 1.0, 0.0, mid, mid, 0.0}, 1e-3);
  EXPECT_EQ(out.status, ServoStatus::kSaturated);
  EXPECT_DOUBLE_EQ(out.spool, config().servo_law[3].spool_limit);
}

TEST(ServoLaw, BadInputGivesNullSpool) {
  HydraulicServoLaw law(config().actuators[3], config().servo_law[3]);
  const auto out = law.update({std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0, 1e7, 1e7, 0.0}, 1e-3);
  EXPECT_EQ(out.status, ServoStatus::kBadInput);
  EXPECT_EQ(out.spool, 0.0);
}

// set_friction_compensation switches the share on the fly (the servo stage's swing legs): the
// force set-point gains share * the seal friction at the piston velocity; out of [0, 1] clamps, NaN is 0.
TEST(ServoLaw, FrictionCompensationShareIsSetPerCall) {
  const auto& act = config().actuators[3];
  robot::ServoLawParams g = config().servo_law[3];
  g.friction_compensation = 0.0;
  HydraulicServoLaw law(act, g);
  const ServoInput in{50.0, 1.0, 0.5, 1e7, 1e7, 0.5};
  const double base = law.update(in, 1e-3).force_des_N;
  const double friction = act.friction.force_N(act.linkage.moment_arm_m(1.0) * 0.5);
  ASSERT_GT(std::abs(friction), 10.0);
  for (const auto& [share, expected] : {std::pair{1.0, 1.0}, {0.5, 0.5}, {2.0, 1.0}, {-1.0, 0.0},
                                         {std::numeric_limits<double>::quiet_NaN(), 0.0}}) {
    law.set_friction_compensation(share);
    EXPECT_NEAR(law.update(in, 1e-3).force_des_N, base + expected * friction, 1e-9) << share;
  }
}

// The flow compensation feeds the piston flow of qd_flow_rad_s, whatever the measured velocity
// (which sets only the friction feed-forward); a caller that leaves qd_flow_rad_s unset (NaN)
// gets kBadInput and the valve at null, not a silent default.
TEST(ServoLaw, FlowCompensationFeedsTheFlowVelocity) {
  const auto& act = config().actuators[3];
  const robot::ServoLawParams& g = config().servo_law[3];
  ASSERT_GT(g.flow_compensation, 0.0);
  const auto feedforward = [&](double qd, double qd_flow) {
    HydraulicServoLaw law(act, g);
    return law.update({50.0, 1.0, qd, 8e6, 9e6, qd_flow}, 1e-3).spool_feedforward;
  };
  EXPECT_DOUBLE_EQ(feedforward(0.0, 0.5), feedforward(0.5, 0.5));
  EXPECT_DOUBLE_EQ(feedforward(-2.0, -0.4), feedforward(0.3, -0.4));
  EXPECT_GT(feedforward(0.0, 0.5), 1e-3);
  EXPECT_LT(feedforward(0.0, -0.5), -1e-3);
  EXPECT_EQ(feedforward(0.5, 0.0), 0.0);
  HydraulicServoLaw law(act, g);
  ServoInput unset;
  unset.tau_des_Nm = 50.0;
  unset.q_rad = 1.0;
  unset.p_A_Pa = unset.p_B_Pa = 8e6;
  const ServoOutput out = law.update(unset, 1e-3);
  EXPECT_EQ(out.status, ServoStatus::kBadInput);
  EXPECT_EQ(out.spool, 0.0);
}

TEST(ServoLaw, UpdateDoesNotAllocate) {
  HydraulicServoLaw law(config().actuators[3], config().servo_law[3]);
  test::AllocationGuard guard;
  double s = 0.0;
  for (int i = 0; i < 100; ++i) s += law.update({50.0, 1.0, 0.5, 1e7, 1e7, 0.5}, 1e-3).spool;
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(s));
}

}  // namespace
}  // namespace strider::hydraulics
