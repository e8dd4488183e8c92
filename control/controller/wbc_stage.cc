#include "control/controller/wbc_stage.h"

#include <Eigen/LU>

#include <cmath>

#include "control/controller/estimation_stage.h"
#include "control/controller/model_state.h"
#include "control/gait/landing_reference.h"
#include "control/model/algorithms.h"

namespace strider::controller {

WbcStage::WbcStage(const model::Model& model, const ControllerSettings& settings)
    : model_(model),
      settings_(settings),
      data_(model),
      gait_(settings.gait),
      swing_{gait::SwingTrajectory(settings.swing), gait::SwingTrajectory(settings.swing)},
      thoc_(model, settings.thoc) {
  gait::validate(settings.landing);
  for (int f = 0; f < kNumFeet; ++f) frame_[f] = model.frame_id(kContactFrames[f]);
  q_.setZero(model.nq);
  u_.setZero(model.nv);
  Jc_.setZero(4, model.nv);
}

void WbcStage::reset() {
  gait_.reset();
  posture_integral_.reset();
  out_ = TorqueCommand{};
}

void WbcStage::jacobian_transpose(const thoc::ThocInput& in) {
  // LMPC baseline: stance legs tau = -J_ca' f_mpc + h_a (eq. 10 with udot = 0);
  // swing leg tau = J' (m_eff (a_des + Kp e + Kd e_dot)) + h_a (task-space PD).
  const LmpcSettings& l = settings_.lmpc;
  for (int f = 0; f < kNumFeet; ++f) {
    model::contact_jacobian(model_, data_, frame_[f], Jc_);
    const auto J_leg = Jc_.block<4, 4>(0, 6 + 4 * f);
    Eigen::Vector4d tau_leg = data_.h.segment<4>(6 + 4 * f);
    if (in.stance[f]) {
      tau_leg.noalias() -= J_leg.transpose() * in.f_mpc.segment<4>(4 * f);
    } else {
      const Eigen::Vector3d p = model::frame_pose(model_, data_, frame_[f]).translation();
      Eigen::Vector3d v;
      v.noalias() = Jc_.bottomRows<3>() * u_;
      const thoc::SwingReference& r = in.swing[f];
      const Eigen::Vector3d a = r.a_W_des + l.kp_swing.cwiseProduct(r.p_W_des - p) + l.kd_swing.cwiseProduct(r.v_W_des - v);
      Eigen::Vector4d wrench;
      wrench << 0.0, l.swing_effective_mass_kg * a;
      tau_leg.noalias() += J_leg.transpose() * wrench;
    }
    out_.tau_Nm.segment<4>(4 * f) = tau_leg;
  }
  out_.f_total = in.f_mpc;
  out_.thoc_status = 0;
}

void WbcStage::leg_joint_velocities(const MpcPlan& plan) {
  // The base twist a stance leg's reference holds its foot still under, [w_WB_W; v_WB_W]: the plan's.
  Eigen::Matrix<double, 6, 1> u_plan;
  u_plan << plan.base.w_WB_W_des, plan.v_des_W.x(), plan.v_des_W.y(), plan.base.vz_des_mps;
  for (int f = 0; f < kNumFeet; ++f) {
    out_.qd_ref_rad_s.segment<kJointsPerLeg>(kJointsPerLeg * f).setZero();
    out_.qd_ref_valid[f] = false;
    const double share = in_.stance[f] ? settings_.stance_flow_reference : settings_.swing_flow_reference;
    if (!(share > 0.0)) continue;  // no consumer: skip the solve
    // [w_z; v_W] of the foot = J_base u_base + J_leg qd_leg (contact_jacobian's rows): the leg's
    // share of the foot's twist, solved for the leg's four joints.
    model::contact_jacobian(model_, data_, frame_[f], Jc_);
    const Eigen::Matrix4d J_leg = Jc_.block<4, kJointsPerLeg>(0, 6 + kJointsPerLeg * f);
    const Eigen::PartialPivLU<Eigen::Matrix4d> lu(J_leg);
    // Near a singular leg (knee straight, hip roll and yaw axes aligned) the solve amplifies the
    // reference: no reference then (the servo keeps the measured motion).
    if (!(std::abs(lu.determinant()) > kMinLegJacobianDeterminant)) continue;
    Eigen::Vector4d twist;
    if (in_.stance[f]) {
      twist.noalias() = -Jc_.block<4, 6>(0, 0) * u_plan;  // the foot at rest under the planned base motion
    } else {
      const thoc::SwingReference& r = in_.swing[f];
      twist << r.yaw_rate_des_radps, r.v_W_des.x(), r.v_W_des.y(), r.v_W_des.z();
      twist.noalias() -= Jc_.block<4, 6>(0, 0) * u_.head<6>();
    }
    const Eigen::Vector4d qd = lu.solve(twist);
    if (!qd.allFinite()) continue;
    out_.qd_ref_rad_s.segment<kJointsPerLeg>(kJointsPerLeg * f) = qd;
    out_.qd_ref_valid[f] = true;
  }
}

const TorqueCommand& WbcStage::update(const EstimatedState& est, const MpcPlan& plan, const MotionCommand& cmd,
                                      double dt_s) {
  // Gait on the estimated normal forces.
  gait_.set_mode(cmd.mode == Mode::kWalk ? gait::GaitMode::kWalk : gait::GaitMode::kStand);
  // A swing foot's force estimate (eq. 10; quasi-static, it also sees the leg's own inertia)
  // only counts as contact once the foot is near the stance plane.
  // A swing foot down at the stance foot's height (within ground_contact_clearance_m) is on the
  // ground whatever its force estimate says (the target is touchdown_depth_m below that plane).
  std::array<double, kNumFeet> fz = {est.f_c_est[0][3], est.f_c_est[1][3]};
  std::array<bool, kNumFeet> at_ground = {false, false};
  for (int f = 0; f < kNumFeet; ++f) {
    const bool swinging = gait_.state().legs[f].phase == gait::LegPhase::kSwing;
    const double clearance = est.z_sole_low_W_m[f] - est.z_sole_low_W_m[1 - f];  // toe or heel, whichever is lower
    if (swinging && clearance > settings_.touchdown_clearance_m) fz[f] = 0.0;
    at_ground[f] = swinging && clearance <= settings_.ground_contact_clearance_m;
  }
  const gait::GaitState& g = gait_.update(dt_s, fz, at_ground);

  // Swing trajectories: start at lift-off, follow the planner's foothold.
  auto set_swing_reference = [&](int f, const gait::SwingPoint& sp) {
    in_.swing[f].p_W_des = sp.p_W;
    in_.swing[f].v_W_des = sp.v_W;
    in_.swing[f].a_W_des = sp.a_W;
    // The heading swing_yaw_lead_s ahead at the desired yaw rate (0: the present one).
    in_.swing[f].yaw_des_rad = plan.yaw_des_rad + settings_.swing_yaw_lead_s * plan.base.w_WB_W_des.z();
    in_.swing[f].yaw_rate_des_radps = plan.base.w_WB_W_des.z();
  };
  constexpr std::uint8_t kTouchdownBits = gait::kEventTouchdown | gait::kEventTouchdownEarly | gait::kEventTouchdownLate;
  for (int f = 0; f < kNumFeet; ++f) {
    const gait::LegState& leg = g.legs[f];
    // A landing leg (kinematic touchdown not yet confirmed by force) is in stance for the gait and
    // the MPC but, for THOC, a swing foot coming down at a bounded speed (gait/landing_reference.h):
    // held as a contact it would be pushed down with the MPC's force and hit the ground at ~1 m/s
    // (docs/controller.md "Touchdown force at speed").
    in_.stance[f] = leg.phase == gait::LegPhase::kStance && !leg.landing;
    if (leg.landing) {
      // The landing target: the ground the other foot stood on at the touchdown, less the depth.
      if (g.events[f] & kTouchdownBits)
        z_land_target_W_m_[f] = est.z_sole_low_W_m[1 - f] - settings_.foot_placement.touchdown_depth_m;
      continue;  // reference set below, from the whole-body model's foot velocity
    }
    if (g.events[f] & gait::kEventLiftoff) {
      swing_[f].start(est.p_WA[f], plan.foothold_W[f], settings_.gait.swing_duration_s);
    } else if (leg.phase == gait::LegPhase::kSwing) {
      swing_[f].replan(plan.foothold_W[f], leg.swing_phase);
    }
    if (leg.phase == gait::LegPhase::kSwing) {
      set_swing_reference(f, leg.late_s > 0.0 ? swing_[f].evaluate_late(leg.late_s) : swing_[f].evaluate(leg.swing_phase));
    }
  }
  in_.f_mpc = plan.f_mpc;
  in_.base = plan.base;
  // Posture integral as a feedforward of eq. 24 (the desired roll and pitch are 0, the yaw the plan's).
  const PostureIntegralSettings& pi = settings_.posture_integral;
  if (posture_integral_.active(pi)) {
    const Eigen::Vector3d& rpy = est.base.rpy_rad;
    const double e_yaw = std::remainder(plan.yaw_des_rad - rpy.z(), 2.0 * M_PI);
    posture_integral_.update(pi, Eigen::Vector3d(-rpy.x(), -rpy.y(), e_yaw), dt_s);
    const double c = std::cos(rpy.z()), sn = std::sin(rpy.z());
    const Eigen::Vector3d w_H = posture_integral_.wdot_H(pi);
    in_.base.wdot_WB_W_des += Eigen::Vector3d(c * w_H.x() - sn * w_H.y(), sn * w_H.x() + c * w_H.y(), w_H.z());
  }

  // Whole-body model at the estimate.
  model_state_from_estimate(est, q_, u_);
  model::compute_all(model_, data_, q_, u_);
  // Landing feet: the reference from the whole-body model's foot velocity (gait/landing_reference.h).
  for (int f = 0; f < kNumFeet; ++f) {
    if (!g.legs[f].landing) continue;
    model::contact_jacobian(model_, data_, frame_[f], Jc_);
    Eigen::Vector3d v;
    v.noalias() = Jc_.bottomRows<3>() * u_;
    const Eigen::Vector3d p = model::frame_pose(model_, data_, frame_[f]).translation();
    set_swing_reference(f, gait::landing_reference(settings_.landing, p, v, est.z_sole_low_W_m[f] - z_land_target_W_m_[f]));
  }

  leg_joint_velocities(plan);

  out_.t_s = est.t_s;
  out_.stance = in_.stance;
  if (settings_.lower_layer == LowerLayer::kThoc) {
    const thoc::ThocOutput& t = thoc_.update(data_, in_);
    out_.thoc_status = static_cast<std::uint8_t>(t.status);
    out_.solve_time_us = t.solve_time_us;
    out_.level_residual = t.level_residual;
    out_.yaw_residual = t.yaw_residual;
    if (t.status == thoc::ThocStatus::kOk) {
      out_.tau_Nm = t.tau_Nm;
      out_.f_total = t.f_total;
      out_.valid = true;
    }
  } else {
    jacobian_transpose(in_);
    out_.valid = true;
  }
  return out_;
}

}  // namespace strider::controller
