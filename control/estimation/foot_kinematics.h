#pragma once
// Leg-kinematics inputs of the base Kalman filter, computed by the caller from
// the encoders with the model (forward kinematics with the base at the origin):
// p_BF_B = fk(q_a), v_BF_B = J_a(q_a) qdot_a (linear rows), both in B.
#include <Eigen/Core>

#include <array>

namespace strider::estimation {

/// Number of feet of the biped (index 0 = left, 1 = right); fixed at compile time so all filter matrices are fixed-size.
inline constexpr int kNumFeet = 2;

/// Foot point F (sole centre or active contact point) relative to the base, from joint encoders.
struct FootKinematics {
  Eigen::Vector3d p_BF_B = Eigen::Vector3d::Zero();  ///< position of F from the base origin, in B, m
  Eigen::Vector3d v_BF_B = Eigen::Vector3d::Zero();  ///< d/dt p_BF_B from joint rates only (J_a qdot_a), in B, m/s
  double stance_probability = 0.0;                   ///< [0, 1]; >= settings.stance_threshold counts as stance
};

using FeetKinematics = std::array<FootKinematics, kNumFeet>;

}  // namespace strider::estimation
