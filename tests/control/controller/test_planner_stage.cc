// The planner's eq. 17 timing under gait.expected_touchdown_phase: with swings expected to end
// at e T_sw, the swing leg's foothold moves back by v times the shorter time to touchdown plus
// half the shorter stance, and the next leg's by the shorter wait and swing as well (eq. 17's
// p_com + v t_to_touchdown and t_stance / 2 v terms; worked out by hand from the settings).
// And max_height_error_m: the height reference within that bound of the estimate; and the
// tracked command: a stepped command reached at the planned pyramid's acceleration.
#include "control/controller/cascade_controller.h"
#include "control/controller/planner_stage.h"
#include "control/robot/load_robot_config.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace strider::controller {
namespace {

constexpr double kV = 1.0;         // m/s forward, equal to the command: no Raibert term
constexpr double kInSwing = 0.05;  // s of the left swing done

// Base at height z_m moving forward at vx_mps, joints at zero, feet under the hips.
EstimatedState standing_estimate(double z_m, double vx_mps) {
  EstimatedState est;
  est.base.p_WB = {0.0, 0.0, z_m};
  est.base.v_WB_W = {vx_mps, 0.0, 0.0};
  est.base.valid = true;
  est.q_rad.setZero();
  est.p_WA = {Eigen::Vector3d(0.0, 0.1, 0.06), Eigen::Vector3d(0.0, -0.1, 0.06)};
  est.valid = true;
  return est;
}

struct Footholds {
  Eigen::Vector3d swing, next;
};

Footholds plan_with(double expected_phase) {
  const robot::RobotConfig robot = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  const model::Model model = load_controller_model(robot);
  ControllerSettings s;
  s.gait.expected_touchdown_phase = expected_phase;
  s.foot_placement.k_integral = 0.0;
  s.foot_placement.max_step_m = s.foot_placement.max_lateral_step_m = 10.0;  // no clamp
  s.min_step_width_m = 0.0;
  s.plan_next_while_swinging = true;
  s.foot_placement_predict_touchdown = true;
  gait::GaitScheduler gait(s.gait);
  gait.set_mode(gait::GaitMode::kWalk);
  const double dt = 0.002;
  gait.update(dt, {400.0, 400.0});  // no double support (stance = swing): left lifts off now
  EXPECT_EQ(gait.state().swing_leg, 0);
  for (int k = 1; k * dt < kInSwing + 1e-9; ++k) gait.update(dt, {0.0, 400.0});
  EXPECT_NEAR(gait.state().legs[0].time_in_phase_s, kInSwing, 1e-9);

  const EstimatedState est = standing_estimate(0.75, kV);
  PlannerStage planner(model, s);
  planner.reset(est);
  MotionCommand cmd;
  cmd.vx_mps = kV;
  const MpcPlan& plan = planner.update(est, gait, cmd);
  return {plan.foothold_W[0], plan.foothold_W[1]};
}

TEST(PlannerStage, ExpectedTouchdownPhaseShortensEq17sTiming) {
  const ControllerSettings d;
  const double T = d.gait.swing_duration_s, e = 0.6;
  ASSERT_DOUBLE_EQ(d.gait.stance_duration_s, T);  // pure single support: stance e T when expected early
  const Footholds nominal = plan_with(1.0), early = plan_with(e);
  // Swing leg: t_to_touchdown T - t -> e T - t, t_stance T -> e T.
  const double d_swing = kV * (e - 1.0) * T + 0.5 * kV * (e - 1.0) * T;
  EXPECT_NEAR(early.swing.x() - nominal.swing.x(), d_swing, 1e-9);
  EXPECT_NEAR(early.swing.y(), nominal.swing.y(), 1e-12);
  // Next leg: lift-off after the rest of the expected swing, then a whole expected swing.
  const double d_next = kV * 2.0 * (e - 1.0) * T + 0.5 * kV * (e - 1.0) * T;
  EXPECT_NEAR(early.next.x() - nominal.next.x(), d_next, 1e-9);
}

struct HeightPlan {
  double z_des_m = 0.0;   // THOC's height reference
  double fz_total_N = 0.0;  // the MPC's vertical force on both feet
};

// Standing (both feet down) with the base at z_m, the command at 0.75 m.
HeightPlan stand_at(double z_m, double max_height_error_m) {
  const robot::RobotConfig robot = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  const model::Model model = load_controller_model(robot);
  ControllerSettings s;
  s.max_height_error_m = max_height_error_m;
  gait::GaitScheduler gait(s.gait);
  const EstimatedState est = standing_estimate(z_m, 0.0);
  PlannerStage planner(model, s);
  planner.reset(est);
  MotionCommand cmd;
  cmd.mode = Mode::kStand;
  cmd.height_m = 0.75;
  const MpcPlan& plan = planner.update(est, gait, cmd);
  EXPECT_TRUE(plan.valid);
  return {plan.base.z_des_m, plan.f_mpc[3] + plan.f_mpc[7]};
}

// After a downward push (base 70 mm low) the bound makes the reference 20 mm above the estimate
// and the MPC asks for less vertical force than for the whole 70 mm; within the bound, and with
// it off, the reference is the command.
TEST(PlannerStage, HeightReferenceStaysWithinMaxHeightErrorOfTheEstimate) {
  const HeightPlan off = stand_at(0.68, 0.0), bounded = stand_at(0.68, 0.02);
  EXPECT_DOUBLE_EQ(off.z_des_m, 0.75);
  EXPECT_NEAR(bounded.z_des_m, 0.70, 1e-12);
  EXPECT_GT(off.fz_total_N, bounded.fz_total_N + 50.0);
  EXPECT_DOUBLE_EQ(stand_at(0.74, 0.02).z_des_m, 0.75);
  EXPECT_NEAR(stand_at(0.80, 0.02).z_des_m, 0.78, 1e-12);  // too high: bounded from above too
}

// A stop and a side step commanded as steps (the supervisor's stand, an operator's stick): the
// desired velocity moves by share mu g dt per MPC period on each heading-frame axis (the bound
// worked out from the settings here), then is the command; with command_accel_share 0, the
// command at once.
TEST(PlannerStage, SteppedCommandIsTrackedAtTheFrictionsAcceleration) {
  const robot::RobotConfig robot = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  const model::Model model = load_controller_model(robot);
  for (const double share : {1.0, 0.5, 0.0}) {
    ControllerSettings s;
    s.command_accel_share = share;
    const double dt = s.mpc.dt_s, g = s.mpc.gravity_mps2;
    const double ax = share * s.mpc.mu * g, ay = ax;
    gait::GaitScheduler gait(s.gait);
    const EstimatedState est = standing_estimate(0.75, 2.0);  // walking at 2 m/s, heading +x
    PlannerStage planner(model, s);
    planner.reset(est);
    MotionCommand cmd;
    cmd.vx_mps = 0.0, cmd.vy_mps = 0.5;
    for (int k = 1; k <= 100; ++k) {
      const MpcPlan& plan = planner.update(est, gait, cmd);
      const double vx = share > 0.0 ? std::max(2.0 - ax * k * dt, 0.0) : 0.0;
      const double vy = share > 0.0 ? std::min(ay * k * dt, 0.5) : 0.5;
      ASSERT_NEAR(plan.v_des_W.x(), vx, 1e-9) << "share " << share << ", update " << k;
      ASSERT_NEAR(plan.v_des_W.y(), vy, 1e-9) << "share " << share << ", update " << k;
    }
  }
  // The defaults' bound, mu g = 0.433 g (4.25 m/s^2), is above every ramp of the closed-loop
  // suites: the steepest, the quintic stop from 2.5 m/s over 1.5 s, peaks at 15/8 x 2.5 / 1.5 =
  // 3.125 m/s^2 (and the bound must not clip it: docs/controller.md "Command steps").
  const ControllerSettings d;
  EXPECT_GT(d.command_accel_share * d.mpc.mu * d.mpc.gravity_mps2, 15.0 / 8.0 * 2.5 / 1.5);
}

}  // namespace
}  // namespace strider::controller
