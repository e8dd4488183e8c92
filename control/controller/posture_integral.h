#pragma once
// Integral action on the base roll and pitch, an addition to the paper's eq. 24 PD. The
// controller model locks the ankles and holds the contact point still (eq. 23), while the robot's
// strip foot is limp and rolls on toe and heel; the PD alone then leaves a steady forward pitch
// (SIL, hydraulic: +0.04 rad at 0.5 m/s, +0.06 rad at 2 m/s). The integral of the heading-frame
// roll/pitch error becomes an angular-acceleration feedforward of THOC's posture task (eq. 24's
// wdot_des). Heading frame H: the base yaw, x forward, z up. Real-time safe.
#include <Eigen/Core>

namespace strider::controller {

struct PostureIntegralSettings {
  /// Integral gains (1/s^3) on the heading-frame roll and pitch error, >= 0; 0: off (eq. 24 as written).
  Eigen::Vector2d ki_per_s3 = Eigen::Vector2d::Zero();
  /// Largest feedforward per axis (rad/s^2), >= 0: the integral is clamped to it (anti wind-up).
  double max_wdot_radps2 = 3.0;
};

class PostureIntegral {
 public:
  /// Adds e dt, e = desired - estimated [roll, pitch] (rad, heading frame), then clamps each
  /// component so |ki * integral| <= max_wdot_radps2. Real-time safe.
  void update(const PostureIntegralSettings& s, const Eigen::Vector2d& e_rp_rad, double dt_s);
  void reset() { integral_rad_s_.setZero(); }
  /// ki * integral as [roll, pitch, 0] angular acceleration in H (rad/s^2).
  Eigen::Vector3d wdot_H(const PostureIntegralSettings& s) const;
  bool active(const PostureIntegralSettings& s) const { return (s.ki_per_s3.array() > 0.0).any(); }

 private:
  Eigen::Vector2d integral_rad_s_ = Eigen::Vector2d::Zero();
};

}  // namespace strider::controller
