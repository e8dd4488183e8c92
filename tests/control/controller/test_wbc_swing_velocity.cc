// WbcStage's joint-velocity references (TorqueCommand::qd_ref_rad_s, the servo's flow reference
// with swing_flow_reference / stance_flow_reference): moving the base with the estimate's twist
// and the swing leg's joints with qd_ref must move the foot at the swing reference's velocity and
// yaw rate; moving the base with the plan's twist and the stance leg's joints with theirs must
// leave the stance foot at rest.
// Checked by central differences of the foot frame's pose (forward kinematics only, not the
// Jacobian the stage solved with), without a malloc-level allocation; a straight leg, or the
// option off (swing_flow_reference 0), gives no reference. Also the swing foot's yaw target
// with swing_yaw_lead_s.
#include "control/controller/cascade_controller.h"
#include "control/controller/estimation_stage.h"
#include "control/controller/model_state.h"
#include "control/controller/wbc_stage.h"
#include "control/model/algorithms.h"
#include "control/robot/load_robot_config.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace strider::controller {
namespace {

struct SwingRun {
  TorqueCommand out;
  thoc::SwingReference ref;
  Eigen::VectorXd udot;  ///< THOC's generalised accelerations
  std::size_t allocations = 0;  ///< malloc-level, in the last update (mid-swing)
};

class WbcSwingVelocity : public ::testing::Test {
 protected:
  robot::RobotConfig robot_ = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  model::Model model_ = load_controller_model(robot_);

  /// A moving, turning base over a bent stance leg; the left leg lifts off and is 40 ms into its swing.
  EstimatedState moving_estimate(double left_knee_rad) const {
    EstimatedState est;
    est.base.p_WB = {0.1, -0.05, 0.75};
    est.base.quat_WB = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY());
    est.base.R_WB = est.base.quat_WB.toRotationMatrix();
    est.base.v_WB_W = {1.2, 0.1, 0.02};
    est.base.w_WB_W = {0.1, -0.2, 0.3};
    est.base.w_WB_B = est.base.R_WB.transpose() * est.base.w_WB_W;
    est.base.valid = true;
    est.q_rad << 0.1, 0.05, -0.4, left_knee_rad, -0.05, -0.03, -0.5, 1.0;
    est.qd_rad_s << 0.5, -0.3, 2.0, -1.0, 0.0, 0.0, 0.0, 0.0;
    est.p_WA = {Eigen::Vector3d(0.1, 0.05, 0.12), Eigen::Vector3d(0.1, -0.15, 0.06)};
    est.z_sole_low_W_m = {0.06, 0.0};  // left 60 mm above the stance foot: swinging, not at the ground
    est.f_c_est[1] << 0.0, 0.0, 0.0, 400.0;
    est.valid = true;
    return est;
  }

  SwingRun run(const EstimatedState& est, double swing_flow_reference = 0.5) const {
    ControllerSettings settings;
    settings.swing_flow_reference = swing_flow_reference;
    return run(est, settings);
  }

  SwingRun run(const EstimatedState& est, const ControllerSettings& settings) const {
    WbcStage wbc(model_, settings);
    wbc.reset();
    MpcPlan plan = plan_;
    const MotionCommand cmd;  // walk
    SwingRun r;
    for (int k = 0; k < 19; ++k) wbc.update(est, plan, cmd, 0.002);
    {
      test::AllocationGuard guard;
      wbc.update(est, plan, cmd, 0.002);
      r.allocations = guard.count();
    }
    r.out = wbc.command();
    EXPECT_EQ(wbc.gait().state().swing_leg, 0);
    r.ref = wbc.thoc_input().swing[0];
    r.udot = wbc.thoc_output().udot;
    return r;
  }

  /// Foot f's frame pose with the base moved h along (w_W, v_W) and the joints h along qd.
  Eigen::Isometry3d foot_pose(const EstimatedState& est, const Eigen::Vector3d& w_W, const Eigen::Vector3d& v_W,
                              const JointVector& qd, double h, int f) const {
    EstimatedState e = est;
    e.base.p_WB += h * v_W;
    const Eigen::Vector3d wh = h * w_W;
    e.base.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(wh.norm(), wh.normalized())) * est.base.quat_WB;
    e.q_rad += h * qd;
    Eigen::VectorXd q(model_.nq), u(model_.nv);
    model_state_from_estimate(e, q, u);
    model::Data data(model_);
    model::forward_kinematics(model_, data, q, u);
    return model::frame_pose(model_, data, model_.frame_id(kContactFrames[f]));
  }
  /// Left foot frame pose with the base at the estimate's twist and the joints moved h along qd.
  Eigen::Isometry3d foot_pose(const EstimatedState& est, const JointVector& qd, double h) const {
    return foot_pose(est, est.base.w_WB_W, est.base.v_WB_W, qd, h, 0);
  }

  MpcPlan plan_ = [] {
    MpcPlan plan;
    plan.foothold_W = {Eigen::Vector3d(0.35, 0.1, 0.0), Eigen::Vector3d(0.1, -0.15, 0.0)};
    plan.base.z_des_m = 0.75;
    plan.base.w_WB_W_des = {0.0, 0.0, 0.4};
    plan.v_des_W = {1.0, 0.2, 0.0};
    plan.yaw_des_rad = 0.3;
    plan.valid = true;
    return plan;
  }();
};

TEST_F(WbcSwingVelocity, JointVelocityReferenceMovesTheFootAtTheSwingReference) {
  const EstimatedState est = moving_estimate(0.8);
  const SwingRun r = run(est);
  ASSERT_FALSE(r.out.stance[0]);
  ASSERT_TRUE(r.out.qd_ref_valid[0]);
  EXPECT_EQ(r.allocations, 0u);         // real-time safe with the reference computed
  EXPECT_FALSE(r.out.qd_ref_valid[1]);  // stance leg: none
  EXPECT_TRUE(r.out.qd_ref_rad_s.tail<kJointsPerLeg>().isZero());
  ASSERT_GT(r.ref.v_W_des.norm(), 0.1);  // the foot is meant to move
  // The other joints' velocities do not move the left foot; only leg 0's joints get qd_ref.
  JointVector qd = JointVector::Zero();
  qd.head<kJointsPerLeg>() = r.out.qd_ref_rad_s.head<kJointsPerLeg>();
  const double h = 1e-6;
  const Eigen::Isometry3d plus = foot_pose(est, qd, h), minus = foot_pose(est, qd, -h);
  const Eigen::Vector3d v = (plus.translation() - minus.translation()) / (2.0 * h);
  const Eigen::AngleAxisd dR(plus.linear() * minus.linear().transpose());
  const double w_z = dR.angle() * dR.axis().z() / (2.0 * h);
  EXPECT_NEAR((v - r.ref.v_W_des).norm(), 0.0, 1e-5) << v.transpose() << " vs " << r.ref.v_W_des.transpose();
  EXPECT_NEAR(w_z, r.ref.yaw_rate_des_radps, 1e-5);
}

// stance_flow_reference: the stance leg's joint velocities, with the base moving at the *plan's*
// twist (v_des_W, the desired yaw rate; not the estimate's), leave its foot at rest.
TEST_F(WbcSwingVelocity, StanceReferenceHoldsTheFootStillUnderThePlannedBaseMotion) {
  const EstimatedState est = moving_estimate(0.8);
  ControllerSettings settings;
  settings.swing_flow_reference = 0.0;
  settings.stance_flow_reference = 1.0;
  const SwingRun r = run(est, settings);
  ASSERT_TRUE(r.out.stance[1]);
  ASSERT_TRUE(r.out.qd_ref_valid[1]);
  EXPECT_FALSE(r.out.qd_ref_valid[0]);  // the swing leg: swing_flow_reference 0
  EXPECT_EQ(r.allocations, 0u);
  JointVector qd = JointVector::Zero();
  qd.tail<kJointsPerLeg>() = r.out.qd_ref_rad_s.tail<kJointsPerLeg>();
  ASSERT_GT(qd.norm(), 1.0);  // the base's planned 1 m/s is not nothing for the leg
  const Eigen::Vector3d w = plan_.base.w_WB_W_des, v(plan_.v_des_W.x(), plan_.v_des_W.y(), plan_.base.vz_des_mps);
  const double h = 1e-6;
  const Eigen::Isometry3d plus = foot_pose(est, w, v, qd, h, 1), minus = foot_pose(est, w, v, qd, -h, 1);
  const Eigen::Vector3d v_foot = (plus.translation() - minus.translation()) / (2.0 * h);
  const Eigen::AngleAxisd dR(plus.linear() * minus.linear().transpose());
  EXPECT_NEAR(v_foot.norm(), 0.0, 1e-5) << v_foot.transpose();
  EXPECT_NEAR(dR.angle() * dR.axis().z() / (2.0 * h), 0.0, 1e-5);
  // With the estimate's twist instead (1.2, 0.1, 0.02 m/s) the same joint motion moves the foot.
  const Eigen::Vector3d v_est =
      (foot_pose(est, est.base.w_WB_W, est.base.v_WB_W, qd, h, 1).translation() -
       foot_pose(est, est.base.w_WB_W, est.base.v_WB_W, qd, -h, 1).translation()) / (2.0 * h);
  EXPECT_GT(v_est.norm(), 0.1);
}

TEST_F(WbcSwingVelocity, NoReferenceWhileTheServoDoesNotUseIt) {
  const SwingRun r = run(moving_estimate(0.8), 0.0);
  ASSERT_FALSE(r.out.stance[0]);
  EXPECT_FALSE(r.out.qd_ref_valid[0]);
  EXPECT_TRUE(r.out.qd_ref_rad_s.isZero());
}

TEST_F(WbcSwingVelocity, StraightLegGivesNoReference) {
  EstimatedState est = moving_estimate(0.0);
  est.q_rad.head<2>().setZero();  // hip yaw and roll at 0: hip pitch and knee axes parallel, knee straight
  const SwingRun r = run(est);
  ASSERT_FALSE(r.out.stance[0]);
  EXPECT_FALSE(r.out.qd_ref_valid[0]);
  EXPECT_TRUE(r.out.qd_ref_rad_s.isZero());
}

// swing_yaw_lead_s: the swing foot's yaw target is the desired heading that far ahead at the
// desired yaw rate (plan: 0.3 rad turning at 0.4 rad/s), its yaw-rate feedforward unchanged;
// THOC's swing-foot level then asks kp_yaw x the lead's 0.1 rad more of the foot's yaw
// acceleration (J_yaw udot, the same state in both runs: the same Jdot u).
TEST_F(WbcSwingVelocity, SwingYawTargetLeadsTheHeadingAtTheDesiredYawRate) {
  const EstimatedState est = moving_estimate(0.8);
  ControllerSettings settings;
  settings.swing_yaw_lead_s = 0.0;  // the shipped settings lead by 0.33 s
  const SwingRun now = run(est, settings);
  settings.swing_yaw_lead_s = 0.25;
  const SwingRun ahead = run(est, settings);
  ASSERT_FALSE(now.out.stance[0]);
  ASSERT_FALSE(ahead.out.stance[0]);
  EXPECT_DOUBLE_EQ(now.ref.yaw_des_rad, 0.3);
  EXPECT_NEAR(ahead.ref.yaw_des_rad, 0.3 + 0.25 * 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(ahead.ref.yaw_rate_des_radps, now.ref.yaw_rate_des_radps);
  EXPECT_EQ(ahead.allocations, 0u);
  Eigen::VectorXd q(model_.nq), u(model_.nv);
  model_state_from_estimate(est, q, u);
  model::Data data(model_);
  model::compute_all(model_, data, q, u);
  Eigen::MatrixXd J(4, model_.nv);
  model::contact_jacobian(model_, data, model_.frame_id(kContactFrames[0]), J);  // rows [w_z; v_xyz]
  const double dwdot_z = J.row(0).dot(ahead.udot - now.udot);
  const double expected = settings.thoc.kp_swing[3] * 0.25 * 0.4;
  EXPECT_NEAR(dwdot_z, expected, 1e-3 * expected) << "rad/s^2 (the hierarchy's regularisation: 0.02 % measured)";
}

}  // namespace
}  // namespace strider::controller
