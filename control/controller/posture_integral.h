#pragma once
// Integral action on the base roll, pitch and yaw, an addition to the paper's eq. 24 PD. The
// controller model locks the ankles and holds the contact point still (eq. 23), while the robot's
// strip foot is limp and rolls on toe and heel; the PD alone then leaves a steady forward pitch
// (SIL, hydraulic: +0.02-0.04 rad) and, at 2.5 m/s, a yaw offset of a few hundredths of a radian
// under the step-to-step yaw swing. The integral of the heading-frame error becomes an
// angular-acceleration feedforward of THOC's posture task (eq. 24's wdot_des; yaw: its yaw row).
// Heading frame H: the base yaw, x forward, z up. Real-time safe.
#include <Eigen/Core>

namespace strider::controller {

struct PostureIntegralSettings {
  /// Integral gains (1/s^3) on the heading-frame roll, pitch and yaw error, >= 0; 0: off (eq. 24 as written).
  Eigen::Vector3d ki_per_s3 = Eigen::Vector3d::Zero();
  /// Largest feedforward per axis (rad/s^2), >= 0: the integral is clamped to it (anti wind-up).
  double max_wdot_radps2 = 3.0;
};

class PostureIntegral {
 public:
  /// Adds e dt, e = desired - estimated [roll, pitch, yaw] (rad, heading frame), then clamps each
  /// component so |ki * integral| <= max_wdot_radps2. Real-time safe.
  void update(const PostureIntegralSettings& s, const Eigen::Vector3d& e_rpy_rad, double dt_s);
  void reset() { integral_rad_s_.setZero(); }
  /// ki * integral as [roll, pitch, yaw] angular acceleration in H (rad/s^2).
  Eigen::Vector3d wdot_H(const PostureIntegralSettings& s) const;
  bool active(const PostureIntegralSettings& s) const { return (s.ki_per_s3.array() > 0.0).any(); }

 private:
  Eigen::Vector3d integral_rad_s_ = Eigen::Vector3d::Zero();
};

}  // namespace strider::controller
