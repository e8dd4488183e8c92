// WbcStage with gait.landing_max_s > 0: a swing foot down by kinematic evidence alone (level
// with the stance foot, no force estimate) is in stance for the gait but a swing foot for THOC
// (TorqueCommand::stance false) with a downward landing reference, until its force estimate
// confirms the contact; landing off (the default), the same touchdown is a THOC stance at once.
#include "control/controller/cascade_controller.h"
#include "control/controller/wbc_stage.h"
#include "control/robot/load_robot_config.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

namespace strider::controller {
namespace {

struct LandingRun {
  bool gait_stance_at_touchdown = false;  // the gait's left leg right after the kinematic touchdown
  bool thoc_stance_at_touchdown = false;  // TorqueCommand::stance[left] then
  double ref_vz_mps = 0.0;                // landing reference's vertical speed (THOC swing input)
  bool thoc_stance_after_force = false;   // after the force estimate rises
};

LandingRun run(double landing_max_s) {
  const robot::RobotConfig robot = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  const model::Model model = load_controller_model(robot);
  ControllerSettings s;
  s.gait.landing_max_s = landing_max_s;
  WbcStage wbc(model, s);
  wbc.reset();
  EstimatedState est;
  est.base.p_WB = {0.0, 0.0, 0.75};
  est.base.valid = true;
  est.p_WA = {Eigen::Vector3d(0.0, 0.1, 0.06), Eigen::Vector3d(0.0, -0.1, 0.06)};
  est.z_sole_low_W_m = {0.0, 0.0};  // the swing foot level with the stance foot: at_ground
  est.f_c_est[1] << 0.0, 0.0, 0.0, 400.0;
  est.valid = true;
  MpcPlan plan;
  plan.foothold_W = est.p_WA;
  plan.base.z_des_m = 0.75;
  plan.valid = true;
  const MotionCommand cmd;  // walk in place
  const double dt = 0.002;
  wbc.update(est, plan, cmd, dt);  // left lifts off
  EXPECT_EQ(wbc.gait().state().swing_leg, 0);
  LandingRun r;
  for (int k = 1; k < 200; ++k) {
    const TorqueCommand& out = wbc.update(est, plan, cmd, dt);
    if (wbc.gait().state().legs[0].phase == gait::LegPhase::kStance) {
      r.gait_stance_at_touchdown = true;
      r.thoc_stance_at_touchdown = out.stance[0];
      break;
    }
  }
  EXPECT_TRUE(r.gait_stance_at_touchdown);
  // The next tick carries the landing reference (velocity from the model at the estimate: 0).
  r.ref_vz_mps = 0.0;
  wbc.update(est, plan, cmd, dt);
  r.ref_vz_mps = wbc.thoc_input().swing[0].v_W_des.z();
  est.f_c_est[0] << 0.0, 0.0, 0.0, 400.0;
  r.thoc_stance_after_force = wbc.update(est, plan, cmd, dt).stance[0];
  return r;
}

TEST(WbcLanding, KinematicTouchdownIsASwingForThocUntilForceContact) {
  const LandingRun on = run(0.05);
  EXPECT_FALSE(on.thoc_stance_at_touchdown);
  // Landing target: ground (0) less touchdown_depth_m, the foot's sole at 0: gap = depth.
  const ControllerSettings d;
  EXPECT_NEAR(on.ref_vz_mps,
              -std::min(d.landing.approach_gain_per_s * d.foot_placement.touchdown_depth_m, d.landing.max_speed_mps),
              1e-12);
  EXPECT_TRUE(on.thoc_stance_after_force);
  const LandingRun off = run(0.0);
  EXPECT_TRUE(off.thoc_stance_at_touchdown);
}

}  // namespace
}  // namespace strider::controller
