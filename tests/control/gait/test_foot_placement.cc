// Foot placement (eq. 17): each term isolated against its formula, the touchdown depth, the
// reachability clamp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "control/gait/foot_placement.h"

namespace strider::gait {
namespace {

FootPlacementInput base_input() {
  FootPlacementInput in;
  in.p_WB_W = {1.0, 2.0, 0.75};
  in.R_WB = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  in.p_BH_B = {0.0, 0.1, -0.05};
  return in;
}

TEST(FootPlacement, AtRestTheFootGoesUnderTheHipBelowTheStancePlane) {
  FootPlacementSettings s;
  FootPlacementInput in = base_input();
  in.stance_plane_z_m = 0.02;
  const FootPlacement fp = plan_foothold(s, in);
  const Eigen::Vector3d hip = in.p_WB_W + in.R_WB * in.p_BH_B;
  EXPECT_LT((fp.p_WF_des.head<2>() - hip.head<2>()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(fp.p_WF_des.z(), 0.02 - 0.010);  // 10 mm below the stance plane
}

TEST(FootPlacement, TrackedVelocityGivesOnlyTheNeutralTerm) {
  FootPlacementSettings s;
  FootPlacementInput in = base_input();
  in.v_WB_W = {1.5, -0.2, 0.3};  // z ignored by eq. 17
  in.v_des_W = in.v_WB_W;
  const FootPlacement fp = plan_foothold(s, in);
  EXPECT_LT((fp.neutral_W - Eigen::Vector3d(0.125 * 1.5, -0.125 * 0.2, 0.0)).norm(), 1e-15);
  EXPECT_LT(fp.raibert_W.norm(), 1e-15);
  EXPECT_LT(fp.yaw_W.norm(), 1e-15);
}

TEST(FootPlacement, VelocityErrorGivesTheRaibertTerm) {
  FootPlacementSettings s;
  FootPlacementInput in = base_input();
  in.v_WB_W = {0.4, 0.1, 0.0};
  in.v_des_W = {1.0, 0.0, 0.0};
  const FootPlacement fp = plan_foothold(s, in);
  EXPECT_LT((fp.raibert_W - s.k_raibert_s * Eigen::Vector3d(-0.6, 0.1, 0.0)).norm(), 1e-15);
  // Sum of terms = target (no clamp).
  EXPECT_FALSE(fp.clamped);
  EXPECT_LT((fp.p_WF_des.head<2>() - (fp.hip_W + fp.neutral_W + fp.raibert_W + fp.yaw_W).head<2>()).norm(), 1e-15);
}

TEST(FootPlacement, RaibertGainsApplyAlongAndAcrossTheHeading) {
  // Heading 30 deg: the error (-0.6, 0.1) in W has heading-frame parts
  // x = -0.6 c + 0.1 s, y = 0.6 s + 0.1 c; each is scaled by its own gain and rotated back.
  FootPlacementSettings s;
  s.k_raibert_s = 0.2;
  s.k_raibert_lateral_s = 0.05;
  FootPlacementInput in = base_input();
  in.v_WB_W = {0.4, 0.1, 0.0};
  in.v_des_W = {1.0, 0.0, 0.0};
  in.heading_rad = M_PI / 6.0;
  const double c = std::cos(in.heading_rad), sn = std::sin(in.heading_rad);
  const double ex = -0.6 * c + 0.1 * sn, ey = 0.6 * sn + 0.1 * c;
  const Eigen::Vector3d expected = 0.2 * ex * Eigen::Vector3d(c, sn, 0.0) + 0.05 * ey * Eigen::Vector3d(-sn, c, 0.0);
  const FootPlacement fp = plan_foothold(s, in);
  EXPECT_LT((fp.raibert_W - expected).norm(), 1e-15);
  // Equal gains: the paper's single k whatever the heading.
  s.k_raibert_lateral_s = s.k_raibert_s;
  EXPECT_LT((plan_foothold(s, in).raibert_W - 0.2 * Eigen::Vector3d(-0.6, 0.1, 0.0)).norm(), 1e-15);
  // Zero lateral gain: no Raibert step across the heading.
  s.k_raibert_lateral_s = 0.0;
  EXPECT_NEAR(plan_foothold(s, in).raibert_W.dot(Eigen::Vector3d(-sn, c, 0.0)), 0.0, 1e-15);
}

TEST(FootPlacement, StepEllipseClampsAlongAndAcrossTheHeading) {
  // Heading 90 deg (walking along +y): a 0.5 m offset along the heading is cut to max_step_m,
  // one across it to max_lateral_step_m, a diagonal one radially onto the ellipse.
  FootPlacementSettings s;
  s.max_step_m = 0.4;
  s.max_lateral_step_m = 0.1;
  FootPlacementInput in = base_input();
  in.heading_rad = M_PI / 2.0;
  in.v_des_W = Eigen::Vector3d::Zero();
  in.t_stance_s = 1.0;  // neutral term = 0.5 v_b: the offset is set through v_b
  auto offset = [&](const Eigen::Vector3d& v) {
    in.v_WB_W = v;
    const FootPlacement fp = plan_foothold(s, in);
    return Eigen::Vector2d((fp.p_WF_des - fp.hip_W).head<2>());
  };
  s.k_raibert_s = s.k_raibert_lateral_s = 0.0;
  in.t_to_touchdown_s = 0.0;
  EXPECT_LT((offset({0.0, 1.0, 0.0}) - Eigen::Vector2d(0.0, 0.4)).norm(), 1e-12);   // along: 0.5 -> 0.4
  EXPECT_LT((offset({1.0, 0.0, 0.0}) - Eigen::Vector2d(0.1, 0.0)).norm(), 1e-12);   // across: 0.5 -> 0.1
  EXPECT_LT((offset({0.1, 0.5, 0.0}) - Eigen::Vector2d(0.05, 0.25)).norm(), 1e-12); // inside: kept
  const Eigen::Vector2d diag = offset({1.0, 1.0, 0.0});  // (0.5, 0.5) W = (0.5 along, -0.5 across)
  EXPECT_NEAR(std::hypot(diag.y() / 0.4, diag.x() / 0.1), 1.0, 1e-12);  // on the ellipse
  EXPECT_NEAR(diag.x(), diag.y(), 1e-12);                                // same direction
  // Equal semi-axes: the circle.
  s.max_lateral_step_m = s.max_step_m;
  EXPECT_NEAR(offset({1.0, 1.0, 0.0}).norm(), 0.4, 1e-12);
}

TEST(FootPlacement, YawRateGivesTheCompensationTerm) {
  FootPlacementSettings s;
  FootPlacementInput in = base_input();
  in.v_WB_W = {1.0, 0.0, 0.0};
  in.v_des_W = in.v_WB_W;
  in.w_z_des_radps = 0.5;
  in.height_m = 0.8;
  const FootPlacement fp = plan_foothold(s, in);
  // v x w_z = (v_y w, -v_x w, 0) = (0, -0.5, 0), scaled by 1/2 sqrt(z/g).
  const double c = 0.5 * std::sqrt(0.8 / 9.81);
  EXPECT_LT((fp.yaw_W - Eigen::Vector3d(0.0, -0.5 * c, 0.0)).norm(), 1e-15);
  // centripetal_lip: the pendulum over a foot d outside the CoM accelerates it inward at g d / z;
  // the term steps d = (z / g) v w out, so that is the turn's centripetal acceleration v w.
  s.centripetal_lip = true;
  const FootPlacement lip = plan_foothold(s, in);
  EXPECT_LT((lip.yaw_W - Eigen::Vector3d(0.0, -0.5 * 0.8 / 9.81, 0.0)).norm(), 1e-15);
  EXPECT_NEAR(9.81 / 0.8 * -lip.yaw_W.y(), 1.0 * 0.5, 1e-12);
  EXPECT_LT((lip.p_WF_des - fp.p_WF_des - (lip.yaw_W - fp.yaw_W)).norm(), 1e-15);
}

TEST(FootPlacement, HugeDisturbanceIsClampedToAReachableStep) {
  FootPlacementSettings s;
  FootPlacementInput in = base_input();
  in.v_WB_W = {4.0, 3.0, 0.0};
  const FootPlacement fp = plan_foothold(s, in);
  EXPECT_TRUE(fp.clamped);
  const Eigen::Vector2d offset = fp.p_WF_des.head<2>() - fp.hip_W.head<2>();
  EXPECT_NEAR(offset.norm(), s.max_step_m, 1e-12);
  // Direction kept: parallel to the unclamped offset (here along the velocity, 3-4-5).
  EXPECT_NEAR(offset.x() / offset.y(), 4.0 / 3.0, 1e-12);
}

TEST(FootPlacement, TouchdownPredictionShiftsTheHipByTheDistanceStillToTravel) {
  FootPlacementSettings s;
  FootPlacementInput in = base_input();
  in.v_WB_W = {1.2, -0.3, 0.5};  // z ignored
  const FootPlacement now = plan_foothold(s, in);
  in.t_to_touchdown_s = 0.08;
  const FootPlacement later = plan_foothold(s, in);
  EXPECT_LT((later.hip_W - now.hip_W - Eigen::Vector3d(0.096, -0.024, 0.0)).norm(), 1e-12);
  EXPECT_LT((later.p_WF_des - now.p_WF_des - Eigen::Vector3d(0.096, -0.024, 0.0)).norm(), 1e-12);
  // Re-planned as the swing goes on, the target stays put while the base moves at v_b.
  FootPlacementInput moved = in;
  moved.p_WB_W += Eigen::Vector3d(1.2, -0.3, 0.0) * 0.05;
  moved.t_to_touchdown_s = 0.03;
  EXPECT_LT((plan_foothold(s, moved).p_WF_des - later.p_WF_des).norm(), 1e-12);
}

TEST(FootPlacement, IntegralTermAccumulatesTheVelocityErrorAndIsClamped) {
  FootPlacementSettings s;
  s.k_integral = 0.5;
  s.max_integral_offset_m = 0.05;
  VelocityErrorIntegral integ;
  const Eigen::Vector3d v_b(0.6, 0.1, 0.3), v_des(1.0, 0.1, 0.0);  // z ignored
  for (int k = 0; k < 10; ++k) integ.update(s, v_b, v_des, 0.0, 0.01);
  // 10 x 0.01 s x (-0.4 m/s) = -0.04 m; times k_i = -0.02 m, under the clamp.
  EXPECT_LT((integ.offset_W(s) - Eigen::Vector3d(-0.02, 0.0, 0.0)).norm(), 1e-12);
  FootPlacementInput in = base_input();
  in.v_WB_W = v_b;
  in.v_des_W = v_des;
  in.integral_offset_W = integ.offset_W(s);
  const FootPlacement with = plan_foothold(s, in);
  in.integral_offset_W.setZero();
  const FootPlacement without = plan_foothold(s, in);
  EXPECT_LT((with.p_WF_des - without.p_WF_des - Eigen::Vector3d(-0.02, 0.0, 0.0)).norm(), 1e-12);
  // Anti wind-up: a long error saturates at max_integral_offset_m, and reset() clears it.
  for (int k = 0; k < 10000; ++k) integ.update(s, v_b, v_des, 0.0, 0.01);
  EXPECT_NEAR(integ.offset_W(s).norm(), 0.05, 1e-12);
  integ.reset();
  EXPECT_EQ(integ.offset_W(s).norm(), 0.0);
}

// With a reference lag tau, a robot that follows a commanded step exactly like the first-order
// reference integrates nothing; a steady bias still integrates as without the lag.
TEST(FootPlacement, IntegralAgainstALaggedReferenceIgnoresTheLagOfACommandStep) {
  FootPlacementSettings s;
  s.k_integral = 1.0;
  s.max_integral_offset_m = 10.0;
  s.integral_reference_tau_s = 0.5;
  const double dt = 0.01;
  VelocityErrorIntegral lagged, plain;
  FootPlacementSettings s0 = s;
  s0.integral_reference_tau_s = 0.0;
  const Eigen::Vector3d v_des(0.0, 0.5, 0.0);
  Eigen::Vector2d v = Eigen::Vector2d::Zero();  // the same implicit-Euler lag as the reference
  for (int k = 0; k < 500; ++k) {
    v += dt / (s.integral_reference_tau_s + dt) * (v_des.head<2>() - v);
    const Eigen::Vector3d v_b(v.x(), v.y(), 0.0);
    lagged.update(s, v_b, v_des, 0.0, dt);
    plain.update(s0, v_b, v_des, 0.0, dt);
  }
  EXPECT_LT(lagged.offset_W(s).norm(), 1e-12);
  // Without the lag the whole transient is integrated: -0.5 m/s x tau = -0.25 m s, times k_i (1/s).
  EXPECT_NEAR(plain.offset_W(s0).y(), -0.25, 0.01);
  // A constant 0.1 m/s bias after the reference has settled (to 0.5 e^-10 m/s after 10 tau): 1 s
  // of it adds 0.1 m, as without the lag.
  const Eigen::Vector3d biased = v_des + Eigen::Vector3d(0.0, 0.1, 0.0);
  const Eigen::Vector3d before = lagged.offset_W(s);
  for (int k = 0; k < 100; ++k) lagged.update(s, biased, v_des, 0.0, dt);
  EXPECT_NEAR((lagged.offset_W(s) - before).y(), 0.1, 1e-4);
}

// The speed deficit is the shortfall along the command's direction (x-y only).
TEST(FootPlacement, SpeedDeficitIsTheShortfallAlongTheCommand) {
  const Eigen::Vector3d v_des(0.6, 0.8, 0.0);  // 1 m/s along (0.6, 0.8)
  EXPECT_NEAR(speed_deficit_mps({0.0, 0.0, 5.0}, v_des), 1.0, 1e-15);
  EXPECT_NEAR(speed_deficit_mps(0.25 * v_des, v_des), 0.75, 1e-15);
  EXPECT_NEAR(speed_deficit_mps(2.0 * v_des, v_des), -1.0, 1e-15);              // faster: negative
  EXPECT_NEAR(speed_deficit_mps(v_des + Eigen::Vector3d(0.8, -0.6, 0.0), v_des), 0.0, 1e-15);  // across
  EXPECT_EQ(speed_deficit_mps({1.0, 2.0, 0.0}, Eigen::Vector3d::Zero()), 0.0);  // no command direction
}

// A deficit beyond max_speed_deficit_mps reaches the Raibert term at the bound, the part across
// the command untouched; a robot faster than commanded is not bounded; 0 leaves eq. 17 as is.
TEST(FootPlacement, SpeedDeficitBeyondTheBoundReachesTheRaibertTermAtTheBound) {
  FootPlacementSettings s;
  s.k_raibert_s = s.k_raibert_lateral_s = 0.2;
  s.max_step_m = s.max_lateral_step_m = 10.0;  // no step clamp
  s.max_speed_deficit_mps = 0.5;
  FootPlacementInput in = base_input();
  in.v_des_W = {1.0, 0.0, 0.0};
  in.v_WB_W = {-0.4, 0.3, 0.0};  // 1.4 m/s short of the command, 0.3 m/s across it
  EXPECT_LT((plan_foothold(s, in).raibert_W - 0.2 * Eigen::Vector3d(-0.5, 0.3, 0.0)).norm(), 1e-15);
  in.v_WB_W = {0.7, 0.3, 0.0};  // within the bound: eq. 17's k (v_b - v_des)
  EXPECT_LT((plan_foothold(s, in).raibert_W - 0.2 * Eigen::Vector3d(-0.3, 0.3, 0.0)).norm(), 1e-15);
  in.v_WB_W = {2.5, 0.0, 0.0};  // faster than commanded (a stop): not bounded
  EXPECT_LT((plan_foothold(s, in).raibert_W - 0.2 * Eigen::Vector3d(1.5, 0.0, 0.0)).norm(), 1e-15);
  s.max_speed_deficit_mps = 0.0;
  in.v_WB_W = {-0.4, 0.3, 0.0};
  EXPECT_LT((plan_foothold(s, in).raibert_W - 0.2 * Eigen::Vector3d(-1.4, 0.3, 0.0)).norm(), 1e-15);
}

// The velocity-error integral pauses while the deficit exceeds the bound (conditional
// integration) and integrates every other error as before.
TEST(FootPlacement, IntegralPausesWhileTheDeficitExceedsTheBound) {
  FootPlacementSettings s;
  s.k_integral = 1.0;
  s.max_integral_offset_m = 10.0;
  s.max_speed_deficit_mps = 0.5;
  VelocityErrorIntegral integ;
  const Eigen::Vector3d v_des(1.0, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) integ.update(s, {0.2, 0.0, 0.0}, v_des, 0.0, 0.01);  // 0.8 m/s short
  EXPECT_EQ(integ.offset_W(s).norm(), 0.0);
  for (int k = 0; k < 100; ++k) integ.update(s, {0.6, 0.0, 0.0}, v_des, 0.0, 0.01);  // 0.4 m/s short
  EXPECT_NEAR(integ.offset_W(s).x(), -0.4, 1e-12);
  for (int k = 0; k < 100; ++k) integ.update(s, {1.8, 0.0, 0.0}, v_des, 0.0, 0.01);  // 0.8 m/s fast
  EXPECT_NEAR(integ.offset_W(s).x(), -0.4 + 0.8, 1e-12);
  FootPlacementSettings unbounded = s;
  unbounded.max_speed_deficit_mps = 0.0;
  VelocityErrorIntegral plain;
  for (int k = 0; k < 100; ++k) plain.update(unbounded, {0.2, 0.0, 0.0}, v_des, 0.0, 0.01);
  EXPECT_NEAR(plain.offset_W(unbounded).x(), -0.8, 1e-12);
}

// Turning: the integral is kept in the heading frame. A robot 0.3 m/s short of its command along
// a heading that turns at 0.8 rad/s integrates 0.3 m/s x 2 s = 0.6 m s along its present heading
// (in W the rotating error's integral would stay under 0.3 / 0.8 m s and lag by up to 90 deg), and
// an integral gathered walking straight turns with the robot instead of pushing it sideways.
TEST(FootPlacement, IntegralIsKeptInTheHeadingFrameWhileTurning) {
  FootPlacementSettings s;
  s.k_integral = 1.0;
  s.max_integral_offset_m = 10.0;
  const double dt = 0.01, w = 0.8;
  VelocityErrorIntegral integ;
  double yaw = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d e_x(std::cos(yaw), std::sin(yaw), 0.0);
    integ.update(s, 1.2 * e_x, 1.5 * e_x, yaw, dt);
    yaw += w * dt;
  }
  const double last = yaw - w * dt;
  const Eigen::Vector3d e_x(std::cos(last), std::sin(last), 0.0);
  EXPECT_LT((integ.offset_W(s) - (-0.6) * e_x).norm(), 1e-9);
  // Stored walking straight along W x, read after a quarter turn with no new error: along W y.
  VelocityErrorIntegral straight;
  const Eigen::Vector3d v_des(1.0, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) straight.update(s, {0.9, 0.0, 0.0}, v_des, 0.0, dt);
  straight.update(s, {0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}, 0.5 * std::numbers::pi, dt);
  EXPECT_LT((straight.offset_W(s) - Eigen::Vector3d(0.0, -0.1, 0.0)).norm(), 1e-12);
}

// The hip inset: the nominal step moves toward the midline across the heading (a left foot to
// -y of H, a right one to +y), in full from hip_inset_full_speed_mps and in proportion below;
// the step ellipse stays centred on the hip, so the reach outward shrinks by nothing and inward
// by the inset.
TEST(FootPlacement, HipInsetMovesTheStepTowardTheMidlineWithTheSpeed) {
  FootPlacementSettings s;
  s.hip_inset_m = 0.05;
  s.hip_inset_full_speed_mps = 2.5;
  s.max_step_m = 0.4;
  s.max_lateral_step_m = 0.2;
  FootPlacementInput in = base_input();
  in.heading_rad = 0.3;
  const Eigen::Vector3d e_y(-std::sin(0.3), std::cos(0.3), 0.0);
  in.side = 1.0;  // left
  in.v_WB_W = in.v_des_W = 1.0 * Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0.0);
  EXPECT_LT((plan_foothold(s, in).inset_W - (-0.02) * e_y).norm(), 1e-15);  // 1 / 2.5 of it
  in.v_WB_W = in.v_des_W = 3.0 * Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0.0);
  const FootPlacement left = plan_foothold(s, in);
  EXPECT_LT((left.inset_W - (-0.05) * e_y).norm(), 1e-15);  // in full above 2.5 m/s
  FootPlacement no_inset;
  {
    FootPlacementSettings s0 = s;
    s0.hip_inset_m = 0.0;
    no_inset = plan_foothold(s0, in);
  }
  EXPECT_LT((left.p_WF_des - no_inset.p_WF_des - left.inset_W).norm(), 1e-12);
  in.side = -1.0;  // right: toward +y of H
  EXPECT_LT((plan_foothold(s, in).inset_W - 0.05 * e_y).norm(), 1e-15);
  s.hip_inset_full_speed_mps = 0.0;  // at every speed
  in.v_WB_W = in.v_des_W = Eigen::Vector3d::Zero();
  EXPECT_LT((plan_foothold(s, in).inset_W - 0.05 * e_y).norm(), 1e-15);
  // The clamp is about the hip: a large outward Raibert step of a left foot still reaches
  // max_lateral_step_m from the hip projection, not from the inset point.
  in.side = 1.0;
  in.v_WB_W = Eigen::Vector3d(0.0, 0.0, 0.0);
  in.v_des_W = -10.0 * e_y;  // far slower than commanded toward -y: steps toward +y
  s.hip_inset_full_speed_mps = 0.0;
  const FootPlacement out = plan_foothold(s, in);
  EXPECT_TRUE(out.clamped);
  EXPECT_NEAR((out.p_WF_des - out.hip_W).head<2>().dot(e_y.head<2>()), 0.2, 1e-9);
}

}  // namespace
}  // namespace strider::gait
