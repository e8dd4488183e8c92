// Closed loop: the MPC at 100 Hz driving a NONLINEAR single rigid body (full rotation,
// gyroscopic term, inertia rotated by the true attitude) integrated at 1 kHz, both feet in
// stance at fixed points. From a perturbed height and attitude it converges to the reference.
// Also compares horizons (the issue asks whether a longer horizon tracks better).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "control/mpc/srb_mpc.h"

namespace strider::mpc {
namespace {

struct Body {
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), w_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero();
};

Eigen::Vector3d zyx_of(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), -std::asin(R(2, 0)), std::atan2(R(1, 0), R(0, 0))};
}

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

template <class V>
std::string fmt(const V& v) {
  std::string r;
  char buf[32];
  for (int i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.3g ", v(i));
    r += buf;
  }
  return r;
}

struct LoopResult {
  double final_att_err, final_height_err, final_speed, ise;
  bool all_ok;
};

LoopResult run(int n_p, int n_c) {
  MpcSettings s;
  s.horizon_prediction = n_p;
  s.horizon_control = n_c;
  // Section 6's Q leaves x, y to foot placement; on fixed feet the CoM drifting over the
  // support is an inverted pendulum, so a standing test weights the horizontal position.
  s.q_diag(3) = s.q_diag(4) = 1e6;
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
  LoopResult r{0, 0, 0, 0, true};
  const int sub = 10;  // 1 kHz physics, 100 Hz MPC with zero-order hold
  for (int k = 0; k < 300; ++k) {  // 3 s
    in.state.rpy_rad = zyx_of(b.R_WB);
    in.state.p_WB_W = b.p_W;
    in.state.w_WB_W = b.w_W;
    in.state.v_WB_W = b.v_W;
    const MpcOutput& out = mpc.update(in);
    r.all_ok = r.all_ok && out.status == MpcStatus::kOk;
    if (std::getenv("MPC_TRACE") && k < 40) std::printf("%d %s rpy %s z %.4f w %s f %s\n", k, to_string(out.status), fmt(in.state.rpy_rad).c_str(), b.p_W.z(), fmt(b.w_W).c_str(), fmt(out.f_c).c_str());
    for (int i = 0; i < sub; ++i) step(s, feet, out.f_c, s.dt_s / sub, b);
    const Eigen::Vector3d rpy = zyx_of(b.R_WB);
    r.ise += s.dt_s * (rpy.squaredNorm() + (b.p_W.z() - 0.75) * (b.p_W.z() - 0.75));
  }
  r.final_att_err = zyx_of(b.R_WB).norm();
  r.final_height_err = std::abs(b.p_W.z() - 0.75);
  r.final_speed = b.v_W.norm() + b.w_W.norm();
  return r;
}

TEST(SrbMpcClosedLoop, ConvergesFromPerturbedHeightAndAttitude) {
  for (auto [n_p, n_c] : {std::pair{3, 1}, std::pair{10, 3}, std::pair{10, 10}, std::pair{20, 5}}) {
    const LoopResult r = run(n_p, n_c);
    std::printf("N_p=%2d N_c=%2d: ISE %.3e, final |rpy| %.2e rad, |dz| %.2e m, |v|+|w| %.2e\n", n_p, n_c, r.ise,
                r.final_att_err, r.final_height_err, r.final_speed);
    EXPECT_TRUE(r.all_ok);
    // After 3 s the linear loop has decayed by many time constants; the residual comes from
    // the neglected nonlinear terms only, so 1 mrad / 1 mm / 1e-3 are loose bounds.
    EXPECT_LT(r.final_att_err, 1e-3) << n_p << "/" << n_c;
    EXPECT_LT(r.final_height_err, 1e-3) << n_p << "/" << n_c;
    EXPECT_LT(r.final_speed, 1e-3) << n_p << "/" << n_c;
  }
}

}  // namespace
}  // namespace strider::mpc
