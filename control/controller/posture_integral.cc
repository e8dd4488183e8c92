#include "control/controller/posture_integral.h"

#include <algorithm>

namespace strider::controller {

void PostureIntegral::update(const PostureIntegralSettings& s, const Eigen::Vector3d& e_rpy_rad, double dt_s) {
  integral_rad_s_ += e_rpy_rad * dt_s;
  for (int i = 0; i < 3; ++i) {
    if (s.ki_per_s3[i] <= 0.0) {
      integral_rad_s_[i] = 0.0;
      continue;
    }
    const double limit = s.max_wdot_radps2 / s.ki_per_s3[i];
    integral_rad_s_[i] = std::clamp(integral_rad_s_[i], -limit, limit);
  }
}

Eigen::Vector3d PostureIntegral::wdot_H(const PostureIntegralSettings& s) const {
  return s.ki_per_s3.cwiseProduct(integral_rad_s_);
}

}  // namespace strider::controller
