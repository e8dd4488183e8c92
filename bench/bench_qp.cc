// Benchmarks for control/qp: an MPC-sized condensed QP (paper eq. 13-16 on the single rigid
// body model of eq. 11-12, cold and warm-started) and a THOC-sized 6-level hierarchy (eq. 31).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include <array>
#include <random>

#include "control/qp/dense_qp.h"
#include "control/qp/hierarchical_qp.h"

namespace {

using strider::qp::DenseQp;
using strider::qp::HierarchicalQp;
using strider::qp::QpStatus;

constexpr int kHorizon = 10;
constexpr int kInputs = 8;    // per foot f_c = [tau_yaw, f_x, f_y, f_z] (eq. 9), two feet
constexpr int kStates = 13;   // [theta, p, omega, v, g] (eq. 12)
constexpr double kMass_kg = 45.0;
constexpr double kDt_s = 0.01;
constexpr double kMu = 0.6;
constexpr double kFzMax_N = 600.0;
constexpr double kYawFriction_m = 0.05;  // |tau_yaw| <= 0.05 m * f_z for the strip foot

// Condensed SRB MPC: X = Phi x0 + Theta U, H = Theta' Q Theta + R, g = Theta' Q (Phi x0 - X_ref).
// Steps 0..4 stand on the left foot, 5..9 on the right; the swing foot's inputs are forced to
// zero by equalities (eq. 15), the stance foot has the friction pyramid, f_z limits (eq. 14a-b)
// and a yaw-torque limit.
struct MpcQp {
  Eigen::MatrixXd H, A_eq, C;
  Eigen::VectorXd g_a, g_b, l, u;  // g for two neighbouring initial states (tick to tick)
};

MpcQp build_mpc_qp() {
  using Mat = Eigen::MatrixXd;
  const Eigen::Matrix3d I_B = Eigen::Vector3d(0.9, 0.8, 0.5).asDiagonal();
  const Eigen::Matrix3d I_inv = I_B.inverse();
  const std::array<Eigen::Vector3d, 2> r_foot = {Eigen::Vector3d(0.02, 0.1, -0.75),
                                                 Eigen::Vector3d(0.02, -0.1, -0.75)};
  Mat A = Mat::Identity(kStates, kStates);
  A.block<3, 3>(0, 6) = kDt_s * Eigen::Matrix3d::Identity();  // theta += dt omega (small angles)
  A.block<3, 3>(3, 9) = kDt_s * Eigen::Matrix3d::Identity();  // p += dt v
  A(11, 12) = kDt_s;                                           // v_z += dt g (g state = -9.81)
  Mat B = Mat::Zero(kStates, kInputs);
  for (int f = 0; f < 2; ++f) {
    Eigen::Matrix3d r_hat;
    r_hat << 0, -r_foot[f].z(), r_foot[f].y(), r_foot[f].z(), 0, -r_foot[f].x(), -r_foot[f].y(), r_foot[f].x(), 0;
    const int c = 4 * f;
    B.block<3, 1>(6, c) = kDt_s * I_inv.col(2);                       // tau_yaw about z
    B.block<3, 3>(6, c + 1) = kDt_s * I_inv * r_hat;                  // r x f
    B.block<3, 3>(9, c + 1) = (kDt_s / kMass_kg) * Eigen::Matrix3d::Identity();
  }
  const int nx = kStates * kHorizon;
  const int nu = kInputs * kHorizon;
  Mat Phi(nx, kStates), Theta = Mat::Zero(nx, nu);
  Mat Ak = Mat::Identity(kStates, kStates);
  for (int k = 0; k < kHorizon; ++k) {
    Ak = A * Ak;
    Phi.middleRows(kStates * k, kStates) = Ak;
    for (int j = 0; j <= k; ++j) {
      Mat Akj = Mat::Identity(kStates, kStates);
      for (int i = 0; i < k - j; ++i) Akj = A * Akj;
      Theta.block(kStates * k, kInputs * j, kStates, kInputs) = Akj * B;
    }
  }
  // Weights of the paper's section 6 (x, y positions free), R = 0.1 I.
  Eigen::VectorXd q(kStates);
  q << 3e6, 3e6, 1e7, 0, 0, 1e9, 1e3, 1e3, 1e4, 0, 0, 1e6, 0;
  const Mat Q = q.replicate(kHorizon, 1).asDiagonal();
  MpcQp m;
  m.H = Theta.transpose() * Q * Theta + 0.1 * Mat::Identity(nu, nu);
  Eigen::VectorXd x_ref(kStates);
  x_ref << 0, 0, 0, 0, 0, 0.75, 0, 0, 0, 1.0, 0, 0, -9.81;
  auto gradient = [&](const Eigen::VectorXd& x0) {
    return Eigen::VectorXd(Theta.transpose() * Q * (Phi * x0 - x_ref.replicate(kHorizon, 1)));
  };
  Eigen::VectorXd x0(kStates);
  x0 << 0.02, -0.01, 0.0, 0, 0, 0.73, 0.1, 0, 0, 0.9, 0.05, -0.1, -9.81;
  m.g_a = gradient(x0);
  x0(5) += 0.002;  // next tick: slightly different state
  x0(9) += 0.01;
  m.g_b = gradient(x0);

  m.A_eq = Mat::Zero(4 * kHorizon, nu);
  m.C = Mat::Zero(7 * kHorizon, nu);
  m.l = Eigen::VectorXd::Constant(7 * kHorizon, -std::numeric_limits<double>::infinity());
  m.u = Eigen::VectorXd::Zero(7 * kHorizon);
  for (int k = 0; k < kHorizon; ++k) {
    const int stance = k < kHorizon / 2 ? 0 : 1;
    const int s = kInputs * k + 4 * stance;        // stance foot inputs
    const int w = kInputs * k + 4 * (1 - stance);  // swing foot inputs
    for (int i = 0; i < 4; ++i) m.A_eq(4 * k + i, w + i) = 1.0;
    const int r = 7 * k;
    m.C(r + 0, s + 1) = 1;  m.C(r + 0, s + 3) = -kMu;   // f_x <= mu f_z
    m.C(r + 1, s + 1) = -1; m.C(r + 1, s + 3) = -kMu;   // -f_x <= mu f_z
    m.C(r + 2, s + 2) = 1;  m.C(r + 2, s + 3) = -kMu;
    m.C(r + 3, s + 2) = -1; m.C(r + 3, s + 3) = -kMu;
    m.C(r + 4, s + 3) = 1;  m.l(r + 4) = 0.0; m.u(r + 4) = kFzMax_N;  // 0 <= f_z <= 600 N
    m.C(r + 5, s + 0) = 1;  m.C(r + 5, s + 3) = -kYawFriction_m;
    m.C(r + 6, s + 0) = -1; m.C(r + 6, s + 3) = -kYawFriction_m;
  }
  return m;
}

void load_mpc(DenseQp& qp, const MpcQp& m) {
  qp.resize(static_cast<int>(m.H.rows()), static_cast<int>(m.A_eq.rows()), static_cast<int>(m.C.rows()));
  auto& p = qp.problem();
  p.H = m.H;
  p.g = m.g_a;
  p.A_eq = m.A_eq;
  p.C = m.C;
  p.l_in = m.l;
  p.u_in = m.u;
}

void BM_MpcQp_N10(benchmark::State& state) {
  const MpcQp m = build_mpc_qp();
  DenseQp qp(kInputs * kHorizon, 4 * kHorizon, 7 * kHorizon);
  load_mpc(qp, m);
  int iterations = 0;
  for (auto _ : state) {
    qp.reset_warm_start();
    const auto& r = qp.solve();
    if (r.status != QpStatus::kSolved) state.SkipWithError("MPC QP not solved");
    iterations = r.iterations;
  }
  state.counters["active_set_changes"] = iterations;
  state.counters["dual_residual"] = qp.result().dual_residual;
}
BENCHMARK(BM_MpcQp_N10)->Unit(benchmark::kMicrosecond);

void BM_DenseQp_WarmStart(benchmark::State& state) {
  const MpcQp m = build_mpc_qp();
  DenseQp qp(kInputs * kHorizon, 4 * kHorizon, 7 * kHorizon);
  load_mpc(qp, m);
  qp.solve();
  bool flip = false;
  int iterations = 0;
  for (auto _ : state) {
    qp.problem().g = flip ? m.g_a : m.g_b;  // the neighbouring tick's problem
    flip = !flip;
    const auto& r = qp.solve();
    if (r.status != QpStatus::kSolved) state.SkipWithError("MPC QP not solved");
    iterations = r.iterations;
  }
  state.counters["active_set_changes"] = iterations;
}
BENCHMARK(BM_DenseQp_WarmStart)->Unit(benchmark::kMicrosecond);

// Generic 6-level hierarchy shaped like THOC: 22 variables, 6..8 rows per level, 30 shared
// inequality rows and bounds around a random feasible point (seeded).
void fill_hierarchy(HierarchicalQp& hqp) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const std::array<int, 6> rows = {6, 8, 6, 4, 8, 8};
  constexpr int n = 22, n_in = 30;
  hqp.resize(n, n_in, rows);
  for (int i = 0; i < 6; ++i) {
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < rows[i]; ++r) hqp.level(i).A(r, c) = U(rng);
    for (int r = 0; r < rows[i]; ++r) hqp.level(i).b(r) = 3.0 * U(rng);
  }
  Eigen::VectorXd x_f(n);
  for (int j = 0; j < n; ++j) x_f(j) = U(rng);
  auto& c = hqp.constraints();
  for (int col = 0; col < n; ++col)
    for (int r = 0; r < n_in; ++r) c.C(r, col) = U(rng);
  const Eigen::VectorXd cx = c.C * x_f;
  c.l_in = cx.array() - 0.3;
  c.u_in = cx.array() + 0.3;
  c.lb = x_f.array() - 1.0;
  c.ub = x_f.array() + 1.0;
}

void BM_Hqp_22x6(benchmark::State& state) {
  HierarchicalQp hqp(22, 6, 14, 40);
  fill_hierarchy(hqp);
  const bool cold = state.range(0) == 0;
  int iterations = 0;
  for (auto _ : state) {
    if (cold) hqp.reset_warm_start();
    const auto& r = hqp.solve();
    if (r.status != QpStatus::kSolved) state.SkipWithError("hierarchy not solved");
    iterations = r.iterations;
  }
  state.counters["active_set_changes"] = iterations;
}
BENCHMARK(BM_Hqp_22x6)->Arg(0)->Arg(1)->ArgName("warm")->Unit(benchmark::kMicrosecond);

}  // namespace
