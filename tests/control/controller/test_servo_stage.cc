// The servo stage's foot-pitch motors: level in swing with damping on the foot's pitch rate in
// the world, limp in stance. Checked against the law written out by hand from the sagittal chain.
// And the per-joint velocity extrapolation of the hydraulic servo's prediction, the seal
// friction compensation of swing legs (swing_friction_compensation) and their flow compensation
// toward the reference velocity (swing_flow_reference).
#include "control/controller/servo_stage.h"
#include "control/robot/load_robot_config.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>

namespace strider::controller {
namespace {

struct Fixture {
  robot::RobotConfig robot = robot::load_robot_config(strider::test::source_path("config/robot/strider.yaml"));
  ControllerSettings settings;
  SensorFrame s;
  EstimatedState est;
  TorqueCommand torque;
  Fixture() {
    // Each test turns on the swing-leg option it checks (the shipped settings have both on).
    settings.swing_friction_compensation = 0.0;
    settings.swing_flow_reference = 0.0;
    torque.valid = true;
    torque.stance = {false, true};  // left swings
  }
};

TEST(ServoStage, SwingFootHeldLevelWithDampingOnItsWorldPitchRate) {
  Fixture x;
  ServoStage servo(x.robot, x.settings);
  // The shank swings forward at -10 rad/s (hip pitch + knee) and the ankle counter-rotates at
  // +10 rad/s: the foot stays level and still in W, so the motor must not resist the ankle.
  x.s.q_rad[2] = -0.4;  // left hip pitch
  x.s.q_rad[3] = 0.6;   // left knee
  x.s.ankle_q_rad[0] = -0.2;
  x.s.qd_rad_s[2] = -6.0;
  x.s.qd_rad_s[3] = -4.0;
  x.s.ankle_qd_rad_s[0] = 10.0;
  const ActuatorCommand& a = servo.update(x.torque, x.s, x.est, 1e-3);
  EXPECT_NEAR(a.ankle_tau_Nm[0], 0.0, 1e-12);
  // Tilted toe-down by 0.1 rad and turning at 2 rad/s in W (base pitch rate included).
  x.est.base.rpy_rad.y() = 0.05;
  x.est.base.w_WB_B.y() = 0.5;
  x.s.ankle_q_rad[0] = -0.15;
  x.s.ankle_qd_rad_s[0] = 11.5;
  const AnkleMotorSettings& m = x.settings.ankle;
  const double expected = -m.kp_Nm_per_rad * 0.1 - m.kd_Nm_s_per_rad * 2.0;
  ASSERT_LT(std::abs(expected), m.max_torque_Nm);
  EXPECT_NEAR(servo.update(x.torque, x.s, x.est, 1e-3).ankle_tau_Nm[0], expected, 1e-12);
  // Saturation at the motor limit.
  x.s.ankle_q_rad[0] = 2.0;
  EXPECT_DOUBLE_EQ(servo.update(x.torque, x.s, x.est, 1e-3).ankle_tau_Nm[0], -m.max_torque_Nm);
}

TEST(ServoStage, StanceFootIsLimp) {
  Fixture x;
  x.settings.ankle.stance_damping_Nm_s_per_rad = 0.3;
  ServoStage servo(x.robot, x.settings);
  x.s.ankle_q_rad[1] = 0.4;  // right foot in stance, pitched: no stiffness
  x.s.ankle_qd_rad_s[1] = 2.0;
  EXPECT_NEAR(servo.update(x.torque, x.s, x.est, 1e-3).ankle_tau_Nm[1], -0.6, 1e-12);
}

// servo_law.extrapolate_velocity per joint: with it the servo closes its loop on v + (v - v_prev)
// (the velocity when the command acts, one bus period on), without it on the measured v. The
// flow compensation then feeds forward less for a joint speeding up, and the same for a joint at
// steady speed; the joints that keep it are unaffected.
TEST(ServoStage, VelocityExtrapolationIsPerJoint) {
  Fixture x;
  x.torque.stance = {true, true};
  robot::RobotConfig off = x.robot;
  ASSERT_TRUE(off.servo_law[1].extrapolate_velocity);  // l_hip_roll
  off.servo_law[1].extrapolate_velocity = false;
  ServoStage with(x.robot, x.settings), without(off, x.settings);
  for (int j = 0; j < kNumJoints; ++j) {
    x.s.q_rad[j] = 0.1;
    x.s.p_A_Pa[j] = 8.0e6;
    x.s.p_B_Pa[j] = 9.0e6;
  }
  x.s.qd_rad_s[1] = 0.2;
  x.s.qd_rad_s[3] = 0.2;
  with.update(x.torque, x.s, x.est, 1e-3);
  without.update(x.torque, x.s, x.est, 1e-3);
  // Steady speed: the extrapolation adds nothing, the commands agree.
  EXPECT_NEAR(with.update(x.torque, x.s, x.est, 1e-3).spool[1], without.update(x.torque, x.s, x.est, 1e-3).spool[1], 1e-12);
  // Speeding up on both joints: hip roll (extrapolation off) opens less than with it; the knee,
  // which keeps it, opens the same in both stages.
  x.s.qd_rad_s[1] = 0.4;
  x.s.qd_rad_s[3] = 0.4;
  const ActuatorCommand a = with.update(x.torque, x.s, x.est, 1e-3);
  const ActuatorCommand b = without.update(x.torque, x.s, x.est, 1e-3);
  EXPECT_GT(a.spool[1], b.spool[1] + 1e-4);
  EXPECT_LT(std::abs(a.spool[1]), 0.9);  // not saturated
  EXPECT_NEAR(a.spool[3], b.spool[3], 1e-12);
}

// swing_friction_compensation: a swing leg's joints add that share of the actuator's modelled
// seal friction at the piston velocity to the force set-point; stance legs keep the robot's
// servo_law.friction_compensation (0). On the first tick (integrator at 0, no extrapolation) the
// spool then differs by (kp + ki dt) F_friction / stall force, F_friction at r(q + qd dt) qd.
TEST(ServoStage, SwingFrictionCompensationActsOnSwingLegsOnly) {
  Fixture x;  // left swings, right stands
  ControllerSettings comp = x.settings;
  comp.swing_friction_compensation = 1.0;
  ServoStage off(x.robot, x.settings), on(x.robot, comp);
  for (int j = 0; j < kNumJoints; ++j) {
    x.s.q_rad[j] = 0.1;
    x.s.qd_rad_s[j] = 0.8;
    x.s.p_A_Pa[j] = 8.0e6;
    x.s.p_B_Pa[j] = 9.0e6;
  }
  const double dt = 1e-3;
  const ActuatorCommand a = off.update(x.torque, x.s, x.est, dt);
  const ActuatorCommand b = on.update(x.torque, x.s, x.est, dt);
  for (int j = 0; j < kNumJoints; ++j) {
    const robot::HydraulicActuatorParams& act = x.robot.actuators[j];
    const robot::ServoLawParams& g = x.robot.servo_law[j];
    ASSERT_EQ(g.friction_compensation, 0.0);
    ASSERT_LT(std::abs(b.spool[j]), 0.9) << j;  // not saturated
    if (j >= kJointsPerLeg) {
      EXPECT_EQ(a.spool[j], b.spool[j]) << "stance joint " << j;
      continue;
    }
    const double v = act.linkage.moment_arm_m(0.1 + 0.8 * dt) * 0.8;
    const double stall = hydraulics::HydraulicServoLaw(act, g).stall_force_N();
    const double expected = (g.kp + g.ki_per_s * dt) * act.friction.force_N(v) / stall;
    EXPECT_GT(std::abs(expected), 1e-4) << j;
    EXPECT_NEAR(b.spool[j] - a.spool[j], expected, 1e-9 + 1e-6 * std::abs(expected)) << "swing joint " << j;
  }
  // No torque command yet (torque.valid false): every joint is treated as a stance joint.
  x.torque.valid = false;
  ServoStage off2(x.robot, x.settings), on2(x.robot, comp);
  const ActuatorCommand c = off2.update(x.torque, x.s, x.est, dt), d = on2.update(x.torque, x.s, x.est, dt);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(c.spool[j], d.spool[j]) << j;
}

// swing_flow_reference: a swing leg's joints (with a valid qd_ref) feed the flow compensation
// (1 - share) qd + share qd_ref; stance legs and a leg without a reference feed the measured qd.
// With command_delay_ticks 0 the stage runs the law on the measured state, so each joint's spool
// must equal a fresh law's on that state with that flow velocity.
// Every joint at q 0.2 rad, qd 0.3 rad/s, p_A / p_B 8 / 9 MPa, 20 N m asked, reference velocity
// -1.5 + 0.5 j rad/s (the flow-reference tests' state).
void set_flow_reference_state(Fixture& x) {
  for (int j = 0; j < kNumJoints; ++j) {
    x.s.q_rad[j] = 0.2;
    x.s.qd_rad_s[j] = 0.3;
    x.s.p_A_Pa[j] = 8.0e6;
    x.s.p_B_Pa[j] = 9.0e6;
    x.torque.tau_Nm[j] = 20.0;
    x.torque.qd_ref_rad_s[j] = -1.5 + 0.5 * j;
  }
}

TEST(ServoStage, SwingFlowReferenceBlendsTheFlowVelocityOnSwingLegs) {
  Fixture x;  // left swings, right stands
  x.settings.swing_flow_reference = 0.75;
  set_flow_reference_state(x);
  const auto expected_spool = [&](int j, double qd_flow) {
    hydraulics::HydraulicServoLaw law(x.robot.actuators[j], x.robot.servo_law[j]);
    return law.update({20.0, 0.2, 0.3, 8.0e6, 9.0e6, qd_flow}, 1e-3).spool;
  };
  for (const bool valid : {true, false}) {
    x.torque.qd_ref_valid = {valid, true};  // the right leg's reference is ignored: it stands
    ServoStage servo(x.robot, x.settings, 0);
    const ActuatorCommand& a = servo.update(x.torque, x.s, x.est, 1e-3);
    for (int j = 0; j < kNumJoints; ++j) {
      const bool blended = valid && j < kJointsPerLeg;
      const double qd_flow = blended ? 0.25 * 0.3 + 0.75 * x.torque.qd_ref_rad_s[j] : 0.3;
      ASSERT_LT(std::abs(a.spool[j]), 0.9) << j;  // not saturated
      EXPECT_NEAR(a.spool[j], expected_spool(j, qd_flow), 1e-12) << "joint " << j << (valid ? "" : ", no reference");
    }
    if (valid) {
      EXPECT_GT(std::abs(a.spool[0] - expected_spool(0, 0.3)), 1e-3);  // the blend changes the command
    }
  }
}

// stance_flow_reference: the standing leg's flow velocity blends toward its reference (the foot
// at rest under the plan), by its own share; the swing leg's by swing_flow_reference.
TEST(ServoStage, StanceFlowReferenceBlendsTheFlowVelocityOnStanceLegs) {
  Fixture x;  // left swings, right stands
  x.settings.swing_flow_reference = 0.75;
  x.settings.stance_flow_reference = 0.4;
  set_flow_reference_state(x);
  x.torque.qd_ref_valid = {true, true};
  ServoStage servo(x.robot, x.settings, 0);
  const ActuatorCommand& a = servo.update(x.torque, x.s, x.est, 1e-3);
  for (int j = 0; j < kNumJoints; ++j) {
    const double share = j < kJointsPerLeg ? 0.75 : 0.4;
    const double qd_flow = (1.0 - share) * 0.3 + share * x.torque.qd_ref_rad_s[j];
    hydraulics::HydraulicServoLaw law(x.robot.actuators[j], x.robot.servo_law[j]);
    const double expected = law.update({20.0, 0.2, 0.3, 8.0e6, 9.0e6, qd_flow}, 1e-3).spool;
    ASSERT_LT(std::abs(a.spool[j]), 0.9) << j;  // not saturated
    EXPECT_NEAR(a.spool[j], expected, 1e-12) << "joint " << j;
  }
}

}  // namespace
}  // namespace strider::controller
