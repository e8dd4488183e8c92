#include "control/controller/command_slew.h"

#include <cmath>

namespace strider::controller {

void CommandSlew::update(const CommandSlewSettings& s, const Eigen::Vector2d& v_cmd_H_mps, double dt_s) {
  for (int i = 0; i < 2; ++i) {
    const double a = s.max_accel_H_mps2[i];
    if (!(a > 0.0)) {
      v_H_mps_[i] = v_cmd_H_mps[i];
      continue;
    }
    const double reach = a * dt_s, step = v_cmd_H_mps[i] - v_H_mps_[i];
    v_H_mps_[i] = std::abs(step) <= reach ? v_cmd_H_mps[i] : v_H_mps_[i] + std::copysign(reach, step);
  }
}

}  // namespace strider::controller
