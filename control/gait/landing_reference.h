#pragma once
// Foot reference of a landing (GaitSettings::landing_max_s; not in the paper): after a kinematic
// touchdown the foot is still a few mm above the ground. Held as a contact, THOC would push it
// down with the MPC's force (~600 N on a ~3 kg leg) and it would hit the ground at ~1 m/s
// (2-3 kN peaks at 2.5 m/s, docs/controller.md "Touchdown force at speed"). Instead it is a swing foot with a
// velocity reference, all in world W:
//   v_des = [0, 0, -min(max_speed_mps, approach_gain_per_s * gap)]
//   a_des = velocity_gain_per_s * (v_des - v)
//   p_des = p (no position error: the swing task's PD adds kd (v_des - v))
// with gap the height of the foot's lowest sole point above the landing target (the ground
// the stance foot stood on, less the touchdown depth): the foot comes down at a bounded speed,
// slowing as it nears the target, and its horizontal motion is brought to rest.
// Pure function, real-time safe.
#include <Eigen/Dense>

#include "control/gait/swing_trajectory.h"

namespace strider::gait {

struct LandingSettings {
  double max_speed_mps = 0.8;         ///< m/s, largest downward reference speed, > 0
  double approach_gain_per_s = 40.0;  ///< 1/s, downward speed per m of gap, > 0
  double velocity_gain_per_s = 100.0; ///< 1/s, velocity error to acceleration feedforward, >= 0
};

/// Throws std::invalid_argument naming the field and the expected range.
void validate(const LandingSettings& s);

/// Reference of a landing foot at p_W moving at v_W, gap_m above its landing target.
SwingPoint landing_reference(const LandingSettings& s, const Eigen::Vector3d& p_W, const Eigen::Vector3d& v_W,
                             double gap_m);

}  // namespace strider::gait
