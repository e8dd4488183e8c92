// The estimation stage's joint-torque measurement (with and without the seal-friction model)
// and its toe/heel heights, against values worked out by hand from the robot description.
#include "control/controller/cascade_controller.h"
#include "control/controller/estimation_stage.h"
#include "control/robot/load_robot_config.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cmath>

namespace strider::controller {
namespace {

struct Fixture {
  robot::RobotConfig robot = robot::load_robot_config(strider::test::source_path("config/robot/strider.yaml"));
  model::Model model = load_controller_model(robot);
  SensorFrame s;
  Fixture() {
    s.imu.f_B_mps2 = {0.0, 0.0, 9.81};  // standing still, upright
    for (int j = 0; j < kNumJoints; ++j) {
      s.p_A_Pa[j] = 8.0e6;
      s.p_B_Pa[j] = 6.0e6;
    }
  }
};

TEST(EstimationStage, JointTorqueFromPressuresOptionallyLessTheSealFriction) {
  Fixture x;
  constexpr int kKnee = 3;  // left knee
  x.s.q_rad[kKnee] = 1.0;
  x.s.qd_rad_s[kKnee] = 3.0;
  const robot::HydraulicActuatorParams& a = x.robot.actuators[kKnee];
  const double r = a.linkage.moment_arm_m(1.0);
  const double F_hyd = 8.0e6 * a.cylinder.area_A_m2() - 6.0e6 * a.cylinder.area_B_m2();
  const double v = r * 3.0;  // piston speed
  const double F_fric = a.friction.viscous_N_s_m * v + a.friction.coulomb_N * std::tanh(v / a.friction.coulomb_velocity_m_s);
  ASSERT_GT(std::abs(r * F_fric), 1.0);  // a few N m: the two settings must differ visibly
  for (const bool subtract : {false, true}) {
    ControllerSettings cs;
    cs.subtract_seal_friction = subtract;
    EstimationStage stage(x.model, x.robot, cs);
    const EstimatedState& e = stage.update(x.s, 1e-3, {1.0, 1.0});
    EXPECT_NEAR(e.tau_meas_Nm[kKnee], r * (F_hyd - (subtract ? F_fric : 0.0)), 1e-9 * std::abs(r * F_hyd)) << subtract;
  }
}

TEST(EstimationStage, LowerSolePointFollowsTheMeasuredAnklePitch) {
  // Straight legs, upright base: the shank is vertical, so with the foot pitched by theta
  // (toe down for theta > 0) the toe is at z = -l_toe sin(theta) - h cos(theta) below the
  // ankle and the heel at +l_heel sin(theta) - h cos(theta).
  Fixture x;
  ControllerSettings cs;
  const double h = cs.sole_height_m, l_toe = cs.mpc.l_toe_m, l_heel = cs.mpc.l_heel_m;
  for (const double theta : {-0.4, 0.0, 0.3}) {
    x.s.ankle_q_rad = {theta, 0.0};
    EstimationStage stage(x.model, x.robot, cs);
    const EstimatedState& e = stage.update(x.s, 1e-3, {1.0, 1.0});
    const double toe = -l_toe * std::sin(theta) - h * std::cos(theta);
    const double heel = l_heel * std::sin(theta) - h * std::cos(theta);
    EXPECT_NEAR(e.z_sole_low_W_m[0] - e.p_WA[0].z(), std::min(toe, heel), 1e-6) << theta;
    EXPECT_NEAR(e.z_sole_low_W_m[1] - e.p_WA[1].z(), -h, 1e-6);  // right foot flat
  }
}

}  // namespace
}  // namespace strider::controller
