#include "control/controller/posture_integral.h"

#include <algorithm>

namespace strider::controller {

void PostureIntegral::update(const PostureIntegralSettings& s, const Eigen::Vector2d& e_rp_rad, double dt_s) {
  integral_rad_s_ += e_rp_rad * dt_s;
  for (int i = 0; i < 2; ++i) {
    if (s.ki_per_s3[i] <= 0.0) {
      integral_rad_s_[i] = 0.0;
      continue;
    }
    const double limit = s.max_wdot_radps2 / s.ki_per_s3[i];
    integral_rad_s_[i] = std::clamp(integral_rad_s_[i], -limit, limit);
  }
}

Eigen::Vector3d PostureIntegral::wdot_H(const PostureIntegralSettings& s) const {
  return Eigen::Vector3d(s.ki_per_s3.x() * integral_rad_s_.x(), s.ki_per_s3.y() * integral_rad_s_.y(), 0.0);
}

}  // namespace strider::controller
