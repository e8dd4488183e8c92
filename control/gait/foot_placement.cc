#include "control/gait/foot_placement.h"

#include <algorithm>
#include <cmath>

namespace strider::gait {

FootPlacement plan_foothold(const FootPlacementSettings& s, const FootPlacementInput& in) {
  FootPlacement out;
  const Eigen::Vector3d v_b(in.v_WB_W.x(), in.v_WB_W.y(), 0.0);
  const Eigen::Vector3d v_des(in.v_des_W.x(), in.v_des_W.y(), 0.0);
  const Eigen::Vector3d w_z(0.0, 0.0, in.w_z_des_radps);

  // Eq. 17 term by term (all W).
  out.hip_W = in.p_WB_W + std::max(in.t_to_touchdown_s, 0.0) * v_b + in.R_WB * in.p_BH_B;
  out.neutral_W = 0.5 * in.t_stance_s * v_b;
  // Heading-frame axes (W): the Raibert gains and the step ellipse act along and across them.
  const Eigen::Vector3d e_x(std::cos(in.heading_rad), std::sin(in.heading_rad), 0.0), e_y(-e_x.y(), e_x.x(), 0.0);
  // Raibert term with its gain per heading-frame axis: k_x along the heading, k_y across
  // (equal gains: eq. 17's k (v_b - v_b_des) as written).
  Eigen::Vector3d dv = v_b - v_des;
  // Speed deficit beyond max_speed_deficit_mps: the Raibert term sees the bound (along the command).
  const double deficit = speed_deficit_mps(v_b, v_des);
  if (s.max_speed_deficit_mps > 0.0 && deficit > s.max_speed_deficit_mps)
    dv += (deficit - s.max_speed_deficit_mps) * v_des.normalized();
  if (s.k_raibert_lateral_s == s.k_raibert_s)
    out.raibert_W = s.k_raibert_s * dv;
  else
    out.raibert_W = s.k_raibert_s * dv.dot(e_x) * e_x + s.k_raibert_lateral_s * dv.dot(e_y) * e_y;
  const double z_over_g = std::max(in.height_m, 0.0) / s.gravity_mps2;
  out.yaw_W = (s.centripetal_lip ? z_over_g : 0.5 * std::sqrt(z_over_g)) * v_b.cross(w_z);
  out.integral_W = Eigen::Vector3d(in.integral_offset_W.x(), in.integral_offset_W.y(), 0.0);
  const double inset_fraction =
      s.hip_inset_full_speed_mps > 0.0 ? std::min(v_des.norm() / s.hip_inset_full_speed_mps, 1.0) : 1.0;
  out.inset_W = -in.side * inset_fraction * s.hip_inset_m * e_y;

  // Clamp the horizontal offset from the hip projection to a reachable step.
  Eigen::Vector2d offset = (out.neutral_W + out.raibert_W + out.yaw_W + out.integral_W + out.inset_W).head<2>();
  if (s.max_lateral_step_m == s.max_step_m) {
    const double len = offset.norm();
    if (len > s.max_step_m) {
      offset *= s.max_step_m / len;
      out.clamped = true;
    }
  } else {
    // Heading-frame ellipse (x / a)^2 + (y / b)^2 <= 1, a along the heading: scale radially onto it.
    const double x = offset.dot(e_x.head<2>()), y = offset.dot(e_y.head<2>());
    const double r = std::hypot(x / s.max_step_m, y / s.max_lateral_step_m);
    if (r > 1.0) {
      offset /= r;
      out.clamped = true;
    }
  }
  out.p_WF_des.head<2>() = out.hip_W.head<2>() + offset;
  out.p_WF_des.z() = in.stance_plane_z_m - s.touchdown_depth_m;
  return out;
}

double speed_deficit_mps(const Eigen::Vector3d& v_W, const Eigen::Vector3d& v_des_W) {
  const Eigen::Vector2d v_des = v_des_W.head<2>();
  const double speed_des = v_des.norm();
  if (!(speed_des > 0.0)) return 0.0;
  return -(v_W.head<2>() - v_des).dot(v_des) / speed_des;
}

namespace {
// Rotation of the plane by yaw (H -> W); its transpose maps W -> H.
Eigen::Matrix2d planar_rotation(double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}
}  // namespace

void VelocityErrorIntegral::update(const FootPlacementSettings& s, const Eigen::Vector3d& v_b_W,
                                   const Eigen::Vector3d& v_des_W, double heading_rad, double dt_s) {
  heading_rad_ = heading_rad;
  const Eigen::Matrix2d R_HW = planar_rotation(heading_rad).transpose();
  const Eigen::Vector2d v_b_H = R_HW * v_b_W.head<2>(), v_des_H = R_HW * v_des_W.head<2>();
  // Implicit Euler of v_ref' = (v_des - v_ref) / tau (tau = 0: v_ref = v_des).
  if (s.integral_reference_tau_s > 0.0)
    v_ref_H_ += dt_s / (s.integral_reference_tau_s + dt_s) * (v_des_H - v_ref_H_);
  else
    v_ref_H_ = v_des_H;
  // The deficit is frame-free (a projection), so it is taken in H.
  const Eigen::Vector3d v_b(v_b_H.x(), v_b_H.y(), 0.0), v_ref(v_ref_H_.x(), v_ref_H_.y(), 0.0);
  if (s.max_speed_deficit_mps <= 0.0 || speed_deficit_mps(v_b, v_ref) <= s.max_speed_deficit_mps)
    integral_H_m_ += (v_b_H - v_ref_H_) * dt_s;
  const double offset = s.k_integral * integral_H_m_.norm();
  if (offset > s.max_integral_offset_m) integral_H_m_ *= s.max_integral_offset_m / offset;
}

Eigen::Vector3d VelocityErrorIntegral::offset_W(const FootPlacementSettings& s) const {
  const Eigen::Vector2d o = s.k_integral * (planar_rotation(heading_rad_) * integral_H_m_);
  return Eigen::Vector3d(o.x(), o.y(), 0.0);
}

}  // namespace strider::gait
