// Closed loop: the MPC at 100 Hz driving a NONLINEAR single rigid body (full rotation,
// gyroscopic term, inertia rotated by the true attitude) integrated at 1 kHz, both feet in
// stance at fixed points. From a perturbed height and attitude, attitude and height converge
// to the reference. The horizontal CoM position over two point-like (passive-ankle) feet is an
// inverted pendulum that section 6's Q leaves to foot placement (Q_x = Q_y = 0); on fixed feet
// it drifts off with a time constant of ~sqrt(z/g) (measured, see docs/mpc.md), so the check
// is at 0.6 s, before the drift matters. Also compares horizons (issue 4 asks for it).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>

#include "control/mpc/srb_mpc.h"
#include "tests/control/mpc/srb_test_util.h"

namespace strider::mpc {
namespace {

struct Body {
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), w_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero();
};

using test_util::zyx_of;

// Semi-implicit Euler on SO(3) x R^3: I_W w_dot = M - w x (I_W w), m v_dot = F - m g e_z.
void step(const MpcSettings& s, const std::array<Eigen::Vector3d, 2>& feet, const InputVector& u,
          double h, Body& b) {
  Eigen::Vector3d F(0, 0, -s.mass_kg * s.gravity_mps2), M = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d f = u.segment<3>(4 * i + 1);
    F += f;
    M += Eigen::Vector3d(0, 0, u(4 * i)) + (feet[i] - b.p_W).cross(f);
  }
  const Eigen::Matrix3d I_W = b.R_WB * s.inertia_diag_B_kgm2.asDiagonal() * b.R_WB.transpose();
  b.w_W += h * I_W.ldlt().solve(M - b.w_W.cross(I_W * b.w_W));
  b.v_W += h * F / s.mass_kg;
  b.p_W += h * b.v_W;
  const double angle = b.w_W.norm() * h;
  if (angle > 0) b.R_WB = Eigen::AngleAxisd(angle, b.w_W.normalized()).toRotationMatrix() * b.R_WB;
}

struct LoopResult {
  double final_att_err, final_height_err, final_speed, drift_speed, ise;
  bool all_ok;
};

LoopResult run(int n_p, int n_c) {
  MpcSettings s;
  s.horizon_prediction = n_p;
  s.horizon_control = n_c;
  SrbMpc mpc(s);
  const std::array<Eigen::Vector3d, 2> feet{Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(0.0, -0.1, 0.0)};
  Body b;
  b.p_W = {0.0, 0.0, 0.72};  // 3 cm low
  b.R_WB = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.06, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitX())).toRotationMatrix();
  b.w_W = {0.3, -0.2, 0.1};
  MpcInput in;
  in.desired.p_WB_W = {0.0, 0.0, 0.75};
  in.p_WF_W = feet;
  in.contacts = gait::ContactSchedule::all_stance(n_p);
  LoopResult r{0, 0, 0, 0, 0, true};
  const int sub = 10;  // 1 kHz physics, 100 Hz MPC with zero-order hold
  for (int k = 0; k < 60; ++k) {  // 0.6 s
    in.state.rpy_rad = zyx_of(b.R_WB);
    in.state.p_WB_W = b.p_W;
    in.state.w_WB_W = b.w_W;
    in.state.v_WB_W = b.v_W;
    const MpcOutput& out = mpc.update(in);
    r.all_ok = r.all_ok && out.status == MpcStatus::kOk;
    for (int i = 0; i < sub; ++i) step(s, feet, out.f_c, s.dt_s / sub, b);
    const Eigen::Vector3d rpy = zyx_of(b.R_WB);
    r.ise += s.dt_s * (rpy.squaredNorm() + (b.p_W.z() - 0.75) * (b.p_W.z() - 0.75));
  }
  r.final_att_err = zyx_of(b.R_WB).norm();
  r.final_height_err = std::abs(b.p_W.z() - 0.75);
  r.final_speed = b.w_W.norm() + std::abs(b.v_W.z());
  r.drift_speed = b.v_W.head<2>().norm();
  return r;
}

TEST(SrbMpcClosedLoop, ConvergesFromPerturbedHeightAndAttitude) {
  for (auto [n_p, n_c] : {std::pair{3, 1}, std::pair{10, 3}, std::pair{10, 10}, std::pair{20, 5}}) {
    const LoopResult r = run(n_p, n_c);
    std::printf("N_p=%2d N_c=%2d: ISE %.3e, at 0.6 s |rpy| %.2e rad, |dz| %.2e m, |w|+|v_z| %.2e, |v_xy| %.2e\n",
                n_p, n_c, r.ise, r.final_att_err, r.final_height_err, r.final_speed, r.drift_speed);
    EXPECT_TRUE(r.all_ok);
    // From 0.1 rad / 3 cm the errors fall by more than 20x in 0.6 s; the bounds (5 mrad, 2 mm,
    // 0.05 rad/s) leave room for the onset of the horizontal drift, which tilts the body.
    EXPECT_LT(r.final_att_err, 5e-3) << n_p << "/" << n_c;
    EXPECT_LT(r.final_height_err, 2e-3) << n_p << "/" << n_c;
    EXPECT_LT(r.final_speed, 5e-2) << n_p << "/" << n_c;
  }
}

}  // namespace
}  // namespace strider::mpc
