// The servo's one-period state prediction (chamber_pressure_prediction.h, ServoStage with
// command_delay_ticks = 1) against the plant's hydraulic actuator model (independent code, same
// equations: docs/plant.md), and the servo loop it is for: the one-period command hold of the CAN
// cycle (docs/can-protocol.md "Cycle") closed around the plant's actuator.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/controller/chamber_pressure_prediction.h"
#include "control/controller/servo_stage.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/hydraulics/hydraulic_actuator.h"
#include "tests/support/test_paths.h"

namespace strider::controller {
namespace {

const robot::RobotConfig& config() {
  static const robot::RobotConfig cfg = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  return cfg;
}

// With the plant's spool at rest at the command (its lag is what the prediction leaves out), one
// period of the plant and the prediction integrate the same chamber equations with the volumes
// held (the joint angle is held over a plant step). With the plant's own 25 us substeps they agree
// within 0.1 % of supply pressure (measured: to round-off, the schemes are the same); with the
// servo's default 100 us substeps the linearly implicit Euler steps lag a fast transient: within
// 0.5 % of supply pressure plus 4 % of the pressure change (measured: 24 kPa up to |spool| 0.05,
// 0.27 MPa wide open, where a chamber moves by 5-10 MPa in the period).
TEST(ChamberPressurePrediction, MatchesThePlantActuatorOverOnePeriod) {
  int cases = 0;
  for (const int j : {0, 2, 3}) {
    const robot::HydraulicActuatorParams& a = config().actuators[j];
    const double p_s = a.supply_pressure_Pa;
    const double q0 = j == 3 ? 1.0 : 0.1;
    for (const double spool : {-0.3, -0.01, 0.0, 0.001, 0.05, 0.6})
      for (const double qd : {-3.0, 0.0, 2.0})
        for (const double p_A : {3e6, 11e6}) {
          const double p_B = 14e6 - p_A;
          plant::HydraulicActuator plant(a);
          plant.reset(p_A, p_B, spool);
          plant.step(spool, q0, qd, 1e-3);
          const double pA1 = plant.state().p_A_Pa, pB1 = plant.state().p_B_Pa;
          const ChamberPressures fine = predict_chamber_pressures(a, p_A, p_B, spool, q0, qd, 1e-3, 25e-6);
          EXPECT_NEAR(fine.p_A_Pa, pA1, 1e-3 * p_s) << a.joint << " spool " << spool << " qd " << qd;
          EXPECT_NEAR(fine.p_B_Pa, pB1, 1e-3 * p_s) << a.joint << " spool " << spool << " qd " << qd;
          const ChamberPressures p = predict_chamber_pressures(a, p_A, p_B, spool, q0, qd, 1e-3);
          EXPECT_NEAR(p.p_A_Pa, pA1, 5e-3 * p_s + 0.04 * std::abs(pA1 - p_A)) << a.joint << " spool " << spool << " qd " << qd;
          EXPECT_NEAR(p.p_B_Pa, pB1, 5e-3 * p_s + 0.04 * std::abs(pB1 - p_B)) << a.joint << " spool " << spool << " qd " << qd;
          ++cases;
        }
  }
  EXPECT_EQ(cases, 108);
}

TEST(ChamberPressurePrediction, KeepsPressuresInRangeAndRejectsBadInput) {
  const robot::HydraulicActuatorParams& a = config().actuators[3];
  // Full opening for a period from near-supply / near-return pressures: clamped to [0, p_s].
  const ChamberPressures hi = predict_chamber_pressures(a, 20.9e6, 0.6e6, 1.0, 1.0, -5.0, 1e-3);
  EXPECT_LE(hi.p_A_Pa, a.supply_pressure_Pa);
  EXPECT_GE(hi.p_B_Pa, 0.0);
  const ChamberPressures bad = predict_chamber_pressures(a, 5e6, 6e6, std::nan(""), 1.0, 0.0, 1e-3);
  EXPECT_EQ(bad.p_A_Pa, 5e6);
  EXPECT_EQ(bad.p_B_Pa, 6e6);
}

// A blocked-joint torque step through ServoStage with the plant actuator behind a one-period
// command hold (the nodes apply the leg command at the next SYNC). Returns the 2 % settling time
// (-1: never left the band; the run length if it never settled).
double blocked_step_settle_s(int joint, double step_Nm, int command_delay_ticks) {
  const robot::RobotConfig& robot = config();
  // One joint has a plant, the others read zero pressure: the supply pressure estimate (which
  // needs every joint's real pressures: the test below) is off, the loop runs at the config's.
  ControllerSettings settings;
  settings.supply_pressure.gain = 0.0;
  ServoStage servo(robot, settings, command_delay_ticks);
  plant::HydraulicActuator plant(robot.actuators[joint]);
  TorqueCommand torque;
  torque.valid = true;
  torque.tau_Nm[joint] = step_Nm;
  SensorFrame s;
  s.q_rad[joint] = joint == 3 ? 1.0 : 0.1;
  EstimatedState est;
  const double dt = 1e-3, band = 0.02 * std::abs(step_Nm);
  const int n = 400;
  double settle = -1.0, held_spool = 0.0;
  for (int i = 0; i < n; ++i) {
    s.t_s = i * dt;
    s.p_A_Pa[joint] = plant.state().p_A_Pa;
    s.p_B_Pa[joint] = plant.state().p_B_Pa;
    const double spool = servo.update(torque, s, est, dt).spool[joint];
    const double tau = plant.step(held_spool, s.q_rad[joint], 0.0, dt);  // the command of the tick before
    held_spool = spool;
    if (std::abs(tau - step_Nm) > band) settle = (i + 1) * dt;
  }
  return settle;
}

// test_servo_law's criterion (2 % within 50 ms; the zero-delay loop settles in 26-42 ms): with the
// prediction the held loop settles as fast; closing it on the measured pressures, it settles at
// least twice as slowly or never (hip roll and knee limit-cycle: the servo gains were set with
// the prediction; docs/plant.md).
TEST(ServoStage, BlockedJointStepSettlesBehindTheOnePeriodCommandHold) {
  for (const int j : {0, 1, 2, 3}) {
    const double step = j == 3 ? 150.0 : 50.0;
    for (const double s : {step, -step}) {
      EXPECT_LT(blocked_step_settle_s(j, s, 1), 0.050) << config().actuators[j].joint << " step " << s;
    }
    EXPECT_GT(blocked_step_settle_s(j, step, 0), 2.0 * blocked_step_settle_s(j, step, 1)) << config().actuators[j].joint;
  }
}

// ServoStage with settings.supply_pressure on, behind the bus's one-period hold, driving all eight
// joints (moving, torque commands varying) on a pump 15 % low: the estimate it hands the servo
// laws and the prediction (supply_pressure_Pa()) finds the pump.
TEST(ServoStage, EstimatesTheSupplyPressureBehindTheOnePeriodCommandHold) {
  const robot::RobotConfig& robot = config();
  ControllerSettings settings;
  settings.supply_pressure.gain = 0.002;
  ServoStage servo(robot, settings, 1);
  std::vector<plant::HydraulicActuator> plants;
  for (int j = 0; j < kNumJoints; ++j) {
    robot::HydraulicActuatorParams pump_low = robot.actuators[j];
    pump_low.supply_pressure_Pa *= 0.85;
    plants.emplace_back(pump_low);
    plants.back().reset_to_force(0.0);
  }
  TorqueCommand torque;
  torque.valid = true;
  SensorFrame s;
  EstimatedState est;
  const double dt = 1e-3;
  JointVector held = JointVector::Zero();
  auto q_at = [](int j, double t) { return (j % 4 == 3 ? 1.0 : 0.1) + 0.2 * std::sin((4.0 + 0.5 * j) * t + j); };
  for (int i = 0; i < 3000; ++i) {
    const double t = i * dt;
    s.t_s = t;
    for (int j = 0; j < kNumJoints; ++j) {
      s.q_rad[j] = q_at(j, t);
      s.qd_rad_s[j] = (q_at(j, t) - q_at(j, t - dt)) / dt;
      s.p_A_Pa[j] = plants[j].state().p_A_Pa;
      s.p_B_Pa[j] = plants[j].state().p_B_Pa;
      torque.tau_Nm[j] = (j % 4 == 3 ? 100.0 : 20.0) * (1.0 + 0.6 * std::sin((9.0 + j) * t));
    }
    const JointVector spool = servo.update(torque, s, est, dt).spool;
    for (int j = 0; j < kNumJoints; ++j)  // the command of the tick before acts (the nodes' hold)
      plants[j].step(held[j], q_at(j, t), (q_at(j, t + dt) - q_at(j, t)) / dt, dt);
    held = spool;
  }
  const double nominal_Pa = robot.actuators[0].supply_pressure_Pa;
  EXPECT_NEAR(servo.supply_pressure_Pa(), 0.85 * nominal_Pa, 0.01 * nominal_Pa);  // measured 17.857 MPa
  ServoStage off(robot, ControllerSettings{}, 1);
  EXPECT_EQ(off.supply_pressure_Pa(), nominal_Pa);
}

}  // namespace
}  // namespace strider::controller
