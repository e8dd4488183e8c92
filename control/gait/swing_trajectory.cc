#include "control/gait/swing_trajectory.h"

#include <algorithm>
#include <stdexcept>

namespace strider::gait {

SwingTrajectory::SwingTrajectory(const SwingSettings& settings) : settings_(settings) {
  if (!(settings_.step_height_m >= 0.0))
    throw std::invalid_argument("SwingSettings.step_height_m: expected >= 0 m");
  if (!(settings_.replan_freeze_phase >= 0.0 && settings_.replan_freeze_phase < 1.0))
    throw std::invalid_argument("SwingSettings.replan_freeze_phase: expected in [0, 1)");
  if (!(settings_.late_extension_speed_mps >= 0.0))
    throw std::invalid_argument("SwingSettings.late_extension_speed_mps: expected >= 0 m/s");
  if (!(settings_.touchdown_speed_mps >= 0.0))
    throw std::invalid_argument("SwingSettings.touchdown_speed_mps: expected >= 0 m/s (0: the paper's p2)");
  if (!(settings_.xy_end_phase > 0.0 && settings_.xy_end_phase <= 1.0))
    throw std::invalid_argument("SwingSettings.xy_end_phase: expected in (0, 1] (1: eq. 18 on one clock)");
}

void SwingTrajectory::set_control_points(const Eigen::Vector3d& p_d_W) {
  // Eq. 18 control points: p1 over the midpoint (or over p0: start_at_rest), p2 over the
  // target, both at p0_z + H.
  pd_ = p_d_W;
  const double z_top = p0_.z() + settings_.step_height_m;
  if (settings_.start_at_rest)
    p1_ << p0_.x(), p0_.y(), z_top;
  else
    p1_ << 0.5 * (p0_.x() + pd_.x()), 0.5 * (p0_.y() + pd_.y()), z_top;
  double z2 = z_top;
  if (settings_.touchdown_speed_mps > 0.0)  // landing slope 3 (p_d_z - p2_z) / T >= -v
    z2 = std::min(z_top, pd_.z() + settings_.touchdown_speed_mps * duration_s_ / 3.0);
  p2_ << pd_.x(), pd_.y(), z2;
}

void SwingTrajectory::start(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& p_d_W, double duration_s) {
  p0_ = p0_W;
  duration_s_ = duration_s > 0.0 ? duration_s : duration_s_;
  set_control_points(p_d_W);
  m_replan_ = u_replan_xy_ = 0.0;
  d0_.setZero();
  d1_.setZero();
}

void SwingTrajectory::bezier(double m, Eigen::Vector3d& x, Eigen::Vector3d& dx, Eigen::Vector3d& ddx) const {
  const double n = 1.0 - m;
  x = n * n * n * p0_ + 3.0 * m * n * n * p1_ + 3.0 * m * m * n * p2_ + m * m * m * pd_;
  dx = 3.0 * n * n * (p1_ - p0_) + 6.0 * m * n * (p2_ - p1_) + 3.0 * m * m * (pd_ - p2_);
  ddx = 6.0 * n * (p2_ - 2.0 * p1_ + p0_) + 6.0 * m * (pd_ - 2.0 * p2_ + p1_);
}

double SwingTrajectory::xy_phase(double m) const { return std::min(m / settings_.xy_end_phase, 1.0); }

double SwingTrajectory::xy_rate(double m) const { return m < settings_.xy_end_phase ? 1.0 / settings_.xy_end_phase : 0.0; }

bool SwingTrajectory::replan(const Eigen::Vector3d& p_d_W, double m) {
  m = std::clamp(m, 0.0, 1.0);
  const double u_xy = xy_phase(m);
  if (u_xy >= settings_.replan_freeze_phase) return false;
  // Old curve (with its correction) at m; its slope in each part's own phase domain
  // (x-y: d/du = T v / (du/dm), du/dm > 0 here since u < 1).
  const SwingPoint old_pt = evaluate(m);
  const Eigen::Vector3d old_x = old_pt.p_W;
  Eigen::Vector3d old_dx = old_pt.v_W * duration_s_;
  old_dx.head<2>() /= xy_rate(m);
  set_control_points(p_d_W);
  Eigen::Vector3d x, dx, ddx, xz, dxz, ddxz;
  bezier(u_xy, x, dx, ddx);
  bezier(m, xz, dxz, ddxz);
  x.z() = xz.z();
  dx.z() = dxz.z();
  m_replan_ = m;
  u_replan_xy_ = u_xy;
  d0_ = old_x - x;
  d1_ = old_dx - dx;
  return true;
}

void SwingTrajectory::shape(double u, double m_r, const Eigen::Vector3d& mask, Eigen::Vector3d& x,
                            Eigen::Vector3d& dx, Eigen::Vector3d& ddx) const {
  bezier(u, x, dx, ddx);
  // Replanning correction c(u) = (d0 + d1 v) b(s), v = u - m_r, s = v / (1 - m_r).
  if (u >= m_r && (d0_.any() || d1_.any())) {
    const double L = 1.0 - m_r;
    const double v = u - m_r, s = v / L;
    const double b = 1.0 - 3.0 * s * s + 2.0 * s * s * s;
    const double db = (-6.0 * s + 6.0 * s * s) / L;      // d b / du
    const double ddb = (-6.0 + 12.0 * s) / (L * L);      // d2 b / du2
    const Eigen::Vector3d d0 = d0_.cwiseProduct(mask), d1 = d1_.cwiseProduct(mask);
    const Eigen::Vector3d lin = d0 + d1 * v;
    x += lin * b;
    dx += d1 * b + lin * db;
    ddx += 2.0 * d1 * db + lin * ddb;
  }
}

SwingPoint SwingTrajectory::evaluate(double m) const {
  m = std::clamp(m, 0.0, 1.0);
  Eigen::Vector3d x, dx, ddx;
  if (settings_.xy_end_phase == 1.0) {  // one clock (u_xy = m)
    shape(m, m_replan_, Eigen::Vector3d::Ones(), x, dx, ddx);
  } else {
    // x-y on its own clock: the x-y shape at u = m / e (chain rule du/dm = 1/e, 0 after e), z at m.
    Eigen::Vector3d xz, dxz, ddxz;
    shape(xy_phase(m), u_replan_xy_, Eigen::Vector3d(1.0, 1.0, 0.0), x, dx, ddx);
    shape(m, m_replan_, Eigen::Vector3d(0.0, 0.0, 1.0), xz, dxz, ddxz);
    const double g = xy_rate(m);
    dx.head<2>() *= g;
    ddx.head<2>() *= g * g;
    x.z() = xz.z();
    dx.z() = dxz.z();
    ddx.z() = ddxz.z();
  }
  // Chain rule: d/dt = (1/T) d/dm.
  SwingPoint p;
  p.p_W = x;
  p.v_W = dx / duration_s_;
  p.a_W = ddx / (duration_s_ * duration_s_);
  return p;
}

SwingPoint SwingTrajectory::evaluate_late(double late_s) const {
  SwingPoint p;
  p.p_W = pd_ - Eigen::Vector3d(0.0, 0.0, settings_.late_extension_speed_mps * std::max(late_s, 0.0));
  p.v_W = Eigen::Vector3d(0.0, 0.0, -settings_.late_extension_speed_mps);
  return p;
}

}  // namespace strider::gait
