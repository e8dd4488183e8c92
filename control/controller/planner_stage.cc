#include "control/controller/planner_stage.h"

#include <algorithm>
#include <cmath>

#include "control/gait/foot_placement.h"
#include "control/controller/model_state.h"
#include "control/model/algorithms.h"

namespace strider::controller {

PlannerStage::PlannerStage(const model::Model& model, const ControllerSettings& settings)
    : model_(model), settings_(settings), data_(model), mpc_(settings.mpc) {
  q_.setZero(model.nq);
  u_.setZero(model.nv);
  // Hip positions in B from the model at the zero pose.
  q_[3] = 1.0;
  model::forward_kinematics(model, data_, q_, u_);
  const char* hips[kNumFeet] = {"l_hip_pitch", "r_hip_pitch"};
  for (int f = 0; f < kNumFeet; ++f) p_BH_B_[f] = model::frame_pose(model, data_, model.frame_id(hips[f])).translation();
  // The horizontal acceleration the planned friction coefficient allows the whole weight (eq. 14b's
  // mu; not the narrower fore-aft pyramid side: docs/controller.md "Command steps").
  const double a = settings.command_accel_share * settings.mpc.mu * settings.mpc.gravity_mps2;
  slew_settings_.max_accel_H_mps2 = Eigen::Vector2d(a, a);
}

void PlannerStage::reset(const EstimatedState& est) {
  yaw_des_ = est.base.rpy_rad.z();
  v_error_integral_.reset();
  // The tracked command from the estimated velocity in the heading frame.
  const double c = std::cos(yaw_des_), sn = std::sin(yaw_des_);
  const Eigen::Vector3d& v = est.base.v_WB_W;
  command_slew_.reset(Eigen::Vector2d(c * v.x() + sn * v.y(), -sn * v.x() + c * v.y()));
  plan_.valid = false;
}

const MpcPlan& PlannerStage::update(const EstimatedState& est, const gait::GaitScheduler& gait,
                                    const MotionCommand& cmd) {
  const ControllerSettings& s = settings_;
  const estimation::BaseState& b = est.base;
  const double dt = s.mpc.dt_s;

  // Whole-robot CoM and its velocity at the estimate (the SRB's p and v).
  model_state_from_estimate(est, q_, u_);
  model::forward_kinematics(model_, data_, q_, u_);
  model::center_of_mass(model_, data_);
  const Eigen::Vector3d p_com = data_.p_WCoM;
  Eigen::Vector3d v_com;
  v_com.noalias() = data_.J_com * u_;
  const double com_offset_z = p_com.z() - b.p_WB.z();

  // Desired state: integrate the command in the heading frame (section 4).
  const bool walking = cmd.mode == Mode::kWalk;
  const double wz = walking ? cmd.wz_radps : 0.0;
  yaw_des_ += wz * dt;
  const double yaw = b.rpy_rad.z();
  yaw_des_ = yaw + std::clamp(std::remainder(yaw_des_ - yaw, 2.0 * M_PI), -s.max_yaw_lead_rad, s.max_yaw_lead_rad);
  const double c = std::cos(yaw_des_), sn = std::sin(yaw_des_);
  // The command tracked: reached at no more than command_accel_share mu g (command_slew.h).
  if (walking) command_slew_.update(slew_settings_, Eigen::Vector2d(cmd.vx_mps, cmd.vy_mps), dt);
  else command_slew_.reset();
  const double vx = command_slew_.v_H_mps().x(), vy = command_slew_.v_H_mps().y();
  const Eigen::Vector3d v_des(c * vx - sn * vy, sn * vx + c * vy, 0.0);

  in_.state.rpy_rad = b.rpy_rad;
  in_.state.p_WB_W = p_com;
  in_.state.w_WB_W = b.w_WB_W;
  in_.state.v_WB_W = v_com;
  in_.desired.rpy_rad = Eigen::Vector3d(0.0, 0.0, yaw_des_);
  // Height reference: the command, within max_height_error_m of the estimate when that is on.
  double z_des = cmd.height_m;
  if (s.max_height_error_m > 0.0)
    z_des = std::clamp(z_des, b.p_WB.z() - s.max_height_error_m, b.p_WB.z() + s.max_height_error_m);
  in_.desired.p_WB_W = Eigen::Vector3d(p_com.x(), p_com.y(), z_des + com_offset_z);
  in_.desired.w_WB_W = Eigen::Vector3d(0.0, 0.0, wz);
  in_.desired.v_WB_W = v_des;

  // Footholds (eq. 17) for the leg in swing, or the next to swing; stance feet at their contact point.
  const gait::GaitState& g = gait.state();
  if (walking) v_error_integral_.update(s.foot_placement, b.v_WB_W, v_des, yaw_des_, dt);
  else v_error_integral_.reset();
  // Expected timing: swings end at expected_touchdown_phase (gait settings), and a stance, the
  // other leg's swing plus the double supports, is shorter by as much.
  const double T_sw = gait.expected_swing_duration_s();
  const double t_stance = s.gait.stance_duration_s - s.gait.swing_duration_s + T_sw;
  for (int f = 0; f < kNumFeet; ++f) {
    const bool swinging = g.legs[f].phase == gait::LegPhase::kSwing;
    // The leg that lifts off next: in double support the scheduler's next leg; in single support
    // the stance leg (it lifts off at the swing leg's touchdown, pure single support in the same
    // tick), so the swing starts toward a planned foothold, not toward where the foot stands.
    const bool walk_mode = gait.state().mode == gait::GaitMode::kWalk;
    const bool next = walk_mode && !swinging &&
                      (g.swing_leg < 0 ? g.next_swing_leg == f : (s.plan_next_while_swinging && f != g.swing_leg));
    // The stance plane and the other foot: the other one's, unless it is the one in the air.
    const bool other_in_air = !swinging && g.swing_leg == 1 - f;
    const Eigen::Vector3d p_plane = other_in_air ? est.p_WA[f] : est.p_WA[1 - f];
    const Eigen::Vector3d p_other = other_in_air ? plan_.foothold_W[1 - f] : est.p_WA[1 - f];
    if (swinging || next) {
      // Eq. 17 on the floating base, as the paper states: the whole-robot CoM
      // would include the swing leg itself and feed its motion back into its target.
      gait::FootPlacementInput fp;
      fp.p_WB_W = b.p_WB;
      fp.R_WB = b.R_WB;
      fp.p_BH_B = p_BH_B_[f];
      fp.v_WB_W = b.v_WB_W;
      fp.v_des_W = v_des;
      fp.w_z_des_radps = wz;
      fp.heading_rad = yaw_des_;
      fp.side = f == 0 ? 1.0 : -1.0;  // the left hip is at +y of the heading frame
      fp.height_m = b.p_WB.z() - (p_plane.z() - s.sole_height_m);
      fp.t_stance_s = t_stance;
      fp.stance_plane_z_m = p_plane.z() - s.sole_height_m;
      fp.integral_offset_W = v_error_integral_.offset_W(s.foot_placement);
      // Expected touchdown: the rest of this swing, or lift-off then a whole swing.
      if (s.foot_placement_predict_touchdown)
        fp.t_to_touchdown_s = swinging ? std::max(T_sw - g.legs[f].time_in_phase_s, 0.0)
                                       : std::min(gait.time_to_liftoff_s(f), T_sw) + T_sw;
      const gait::FootPlacement hold = gait::plan_foothold(s.foot_placement, fp);
      plan_.foothold_W[f] = hold.p_WF_des + Eigen::Vector3d(0.0, 0.0, s.sole_height_m);
      // Keep the feet from crossing: in the heading frame the swing foot stays at
      // least min_step_width_m to its own side of the stance foot.
      const Eigen::Vector3d d = plan_.foothold_W[f] - p_other;
      const double lateral = -sn * d.x() + c * d.y();      // heading-frame y of the step
      const double side = fp.side;                         // left foot steps to +y
      if (side * lateral < s.min_step_width_m) {
        const double shift = side * s.min_step_width_m - lateral;
        plan_.foothold_W[f] += shift * Eigen::Vector3d(-sn, c, 0.0);
      }
    } else {
      plan_.foothold_W[f] = est.p_WA[f];
    }
    in_.p_WF_W[f] = swinging ? plan_.foothold_W[f] : est.p_WA[f];
    // The strip-foot cone's frame (eq. 14b-c): a swing foot lands at the desired yaw (THOC's swing
    // yaw task); a stance foot's yaw is the base yaw plus its hip yaw (exact for an upright leg,
    // the leg's roll and pitch tilt it by less than a hundredth of a radian at walking poses).
    in_.yaw_WF_rad[f] = swinging ? yaw_des_ : b.rpy_rad.z() + est.q_rad[4 * f];
  }
  gait.predict_contacts(dt, s.mpc.horizon_prediction, in_.contacts);

  const mpc::MpcOutput& out = mpc_.update(in_);
  plan_.t_s = est.t_s;
  plan_.f_mpc = out.f_c;
  plan_.mpc_status = static_cast<std::uint8_t>(out.status);
  plan_.iterations = out.iterations;
  plan_.solve_time_us = out.solve_time_us;
  plan_.yaw_des_rad = yaw_des_;
  plan_.v_des_W = v_des;
  plan_.base.R_WB_des = Eigen::AngleAxisd(yaw_des_, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  plan_.base.w_WB_W_des = Eigen::Vector3d(0.0, 0.0, wz);
  plan_.base.wdot_WB_W_des.setZero();
  plan_.base.z_des_m = z_des;
  plan_.base.vz_des_mps = 0.0;
  plan_.base.az_des_mps2 = 0.0;
  plan_.valid = out.status == mpc::MpcStatus::kOk;
  return plan_;
}

}  // namespace strider::controller
