// The supply pressure estimate (supply_pressure_estimator.h) against the plant's hydraulic
// actuator model (sim_plant/hydraulics, independent code, same equations: docs/plant.md) fed
// from a pump at another pressure than the robot config's: all eight joints moving and their
// valves driven, pressures read with the sensor model's noise.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "control/controller/supply_pressure_estimator.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/hydraulics/hydraulic_actuator.h"
#include "tests/support/test_paths.h"

namespace strider::controller {
namespace {

const robot::RobotConfig& config() {
  static const robot::RobotConfig cfg = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  return cfg;
}

struct Rig {
  double pump_scale = 1.0;          ///< the plant's supply pressure over the configured one
  double valve_bandwidth_scale = 1.0;
  double spool_amplitude = 0.3;     ///< valve command amplitude (0: valves at null)
  double noise_std_Pa = 2.0e4;      ///< the pressure sensors' (config/robot/strider.yaml)
};

// Runs `seconds` of 1 kHz servo periods; returns the estimate at the end.
double run(const Rig& rig, double seconds, SupplyPressureEstimatorSettings settings = {.gain = 0.002}) {
  const robot::RobotConfig& robot = config();
  SupplyPressureEstimator est(robot.actuators, settings);
  std::array<plant::HydraulicActuator, kNumJoints> plants = [&] {
    auto make = [&](int j) {
      robot::HydraulicActuatorParams p = robot.actuators[j];
      p.supply_pressure_Pa *= rig.pump_scale;
      p.valve.bandwidth_Hz *= rig.valve_bandwidth_scale;
      plant::HydraulicActuator a(p);
      a.reset_to_force(0.0);
      return a;
    };
    return std::array<plant::HydraulicActuator, kNumJoints>{make(0), make(1), make(2), make(3),
                                                            make(4), make(5), make(6), make(7)};
  }();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, rig.noise_std_Pa);
  const double dt = 1e-3;
  auto q_at = [](int j, double t) {  // each joint swings about its mid-range at its own rate
    const double mid = j % 4 == 3 ? 1.0 : 0.1;
    return mid + 0.15 * std::sin(2.0 * std::numbers::pi * (0.8 + 0.1 * j) * t + j);
  };
  JointVector cmd_prev = JointVector::Zero();
  SensorFrame s;
  const int n = static_cast<int>(seconds / dt);
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    s.t_s = t;
    for (int j = 0; j < kNumJoints; ++j) {
      s.q_rad[j] = q_at(j, t);
      s.p_A_Pa[j] = plants[j].state().p_A_Pa + noise(rng);
      s.p_B_Pa[j] = plants[j].state().p_B_Pa + noise(rng);
    }
    est.update(s, cmd_prev, dt);  // the command that drove the valves since the last sample
    for (int j = 0; j < kNumJoints; ++j) {
      const double cmd = rig.spool_amplitude * (std::sin(2.0 * std::numbers::pi * (2.0 + 0.3 * j) * t) +
                                                0.3 * std::sin(2.0 * std::numbers::pi * 17.0 * t + j));
      // the joint's secant velocity over the period: the one the encoder's difference reads
      plants[j].step(cmd, q_at(j, t), (q_at(j, t + dt) - q_at(j, t)) / dt, dt);
      cmd_prev[j] = cmd;
    }
  }
  return est.supply_pressure_Pa();
}

const double kNominal_Pa = 21.0e6;  // config/robot/strider.yaml

// Measured: 17.856 MPa for a pump at 17.85 (3 s), 22.047 for 22.05, 21.000 for 21.
TEST(SupplyPressureEstimator, FindsAPumpFifteenPercentLow) {
  ASSERT_DOUBLE_EQ(config().actuators[0].supply_pressure_Pa, kNominal_Pa);
  const double p = run({.pump_scale = 0.85}, 3.0);
  EXPECT_NEAR(p, 0.85 * kNominal_Pa, 0.01 * kNominal_Pa);
  const double p_hi = run({.pump_scale = 1.05}, 3.0);
  EXPECT_NEAR(p_hi, 1.05 * kNominal_Pa, 0.01 * kNominal_Pa);
}

TEST(SupplyPressureEstimator, StaysAtTheConfiguredPressureWhenThePumpDeliversIt) {
  EXPECT_NEAR(run({}, 3.0), kNominal_Pa, 0.005 * kNominal_Pa);
}

// Valves 30 % slower than configured (a plant variation): the estimator's spool model then lags
// less than the valve, which misreads single periods, but over the command's cycles the errors
// cancel (measured: 20.999 MPa).
TEST(SupplyPressureEstimator, SlowerValvesThanConfiguredLeaveItWithinAPercent) {
  EXPECT_NEAR(run({.valve_bandwidth_scale = 0.7}, 3.0), kNominal_Pa, 0.01 * kNominal_Pa);
}

TEST(SupplyPressureEstimator, GainZeroIsTheConfiguredPressureAndBoundsHold) {
  EXPECT_DOUBLE_EQ(run({.pump_scale = 0.85}, 1.0, {.gain = 0.0}), kNominal_Pa);
  EXPECT_DOUBLE_EQ(run({.pump_scale = 0.6}, 3.0, {.gain = 0.01, .min_ratio = 0.8}), 0.8 * kNominal_Pa);
}

// With a deadband the configured pressure stays in use while the estimate agrees with it, and
// the estimate takes over once the pump is off by more.
TEST(SupplyPressureEstimator, DeadbandKeepsTheConfiguredPressureWhileTheEstimateAgrees) {
  const SupplyPressureEstimatorSettings banded{.gain = 0.002, .deadband_ratio = 0.03};
  EXPECT_EQ(run({.pump_scale = 1.02}, 3.0, banded), kNominal_Pa);
  EXPECT_NEAR(run({.pump_scale = 0.85}, 3.0, banded), 0.85 * kNominal_Pa, 0.01 * kNominal_Pa);
}

// Valves open at 0.3 with the chambers held at 5 MPa: every period's residual says "much less
// supply than configured". A sample that does not follow the previous one by a period corrects
// nothing, and one that does moves the estimate by at most gain x the configured pressure.
TEST(SupplyPressureEstimator, OneSampleMovesItLittleAndAGapNotAtAll) {
  SupplyPressureEstimator est(config().actuators, {.gain = 0.002});
  SensorFrame s;
  s.p_A_Pa.setConstant(5e6);
  s.p_B_Pa.setConstant(5e6);
  const JointVector cmd = JointVector::Constant(0.3);
  est.update(s, cmd, 1e-3);
  EXPECT_DOUBLE_EQ(est.update(s, cmd, 1e-3), kNominal_Pa) << "a repeated frame";
  s.t_s = 0.5;
  EXPECT_DOUBLE_EQ(est.update(s, cmd, 1e-3), kNominal_Pa) << "after a gap";
  s.t_s += 1e-3;
  EXPECT_NEAR(est.update(s, cmd, 1e-3), (1.0 - 0.002) * kNominal_Pa, 1.0);
}

TEST(SupplyPressureEstimator, SkipsNonFiniteReadingsAndRejectsBadSetup) {
  SupplyPressureEstimator est(config().actuators, {.gain = 0.01});
  SensorFrame s;
  s.p_A_Pa.setConstant(std::nan(""));
  s.p_B_Pa.setConstant(5e6);
  const JointVector cmd = JointVector::Constant(0.3);
  for (int k = 0; k < 10; ++k) {
    s.t_s = k * 1e-3;
    EXPECT_DOUBLE_EQ(est.update(s, cmd, 1e-3), kNominal_Pa);
  }
  JointVector bad_cmd = cmd;
  bad_cmd.setConstant(std::nan(""));
  s.p_A_Pa.setConstant(5e6);
  s.t_s += 1e-3;
  EXPECT_DOUBLE_EQ(est.update(s, bad_cmd, 1e-3), kNominal_Pa);

  auto actuators = config().actuators;
  actuators[5].supply_pressure_Pa = 20.0e6;
  try {
    SupplyPressureEstimator mismatched(actuators, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(actuators[5].joint), std::string::npos) << e.what();
  }
  EXPECT_THROW(SupplyPressureEstimator(config().actuators, {.gain = 1.5}), std::invalid_argument);
  EXPECT_THROW(SupplyPressureEstimator(config().actuators, {.gain = 0.1, .deadband_ratio = -0.1}), std::invalid_argument);
  EXPECT_THROW(SupplyPressureEstimator(config().actuators, {.gain = 0.1, .min_ratio = 1.2, .max_ratio = 1.1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace strider::controller
