// SRB model (eq. 11-12): Euler-rate map against finite differences of rotations, the
// discretisation against RK4 integration of the continuous model, the input map against
// the Newton-Euler equations written out here.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "control/mpc/srb_model.h"
#include "tests/control/mpc/srb_test_util.h"

namespace strider::mpc {
namespace {

using test_util::rot_zyx;
using test_util::zyx_of;

TEST(SrbModel, EulerRateMapMatchesFiniteDifferenceOfRotation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-1.0, 1.0), wd(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d rpy(ang(rng), ang(rng), 3.0 * ang(rng));
    const Eigen::Vector3d w_W(wd(rng), wd(rng), wd(rng));
    // R(t) = exp([w]x t) R0 (w in world); central difference of its ZYX angles.
    const double h = 1e-6;
    const Eigen::Matrix3d R0 = rot_zyx(rpy);
    const Eigen::Vector3d a_p = zyx_of(Eigen::AngleAxisd(w_W.norm() * h, w_W.normalized()) * R0);
    const Eigen::Vector3d a_m = zyx_of(Eigen::AngleAxisd(-w_W.norm() * h, w_W.normalized()) * R0);
    const Eigen::Vector3d rate_fd = (a_p - a_m) / (2 * h);
    const Eigen::Vector3d rate = euler_rate_from_angular_velocity(rpy.y(), rpy.z()) * w_W;
    // Central difference error O(h^2 |d3|) ~ 1e-11 plus rounding 1e-16/1e-6 = 1e-10, times |w| <= 5.
    EXPECT_LT((rate - rate_fd).norm(), 1e-8) << "trial " << trial;
  }
}

TEST(SrbModel, DiscretisationMatchesRk4OfContinuousModel) {
  MpcSettings s;
  const Eigen::Vector3d r[2] = {{0.05, 0.1, -0.75}, {-0.03, -0.1, -0.74}};
  const bool stance[2] = {true, true};
  StateMatrix A_c, A;
  InputMatrix B_c, B;
  srb_continuous(s, 0.2, 0.7, r, stance, A_c, B_c);
  srb_discretize(A_c, B_c, s.dt_s, A, B);

  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  StateVector x0;
  for (int i = 0; i < kStateDim; ++i) x0(i) = n(rng);
  x0(12) = 9.81;
  InputVector u;
  for (int i = 0; i < kInputDim; ++i) u(i) = 100.0 * n(rng);

  // RK4 with 100 sub-steps of the ZOH input; the exact solution is a cubic in t, which RK4
  // integrates exactly, so only rounding remains (~1e-13 relative to |x| ~ 10).
  auto f = [&](const StateVector& x) -> StateVector { return A_c * x + B_c * u; };
  StateVector x = x0;
  const int steps = 100;
  const double h = s.dt_s / steps;
  for (int k = 0; k < steps; ++k) {
    const StateVector k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((A * x0 + B * u - x).norm(), 1e-11);
}

TEST(SrbModel, InputMapIsNewtonEuler) {
  MpcSettings s;
  const double yaw = 0.4;
  const Eigen::Vector3d r[2] = {{0.1, 0.12, -0.7}, {-0.05, -0.1, -0.72}};
  const bool stance[2] = {true, true};
  StateMatrix A_c;
  InputMatrix B_c;
  srb_continuous(s, 0.0, yaw, r, stance, A_c, B_c);
  InputVector u;
  u << 3.0, 10.0, -20.0, 200.0, -2.0, 5.0, 7.0, 250.0;
  // Independent: moment = sum tau_i e_z + r_i x f_i, I_W = R_z I_B R_z', w_dot = I_W^-1 moment.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(), force = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d f = u.segment<3>(4 * i + 1);
    moment += Eigen::Vector3d(0, 0, u(4 * i)) + r[i].cross(f);
    force += f;
  }
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d I_W = Rz * s.inertia_diag_B_kgm2.asDiagonal() * Rz.transpose();
  const StateVector xdot = B_c * u;
  EXPECT_LT((xdot.segment<3>(6) - I_W.lu().solve(moment)).norm(), 1e-12);
  EXPECT_LT((xdot.segment<3>(9) - force / s.mass_kg).norm(), 1e-12);

  // A swing foot contributes nothing.
  const bool left_only[2] = {true, false};
  srb_continuous(s, 0.0, yaw, r, left_only, A_c, B_c);
  EXPECT_EQ(B_c.rightCols<4>().norm(), 0.0);
}

TEST(SrbModel, HalfWeightOnEachFootIsAnEquilibrium) {
  MpcSettings s;
  const Eigen::Vector3d r[2] = {{0.0, 0.1, -0.75}, {0.0, -0.1, -0.75}};
  const bool stance[2] = {true, true};
  StateMatrix A_c, A;
  InputMatrix B_c, B;
  srb_continuous(s, 0.0, 0.0, r, stance, A_c, B_c);
  srb_discretize(A_c, B_c, s.dt_s, A, B);
  StateVector x = StateVector::Zero();
  x(5) = 0.75;
  x(12) = s.gravity_mps2;
  InputVector u = InputVector::Zero();
  u(3) = u(7) = 0.5 * s.mass_kg * s.gravity_mps2;
  EXPECT_LT((A * x + B * u - x).norm(), 1e-12);
}

}  // namespace
}  // namespace strider::mpc
