#include "control/mpc/strip_foot_cone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace strider::mpc {

namespace {
// Each tangential quantity t(f) must satisfy -mu f_z <= t <= mu f_z (eq. 14b-c);
// coefficients of t over [tau_yaw, f_x, f_y].
struct Tangential {
  double tau, fx, fy;
  double mu_scale = 1.0;  // row bound: mu_scale mu f_z
};
Tangential tangential(const MpcSettings& s, int k) {
  switch (k) {
    case 0: return {0.0, 1.0, 0.0, s.fore_aft_mu_scale};  // f_x          (14b)
    case 1: return {0.0, 0.0, 1.0};                  // f_y               (14b)
    case 2: return {1.0 / s.l_toe_m, 0.0, 1.0};      // tau/L_toe + f_y   (14c)
    default: return {-1.0 / s.l_heel_m, 0.0, 1.0};   // -tau/L_heel + f_y (14c)
  }
}
}  // namespace

void add_strip_foot_cone_rows(const MpcSettings& s, int row, int col, Eigen::Ref<Eigen::MatrixXd> C,
                              Eigen::Ref<Eigen::VectorXd> l, Eigen::Ref<Eigen::VectorXd> u) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Tangential t = tangential(s, k);
    // t - mu f_z <= 0
    const int r0 = row + 2 * k;
    C(r0, col + 0) = t.tau;
    C(r0, col + 1) = t.fx;
    C(r0, col + 2) = t.fy;
    C(r0, col + 3) = -t.mu_scale * s.mu;
    l(r0) = -kInf;
    u(r0) = 0.0;
    // t + mu f_z >= 0
    const int r1 = r0 + 1;
    C(r1, col + 0) = t.tau;
    C(r1, col + 1) = t.fx;
    C(r1, col + 2) = t.fy;
    C(r1, col + 3) = t.mu_scale * s.mu;
    l(r1) = 0.0;
    u(r1) = kInf;
  }
}

double strip_foot_cone_residual(const MpcSettings& s, const Eigen::Vector4d& f) {
  double v = std::max(s.fz_min_N - f(3), f(3) - s.fz_max_N);
  for (int k = 0; k < 4; ++k) {
    const Tangential t = tangential(s, k);
    const double value = t.tau * f(0) + t.fx * f(1) + t.fy * f(2);
    v = std::max(v, std::abs(value) - t.mu_scale * s.mu * f(3));
  }
  return v;
}

}  // namespace strider::mpc
