#include "control/gait/landing_reference.h"

#include <algorithm>
#include <stdexcept>

namespace strider::gait {

void validate(const LandingSettings& s) {
  if (!(s.max_speed_mps > 0.0)) throw std::invalid_argument("LandingSettings.max_speed_mps: expected > 0 m/s");
  if (!(s.approach_gain_per_s > 0.0))
    throw std::invalid_argument("LandingSettings.approach_gain_per_s: expected > 0 1/s");
  if (!(s.velocity_gain_per_s >= 0.0))
    throw std::invalid_argument("LandingSettings.velocity_gain_per_s: expected >= 0 1/s");
}

SwingPoint landing_reference(const LandingSettings& s, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                             double gap_m) {
  SwingPoint r;
  r.p_W = p_W;
  r.v_W = Eigen::Vector3d(0.0, 0.0, -std::clamp(s.approach_gain_per_s * gap_m, 0.0, s.max_speed_mps));
  r.a_W = s.velocity_gain_per_s * (r.v_W - v_W);
  return r;
}

}  // namespace strider::gait
