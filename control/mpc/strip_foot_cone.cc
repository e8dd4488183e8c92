#include "control/mpc/strip_foot_cone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace strider::mpc {

namespace {
// Each tangential quantity t(f) must satisfy -mu f_z <= t <= mu f_z (eq. 14b-c);
// coefficients of t over [tau_yaw, f_x, f_y], f_x and f_y in W.
struct Tangential {
  double tau, fx, fy;
  double mu_scale = 1.0;  // row bound: mu_scale mu f_z
};
Tangential tangential(const MpcSettings& s, int k, double yaw_WF_rad) {
  // In the foot frame F (f_x along the strip, f_y across it).
  Tangential t;
  switch (k) {
    case 0: t = {0.0, 1.0, 0.0, s.fore_aft_mu_scale}; break;  // f_x          (14b)
    case 1: t = {0.0, 0.0, 1.0}; break;                  // f_y               (14b)
    case 2: t = {1.0 / s.l_toe_m, 0.0, 1.0}; break;      // tau/L_toe + f_y   (14c)
    default: t = {-1.0 / s.l_heel_m, 0.0, 1.0}; break;   // -tau/L_heel + f_y (14c)
  }
  // f_F = R_WF' f_W: a row c_F' f_F is (R_WF c_F)' f_W.
  const double c = std::cos(yaw_WF_rad), sn = std::sin(yaw_WF_rad);
  const double fx_F = t.fx, fy_F = t.fy;
  t.fx = c * fx_F - sn * fy_F;
  t.fy = sn * fx_F + c * fy_F;
  return t;
}
}  // namespace

void add_strip_foot_cone_rows(const MpcSettings& s, double yaw_WF_rad, int row, int col, Eigen::Ref<Eigen::MatrixXd> C,
                              Eigen::Ref<Eigen::VectorXd> l, Eigen::Ref<Eigen::VectorXd> u) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Tangential t = tangential(s, k, yaw_WF_rad);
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

double strip_foot_cone_residual(const MpcSettings& s, const Eigen::Vector4d& f, double yaw_WF_rad) {
  double v = std::max(s.fz_min_N - f(3), f(3) - s.fz_max_N);
  for (int k = 0; k < 4; ++k) {
    const Tangential t = tangential(s, k, yaw_WF_rad);
    const double value = t.tau * f(0) + t.fx * f(1) + t.fy * f(2);
    v = std::max(v, std::abs(value) - t.mu_scale * s.mu * f(3));
  }
  return v;
}

}  // namespace strider::mpc
