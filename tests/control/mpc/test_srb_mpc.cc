// SrbMpc (eq. 13-16): the condensed QP against an independent batch least-squares and the
// closed-form LQ solution, constraint satisfaction (eq. 14) and gait equality (eq. 15) on
// random hard cases, the yaw-moment cone active, no allocation in update().
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "control/mpc/srb_mpc.h"
#include "control/mpc/strip_foot_cone.h"
#include "tests/support/alloc_counter.h"

namespace strider::mpc {
namespace {

constexpr double kHeight = 0.75;

MpcInput standing_input(int steps) {
  MpcInput in;
  in.state.p_WB_W = {0.0, 0.0, kHeight};
  in.desired.p_WB_W = {0.0, 0.0, kHeight};
  in.p_WF_W = {Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(0.0, -0.1, 0.0)};
  in.contacts = gait::ContactSchedule::all_stance(steps);
  return in;
}

// Independent prediction: simulate x_{j+1} = A x_j + B_j u_{min(j, N_c-1)} for a given U.
Eigen::VectorXd simulate(const MpcData& d, const Eigen::VectorXd& x0, const Eigen::VectorXd& U) {
  Eigen::VectorXd X(kStateDim * d.n_p);
  StateVector x = x0;
  for (int j = 0; j < d.n_p; ++j) {
    const int move = std::min(j, d.n_c - 1);
    x = d.A * x + d.B[j] * U.segment<kInputDim>(kInputDim * move);
    X.segment<kStateDim>(kStateDim * j) = x;
  }
  return X;
}

TEST(SrbMpc, UnconstrainedSolutionEqualsClosedFormAndBatchLeastSquares) {
  for (auto [n_p, n_c] : {std::pair{3, 1}, std::pair{6, 3}, std::pair{10, 10}}) {
    MpcSettings s;
    s.horizon_prediction = n_p;
    s.horizon_control = n_c;
    SrbMpc mpc(s);
    // Small perturbation from standing: forces stay well inside the cones (checked below).
    MpcInput in = standing_input(n_p);
    in.state.rpy_rad = {0.002, -0.001, 0.003};
    in.state.p_WB_W.z() = kHeight - 0.0005;
    in.state.v_WB_W = {0.002, -0.001, 0.001};
    in.desired.v_WB_W = {0.003, 0.0, 0.0};
    const MpcOutput& out = mpc.update(in);
    ASSERT_EQ(out.status, MpcStatus::kOk) << to_string(out.status);
    const MpcData& d = mpc.data();
    const Eigen::VectorXd U_qp = mpc.qp().x();
    const int n = kInputDim * n_c;

    // Premise: no inequality active (every row and bound has slack), no swing foot.
    for (int c = 0; c < n_c; ++c)
      for (int i = 0; i < 2; ++i) {
        const Eigen::Vector4d f = U_qp.segment<4>(kInputDim * c + 4 * i);
        EXPECT_LT(strip_foot_cone_residual(s, f, 0.0), -1.0) << "a constraint is within 1 N of active";
      }

    // Independent condensing: Theta column by column from unit inputs, Psi from x0 = e_i.
    Eigen::MatrixXd Theta(kStateDim * n_p, n), Psi(kStateDim * n_p, kStateDim);
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k);
      Theta.col(k) = simulate(d, StateVector::Zero(), e);
    }
    for (int k = 0; k < kStateDim; ++k) Psi.col(k) = simulate(d, StateVector::Unit(k), Eigen::VectorXd::Zero(n));
    // Reference integrated independently.
    Eigen::VectorXd X_ref(kStateDim * n_p);
    for (int j = 0; j < n_p; ++j) {
      StateVector x = StateVector::Zero();
      x.segment<3>(3) = in.desired.p_WB_W + (j + 1) * s.dt_s * in.desired.v_WB_W;
      x.segment<3>(9) = in.desired.v_WB_W;
      x(12) = s.gravity_mps2;
      X_ref.segment<kStateDim>(kStateDim * j) = x;
    }
    const Eigen::VectorXd x0 = to_state_vector(in.state, s.gravity_mps2);
    // Condensed matrices: relative agreement to rounding (entries built by different sums).
    EXPECT_LT((Theta - d.Theta_view()).norm(), 1e-12 * (1.0 + Theta.norm()));
    EXPECT_LT((Psi - d.Psi_view()).norm(), 1e-12 * (1.0 + Psi.norm()));
    EXPECT_LT((X_ref - d.X_ref_view()).norm(), 1e-12);

    // Batch least squares of eq. 13a: min ||sqrt(Q)(Theta U + Psi x0 - X_ref)||^2 + ||sqrt(R)(U - U_w)||^2.
    Eigen::VectorXd q_sqrt(kStateDim * n_p), r_sqrt(n);
    for (int j = 0; j < n_p; ++j) q_sqrt.segment<kStateDim>(kStateDim * j) = s.q_diag.cwiseSqrt();
    for (int c = 0; c < n_c; ++c) r_sqrt.segment<kInputDim>(kInputDim * c) = s.r_diag.cwiseSqrt();
    Eigen::MatrixXd M(kStateDim * n_p + n, n);
    M << q_sqrt.asDiagonal() * Theta, Eigen::MatrixXd(r_sqrt.asDiagonal());
    Eigen::VectorXd b(kStateDim * n_p + n);
    // Input reference: half the weight on each foot's f_z (both feet in stance).
    Eigen::VectorXd U_w = Eigen::VectorXd::Zero(n);
    for (int c = 0; c < n_c; ++c) U_w(kInputDim * c + 3) = U_w(kInputDim * c + 7) = 0.5 * s.mass_kg * s.gravity_mps2;
    b << q_sqrt.cwiseProduct(X_ref - Psi * x0), r_sqrt.cwiseProduct(U_w);
    const Eigen::VectorXd U_ls = M.colPivHouseholderQr().solve(b);

    // Closed form of eq. 16b: U = -H^-1 G / 2.
    const Eigen::VectorXd U_cf = -0.5 * Eigen::MatrixXd(d.H_view()).ldlt().solve(Eigen::VectorXd(d.G_view()));

    // Forces are O(200 N); H's condition number is ~1e8 here, so agreement to 1e-6 N relative
    // to the force scale is what double precision supports.
    const double scale = U_ls.norm();
    EXPECT_LT((U_cf - U_ls).norm(), 1e-7 * scale) << n_p << "/" << n_c;
    EXPECT_LT((U_qp - U_ls).norm(), 1e-6 * scale) << n_p << "/" << n_c;
    EXPECT_LT((out.f_c - U_ls.head<kInputDim>()).norm(), 1e-6 * scale);
    // Weight support: total f_z near m g (the state is almost at rest; the 0.5 mm height error
    // under Q_z = 1e9 asks for some 10 % extra).
    EXPECT_NEAR(out.f_c(3) + out.f_c(7), s.mass_kg * s.gravity_mps2, 0.15 * s.mass_kg * s.gravity_mps2);
    // The reported prediction is the model's prediction for the solved moves.
    const Eigen::VectorXd X = simulate(d, x0, U_qp);
    for (int j = 0; j < n_p; ++j) EXPECT_LT((out.x_pred[j] - X.segment<kStateDim>(kStateDim * j)).norm(), 1e-9);
  }
}

gait::ContactSchedule random_schedule(std::mt19937& rng, int steps) {
  // Walking-like: one leg in stance, the other in swing, touching down at a random step.
  std::uniform_int_distribution<int> kind(0, 3), switch_at(0, steps);
  gait::ContactSchedule c = gait::ContactSchedule::all_stance(steps);
  const int k = kind(rng);
  if (k == 0) return c;
  const int swing = k == 1 ? gait::kLeft : gait::kRight;
  const int td = switch_at(rng);
  for (int j = 0; j < td; ++j) c.stance[j][swing] = false;
  if (k == 3) {  // the other leg lifts off after the touchdown
    for (int j = td + 2; j < steps; ++j) c.stance[j][1 - swing] = false;
  }
  return c;
}

TEST(SrbMpc, ConstraintsAndGaitEqualityHoldOnRandomDisturbedStates) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto [n_p, n_c] : {std::pair{3, 1}, std::pair{10, 10}, std::pair{10, 4}}) {
    MpcSettings s;
    s.horizon_prediction = n_p;
    s.horizon_control = n_c;
    SrbMpc mpc(s);
    int solved = 0;
    for (int trial = 0; trial < 150; ++trial) {
      MpcInput in = standing_input(n_p);
      in.state.rpy_rad = {0.4 * u(rng), 0.4 * u(rng), 0.8 * u(rng)};
      in.state.p_WB_W = {0.1 * u(rng), 0.1 * u(rng), kHeight + 0.12 * u(rng)};
      in.state.w_WB_W = {3.0 * u(rng), 3.0 * u(rng), 3.0 * u(rng)};
      in.state.v_WB_W = {2.0 * u(rng), 1.0 * u(rng), 1.0 * u(rng)};
      in.desired.v_WB_W = {1.5, 0.0, 0.0};
      in.desired.w_WB_W = {0.0, 0.0, 0.5 * u(rng)};
      in.p_WF_W[0] = {0.2 * u(rng), 0.1 + 0.05 * u(rng), 0.0};
      in.p_WF_W[1] = {0.2 * u(rng), -0.1 + 0.05 * u(rng), 0.0};
      in.yaw_WF_rad = {1.6 * u(rng), 1.6 * u(rng)};  // turned feet: eq. 14b-c in each foot's frame
      in.contacts = random_schedule(rng, n_p);
      const MpcOutput& out = mpc.update(in);
      ASSERT_EQ(out.status, MpcStatus::kOk) << "trial " << trial << " qp " << qp::to_string(out.qp_status);
      ++solved;
      const auto U = mpc.qp().x();
      for (int c = 0; c < n_c; ++c) {
        for (int i = 0; i < 2; ++i) {
          const Eigen::Vector4d f = U.segment<4>(kInputDim * c + 4 * i);
          if (in.contacts.stance[c][i]) {
            // Violation tolerance: QP feasibility 1e-9 per unit row norm, rows have norm <= 1/L_heel.
            EXPECT_LE(strip_foot_cone_residual(s, f, in.yaw_WF_rad[i]), 1e-6) << "trial " << trial << " move " << c;
          } else {
            EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9) << "swing foot wrench not zero, trial " << trial;
          }
        }
      }
    }
    EXPECT_EQ(solved, 150);
  }
}

TEST(SrbMpc, SwingFootPredictedWithoutWrenchUntilTouchdown) {
  MpcSettings s;
  s.horizon_prediction = 6;
  s.horizon_control = 6;
  SrbMpc mpc(s);
  MpcInput in = standing_input(6);
  in.state.p_WB_W.z() = kHeight - 0.03;
  for (int j = 0; j < 3; ++j) in.contacts.stance[j][gait::kRight] = false;  // right lands at step 3
  const MpcOutput& out = mpc.update(in);
  ASSERT_EQ(out.status, MpcStatus::kOk);
  const auto U = mpc.qp().x();
  for (int c = 0; c < 3; ++c) EXPECT_LT(U.segment<4>(kInputDim * c + 4).norm(), 1e-9);
  // After touchdown the right foot shares the load (it helps lift the base back up).
  for (int c = 3; c < 6; ++c) EXPECT_GT(U(kInputDim * c + 7), 10.0);
  // The B of a swing step has zero right-foot columns, of a stance step not.
  EXPECT_EQ(mpc.data().B[1].rightCols<4>().norm(), 0.0);
  EXPECT_GT(mpc.data().B[4].rightCols<4>().norm(), 0.0);
}

TEST(SrbMpc, YawMomentConeIsActiveForALargeYawError) {
  MpcSettings s;
  SrbMpc mpc(s);
  MpcInput in = standing_input(s.horizon_prediction);
  in.desired.rpy_rad.z() = 0.4;  // yaw error 0.4 rad, Q_yaw = 1e7: wants a huge yaw moment
  const MpcOutput& out = mpc.update(in);
  ASSERT_EQ(out.status, MpcStatus::kOk);
  // Some yaw-cone row of eq. 14c is active: |+-tau/L + f_y| = mu f_z within solver tolerance.
  double best = 1e9;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector4d f = out.f_c.segment<4>(4 * i);
    EXPECT_LE(strip_foot_cone_residual(s, f, 0.0), 1e-6);
    const double toe = std::abs(f(0) / s.l_toe_m + f(2)) - s.mu * f(3);
    const double heel = std::abs(-f(0) / s.l_heel_m + f(2)) - s.mu * f(3);
    best = std::min({best, std::abs(toe), std::abs(heel)});
  }
  EXPECT_LT(best, 1e-6);
  EXPECT_GT(out.f_c(0) + out.f_c(4), 1.0);  // positive yaw moment towards the target

  // With a long foot (cone far away) the same error gets a larger total yaw moment.
  MpcSettings wide = s;
  wide.l_toe_m = wide.l_heel_m = 10.0;
  SrbMpc mpc_wide(wide);
  const MpcOutput& out_wide = mpc_wide.update(in);
  ASSERT_EQ(out_wide.status, MpcStatus::kOk);
  const auto yaw_moment = [](const MpcOutput& o, double y) {
    // tau_yaw plus the moment of f_x about the CoM's vertical (feet at y = +-0.1).
    return o.f_c(0) + o.f_c(4) - y * o.f_c(1) + y * o.f_c(5);
  };
  EXPECT_GT(yaw_moment(out_wide, 0.1), yaw_moment(out, 0.1) + 1.0);
}

TEST(SrbMpc, ForeAftMuScaleMovesOnlyTheFxBound) {
  // Residual rows: f_x is bound by scale mu f_z, f_y and the yaw rows keep mu.
  MpcSettings s;
  s.mu = 0.4;
  s.fore_aft_mu_scale = 1.3;
  const double fz = 400.0;
  EXPECT_LE(strip_foot_cone_residual(s, {0.0, 1.29 * 0.4 * fz, 0.0, fz}, 0.0), 0.0);
  EXPECT_NEAR(strip_foot_cone_residual(s, {0.0, -1.31 * 0.4 * fz, 0.0, fz}, 0.0), 0.01 * 0.4 * fz, 1e-9);
  EXPECT_NEAR(strip_foot_cone_residual(s, {0.0, 0.0, 1.01 * 0.4 * fz, fz}, 0.0), 0.01 * 0.4 * fz, 1e-9);

  // In the QP: a large forward velocity error, weighted well above section 6's 1e3, asks for
  // more f_x than friction allows; the solution sits on the f_x rows, which the scale moves by
  // exactly its factor per unit f_z.
  MpcInput in = standing_input(3);
  in.desired.v_WB_W = {3.0, 0.0, 0.0};
  s.q_diag(9) = 1e8;
  double ratio[2] = {0.0, 0.0};
  const double scales[2] = {1.0, 1.3};
  for (int k = 0; k < 2; ++k) {
    MpcSettings sk = s;
    sk.fore_aft_mu_scale = scales[k];
    SrbMpc mpc(sk);
    const MpcOutput& out = mpc.update(in);
    ASSERT_EQ(out.status, MpcStatus::kOk);
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector4d f = out.f_c.segment<4>(4 * i);
      EXPECT_LE(strip_foot_cone_residual(sk, f, 0.0), 1e-6);
      EXPECT_NEAR(f(1), scales[k] * sk.mu * f(3), 1e-6) << "f_x not at its friction bound, scale " << scales[k];
    }
    ratio[k] = (out.f_c(1) + out.f_c(5)) / (out.f_c(3) + out.f_c(7));
  }
  EXPECT_NEAR(ratio[1] / ratio[0], 1.3, 1e-6);
}

TEST(SrbMpc, UpdateDoesNotAllocate) {
  for (int n : {3, 10}) {
    MpcSettings s;
    s.horizon_prediction = n;
    s.horizon_control = n == 3 ? 1 : 10;
    SrbMpc mpc(s);
    MpcInput in = standing_input(n);
    in.state.v_WB_W.x() = 1.4;
    in.desired.v_WB_W.x() = 1.5;
    in.state.rpy_rad = {0.05, -0.03, 0.02};
    for (int j = 0; j < n / 2; ++j) in.contacts.stance[j][gait::kLeft] = false;
    mpc.update(in);  // warm-up (first solve may size nothing, but keep the window clean)
    test::AllocationGuard guard;
    for (int k = 0; k < 5; ++k) {
      in.state.p_WB_W.z() += 0.001;
      mpc.update(in);
    }
    EXPECT_EQ(guard.count(), 0u) << "N_p = " << n;
    EXPECT_EQ(mpc.output().status, MpcStatus::kOk);
  }
}

TEST(SrbMpc, BadInputIsReportedNotThrown) {
  SrbMpc mpc(MpcSettings{});
  MpcInput in = standing_input(3);
  in.state.w_WB_W.x() = std::nan("");
  EXPECT_EQ(mpc.update(in).status, MpcStatus::kBadInput);
  in = standing_input(2);  // schedule shorter than N_p = 3
  EXPECT_EQ(mpc.update(in).status, MpcStatus::kBadInput);
  EXPECT_FALSE(mpc.set_horizons(3, 4));
  EXPECT_FALSE(mpc.set_horizons(kMaxHorizon + 1, 1));
  EXPECT_TRUE(mpc.set_horizons(10, 10));
}

TEST(SrbMpc, InvalidSettingsNameTheField) {
  MpcSettings s;
  s.mu = -1.0;
  try {
    SrbMpc mpc(s);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mu"), std::string::npos) << e.what();
  }
  s = MpcSettings{};
  s.horizon_control = 5;  // > horizon_prediction = 3
  EXPECT_THROW(SrbMpc{s}, std::invalid_argument);
}

}  // namespace

TEST(SrbMpc, StripFootConeActsInTheFootsFrame) {
  // A foot turned by 90 degrees: its fore-aft direction is W y, its lateral direction -W x.
  // Independent check: rotate the world force into the foot by hand and evaluate the foot-frame
  // rows of eq. 14b-c for a foot along W x.
  MpcSettings s;
  s.mu = 0.4;
  s.fore_aft_mu_scale = 0.6;
  const double fz = 400.0, half_pi = std::numbers::pi / 2.0;
  // W y is fore-aft: bound 0.6 mu f_z = 96 N; W x is lateral: bound mu f_z = 160 N.
  EXPECT_LE(strip_foot_cone_residual(s, {0.0, 0.0, 95.0, fz}, half_pi), 0.0);
  EXPECT_NEAR(strip_foot_cone_residual(s, {0.0, 0.0, 97.0, fz}, half_pi), 1.0, 1e-9);
  EXPECT_LE(strip_foot_cone_residual(s, {0.0, 150.0, 0.0, fz}, half_pi), 0.0);
  // Along W x (yaw 0) the same forces read the other way round.
  EXPECT_NEAR(strip_foot_cone_residual(s, {0.0, 150.0, 0.0, fz}, 0.0), 150.0 - 96.0, 1e-9);
  // Random wrenches and yaws against the hand rotation.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double yaw = 3.0 * u(rng);
    const Eigen::Vector4d f_W(30.0 * u(rng), 200.0 * u(rng), 200.0 * u(rng), 400.0 + 100.0 * u(rng));
    const double c = std::cos(yaw), sn = std::sin(yaw);
    const Eigen::Vector4d f_F(f_W(0), c * f_W(1) + sn * f_W(2), -sn * f_W(1) + c * f_W(2), f_W(3));
    EXPECT_NEAR(strip_foot_cone_residual(s, f_W, yaw), strip_foot_cone_residual(s, f_F, 0.0), 1e-9) << "yaw " << yaw;
  }
  // The rows the QP gets agree with the residual: C f within [l, u] exactly when it is <= 0.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(kConeRowsPerFoot, 4);
  Eigen::VectorXd l = Eigen::VectorXd::Zero(kConeRowsPerFoot), up = Eigen::VectorXd::Zero(kConeRowsPerFoot);
  add_strip_foot_cone_rows(s, half_pi, 0, 0, C, l, up);
  for (const Eigen::Vector4d& f : {Eigen::Vector4d(0.0, 0.0, 95.0, fz), Eigen::Vector4d(0.0, 0.0, 97.0, fz),
                                  Eigen::Vector4d(0.0, 150.0, 0.0, fz), Eigen::Vector4d(12.0, 100.0, 0.0, fz)}) {
    const Eigen::VectorXd v = C * f;
    const bool inside = ((v - l).minCoeff() >= 0.0) && ((up - v).minCoeff() >= 0.0);
    EXPECT_EQ(inside, strip_foot_cone_residual(s, f, half_pi) <= 0.0) << f.transpose();
  }
}

}  // namespace strider::mpc
