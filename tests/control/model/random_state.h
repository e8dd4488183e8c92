#pragma once
// Random robot states for the model tests: base pose anywhere near the origin,
// any orientation, joints uniformly inside their URDF limits, velocities of
// walking magnitude. Deterministic given the caller's generator.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <random>

#include "control/model/model.h"

namespace strider::model::test {

struct State {
  Eigen::VectorXd q, u;
};

inline State random_state(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  State s{Eigen::VectorXd(model.nq), Eigen::VectorXd(model.nv)};
  s.q.head<3>() = Eigen::Vector3d(unit(rng), unit(rng), 0.8 + 0.2 * unit(rng));
  Eigen::Vector4d quat(normal(rng), normal(rng), normal(rng), normal(rng));  // uniform on SO(3)
  s.q.segment<4>(3) = quat.normalized();
  for (int j = 0; j < model.n_a; ++j) {
    const double lo = model.limits.q_min_rad[j], hi = model.limits.q_max_rad[j];
    s.q[7 + j] = lo + (hi - lo) * 0.5 * (unit(rng) + 1.0);
  }
  for (int k = 0; k < 3; ++k) s.u[k] = 2.0 * unit(rng);      // rad/s
  for (int k = 3; k < 6; ++k) s.u[k] = 1.5 * unit(rng);      // m/s
  for (int j = 0; j < model.n_a; ++j) s.u[6 + j] = 4.0 * unit(rng);  // rad/s
  return s;
}

/// Relative error |a - b| / max(1, |b|) in the Frobenius norm.
template <typename A, typename B>
double rel_err(const A& a, const B& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

}  // namespace strider::model::test
