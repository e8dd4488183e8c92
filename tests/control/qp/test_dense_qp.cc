// DenseQp against independent truth: closed-form solutions, KKT conditions computed from the
// data, and brute-force active-set enumeration on small problems.
#include "control/qp/dense_qp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/control/qp/qp_test_util.h"
#include "tests/support/alloc_counter.h"

namespace strider::qp {
namespace {

using test::kInf;
using test::QpData;
using test::RandomQpOptions;

// KKT tolerance: data entries are O(1) and the reduced problems are well conditioned
// (H >= 0.1 I or bounded PSD), so rounding contributes ~1e-13; the Tikhonov term left after
// proximal refinement is rho * 1e-4 * |w| ~ 1e-13. A wrong active set gives O(0.1) errors.
constexpr double kKktTol = 1e-8;

Eigen::VectorXd vec(const DenseQp::ConstVecMap& m) { return m; }

test::Kkt solver_kkt(const DenseQp& qp, const QpData& d) {
  return test::kkt(d, vec(qp.x()), vec(qp.y_eq()), vec(qp.z_in()), vec(qp.z_bound()));
}

TEST(DenseQp, UnconstrainedMatchesLinearSolve) {
  std::mt19937 rng(1);
  DenseQp qp(12, 0, 0);
  const QpData d = test::random_qp(rng, {.n = 12, .bounds = false});
  test::load(qp, d);
  ASSERT_EQ(qp.solve().status, QpStatus::kSolved);
  const Eigen::VectorXd x_ref = d.H.ldlt().solve(-d.g);
  // H >= 0.1 I, |g| <= 3: x is O(10); 1e-9 leaves room for rounding in both solves.
  EXPECT_LT((vec(qp.x()) - x_ref).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(qp.result().iterations, 0);
}

TEST(DenseQp, DiagonalBoxProblemIsClamp) {
  // min sum h_i/2 x_i^2 + g_i x_i, lb <= x <= ub: x_i = clamp(-g_i/h_i), z_i = -(h_i x_i + g_i).
  DenseQp qp(4, 0, 0);
  qp.resize(4, 0, 0);
  auto& p = qp.problem();
  p.H.diagonal() << 1.0, 2.0, 4.0, 0.5;
  p.g << -3.0, 1.0, 0.0, 2.0;
  p.lb << -1.0, -1.0, -1.0, -1.0;
  p.ub << 1.0, 1.0, 1.0, 1.0;
  ASSERT_EQ(qp.solve().status, QpStatus::kSolved);
  const Eigen::Vector4d x_ref(1.0, -0.5, 0.0, -1.0);
  const Eigen::Vector4d w_ref(2.0, 0.0, 0.0, -1.5);
  // Exact arithmetic on small integers/halves: only rounding remains.
  EXPECT_LT((vec(qp.x()) - x_ref).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((vec(qp.z_bound()) - w_ref).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DenseQp, BoundedLinearProgramReachesVertex) {
  // H = 0 (PSD, the extreme case): min g'x on a box is the vertex -sign(g).
  DenseQp qp(5, 0, 0);
  qp.resize(5, 0, 0);
  auto& p = qp.problem();
  p.g << 1.0, -2.0, 0.5, -0.1, 3.0;
  p.lb.setConstant(-1.0);
  p.ub.setConstant(1.0);
  ASSERT_EQ(qp.solve().status, QpStatus::kSolved);
  const Eigen::VectorXd x_ref = -p.g.cwiseSign();
  EXPECT_LT((vec(qp.x()) - x_ref).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(qp.result().dual_residual, kKktTol);
}

void expect_random_kkt(const RandomQpOptions& o, int trials, unsigned seed) {
  std::mt19937 rng(seed);
  DenseQp qp(o.n, o.n_eq, o.n_in);
  int active_rows = 0;
  for (int t = 0; t < trials; ++t) {
    const QpData d = test::random_qp(rng, o);
    test::load(qp, d);
    const QpResult& r = qp.solve();
    ASSERT_EQ(r.status, QpStatus::kSolved) << "trial " << t;
    const test::Kkt k = solver_kkt(qp, d);
    EXPECT_LT(k.worst(), kKktTol) << "trial " << t << " primal " << k.primal << " stat " << k.stationarity
                                  << " compl " << k.complementarity << " sign " << k.dual_sign;
    // The solver's own residuals must agree with the independent ones.
    EXPECT_LT(r.primal_residual, kKktTol);
    EXPECT_LT(r.dual_residual, kKktTol);
    active_rows += static_cast<int>((qp.z_in().array() != 0.0).count() + (qp.z_bound().array() != 0.0).count());
  }
  // The generator must exercise active constraints, else the test proves little.
  EXPECT_GT(active_rows, trials);
}

TEST(DenseQp, RandomPositiveDefiniteSatisfiesKkt) {
  expect_random_kkt({.n = 20, .n_eq = 5, .n_in = 30}, 60, 11);
}

TEST(DenseQp, RandomSemiDefiniteSatisfiesKkt) {
  expect_random_kkt({.n = 20, .n_eq = 4, .n_in = 25, .psd = true}, 60, 12);
}

TEST(DenseQp, RandomNoEqualitiesSatisfiesKkt) {
  expect_random_kkt({.n = 30, .n_eq = 0, .n_in = 60}, 40, 13);
}

TEST(DenseQp, RedundantEqualitiesAreDropped) {
  expect_random_kkt({.n = 15, .n_eq = 8, .n_in = 10, .redundant_eq = 3}, 40, 14);
  std::mt19937 rng(15);
  DenseQp qp(15, 8, 10);
  test::load(qp, test::random_qp(rng, {.n = 15, .n_eq = 8, .n_in = 10, .redundant_eq = 3}));
  ASSERT_EQ(qp.solve().status, QpStatus::kSolved);
  EXPECT_EQ(qp.result().eq_rank, 5);
}

TEST(DenseQp, InconsistentEqualitiesAreInfeasible) {
  DenseQp qp(3, 3, 0);
  qp.resize(3, 3, 0);
  auto& p = qp.problem();
  p.H.setIdentity();
  p.A_eq << 1, 1, 0,  //
      0, 1, 1,        //
      1, 2, 1;        // = row0 + row1, but b says 3 != 1 + 1
  p.b_eq << 1, 1, 3;
  EXPECT_EQ(qp.solve().status, QpStatus::kInfeasible);
  p.b_eq(2) = 2.0;  // now consistent: must solve
  EXPECT_EQ(qp.solve().status, QpStatus::kSolved);
  EXPECT_EQ(qp.result().eq_rank, 2);
  EXPECT_LT(qp.result().primal_residual, kKktTol);
}

TEST(DenseQp, InfeasibleInequalitiesAreReported) {
  // x0 + x1 >= 3 with x <= 1 componentwise cannot hold.
  DenseQp qp(2, 0, 1);
  qp.resize(2, 0, 1);
  auto& p = qp.problem();
  p.H.setIdentity();
  p.C << 1, 1;
  p.l_in << 3;
  p.ub << 1, 1;
  EXPECT_EQ(qp.solve().status, QpStatus::kInfeasible);
  p.l_in << 2;  // exactly reachable at the vertex (1, 1)
  ASSERT_EQ(qp.solve().status, QpStatus::kSolved);
  EXPECT_LT((vec(qp.x()) - Eigen::Vector2d(1, 1)).norm(), 1e-9);
}

TEST(DenseQp, EqualityAgainstBoundIsInfeasible) {
  DenseQp qp(2, 1, 0);
  qp.resize(2, 1, 0);
  auto& p = qp.problem();
  p.H.setIdentity();
  p.A_eq << 1, 0;
  p.b_eq << 2;
  p.ub << 1, 1;
  EXPECT_EQ(qp.solve().status, QpStatus::kInfeasible);
}

TEST(DenseQp, AgreesWithActiveSetEnumeration) {
  std::mt19937 rng(21);
  int checked = 0;
  for (int t = 0; t < 150; ++t) {
    const int n = 2 + t % 5;          // 2..6
    const bool bounds = (t % 3 == 0);  // bounds add n rows: keep the total <= 8 + n small
    const int n_in = bounds ? 3 : 4 + t % 5;
    const int n_eq = t % 4 == 0 ? 1 : 0;
    const QpData d = test::random_qp(rng, {.n = n, .n_eq = n_eq, .n_in = n_in, .bounds = bounds});
    DenseQp qp(n, n_eq, n_in);
    test::load(qp, d);
    ASSERT_EQ(qp.solve().status, QpStatus::kSolved);
    const auto ref = test::brute_force(d);
    ASSERT_TRUE(ref.has_value()) << "trial " << t;
    // H >= 0.1 I makes the minimiser unique and Lipschitz in the data; both methods solve
    // small well-conditioned linear systems, so they agree to rounding (~1e-13).
    EXPECT_LT((vec(qp.x()) - *ref).cwiseAbs().maxCoeff(), 1e-8) << "trial " << t;
    ++checked;
  }
  EXPECT_EQ(checked, 150);
}

TEST(DenseQp, WarmStartSameAnswerFewerIterations) {
  std::mt19937 rng(31);
  const RandomQpOptions o{.n = 40, .n_eq = 6, .n_in = 60, .g_scale = 6.0};
  DenseQp cold(o.n, o.n_eq, o.n_in);
  DenseQp warm(o.n, o.n_eq, o.n_in);
  int cold_total = 0, warm_total = 0;
  QpData d = test::random_qp(rng, o);
  test::load(warm, d);
  ASSERT_EQ(warm.solve().status, QpStatus::kSolved);
  for (int t = 0; t < 20; ++t) {
    // A slowly changing problem, as from one control tick to the next.
    d.g += 0.01 * test::random_matrix(rng, o.n, 1);
    test::load(cold, d);
    cold.reset_warm_start();
    test::load(warm, d);
    ASSERT_EQ(cold.solve().status, QpStatus::kSolved);
    ASSERT_EQ(warm.solve().status, QpStatus::kSolved);
    // Same unique minimiser (H PD) reached by two paths: rounding-level agreement.
    EXPECT_LT((vec(cold.x()) - vec(warm.x())).cwiseAbs().maxCoeff(), 1e-9);
    cold_total += cold.result().iterations;
    warm_total += warm.result().iterations;
  }
  EXPECT_GT(cold_total, 0);
  EXPECT_LT(warm_total, cold_total / 2);
}

TEST(DenseQp, BadInputIsRejected) {
  DenseQp qp(3, 1, 2);
  EXPECT_FALSE(qp.resize(4, 0, 0));
  EXPECT_FALSE(qp.resize(3, 2, 0));
  EXPECT_FALSE(qp.resize(3, 0, 3));
  EXPECT_THROW(DenseQp(-1, 0, 0), std::invalid_argument);

  auto fresh = [&] {
    qp.resize(3, 1, 2);
    qp.problem().H.setIdentity();
    qp.problem().A_eq << 1, 1, 1;
    qp.problem().C.setOnes();
  };
  fresh();
  EXPECT_EQ(qp.solve().status, QpStatus::kSolved);
  fresh();
  qp.problem().H(1, 2) = std::nan("");
  EXPECT_EQ(qp.solve().status, QpStatus::kBadInput);
  fresh();
  qp.problem().g(0) = kInf;
  EXPECT_EQ(qp.solve().status, QpStatus::kBadInput);
  fresh();
  qp.problem().C(1, 1) = -kInf;
  EXPECT_EQ(qp.solve().status, QpStatus::kBadInput);
  fresh();
  qp.problem().l_in(0) = 1.0;
  qp.problem().u_in(0) = 0.0;
  EXPECT_EQ(qp.solve().status, QpStatus::kBadInput);
  fresh();
  qp.problem().lb(2) = std::nan("");
  EXPECT_EQ(qp.solve().status, QpStatus::kBadInput);
  fresh();
  qp.problem().H(0, 0) = -1.0;  // not PSD
  EXPECT_EQ(qp.solve().status, QpStatus::kBadInput);
  EXPECT_STREQ(to_string(QpStatus::kBadInput), "bad_input");
}

TEST(DenseQp, IterationLimitIsReported) {
  std::mt19937 rng(41);
  const RandomQpOptions o{.n = 20, .n_in = 40, .g_scale = 10.0};
  DenseQp qp(o.n, 0, o.n_in);
  test::load(qp, test::random_qp(rng, o));
  ASSERT_EQ(qp.solve().status, QpStatus::kSolved);
  const int needed = qp.result().iterations;
  ASSERT_GT(needed, 2);
  qp.settings().max_iterations = needed / 2;
  qp.reset_warm_start();
  EXPECT_EQ(qp.solve().status, QpStatus::kIterationLimit);
}

TEST(DenseQp, SolveDoesNotAllocate) {
  std::mt19937 rng(51);
  const RandomQpOptions big{.n = 40, .n_eq = 8, .n_in = 60, .redundant_eq = 2};
  const RandomQpOptions small{.n = 12, .n_eq = 3, .n_in = 10};
  const QpData d1 = test::random_qp(rng, big);
  QpData d2 = test::random_qp(rng, small);
  QpData infeasible = d2;  // x_0 = 5 by an equality, but 1 <= x_0 <= 1 by the bounds
  infeasible.lb(0) = 1.0;
  infeasible.ub(0) = 1.0;
  infeasible.A_eq.row(0).setZero();
  infeasible.A_eq(0, 0) = 1.0;
  infeasible.b_eq(0) = 5.0;
  DenseQp qp(big.n, big.n_eq, big.n_in);
  test::load(qp, d1);  // warm-up outside the guard (first touch of every path)
  qp.solve();

  const strider::test::AllocationGuard guard;
  test::load(qp, d1);
  EXPECT_EQ(qp.solve().status, QpStatus::kSolved);  // warm-started
  qp.reset_warm_start();
  EXPECT_EQ(qp.solve().status, QpStatus::kSolved);  // cold
  test::load(qp, d2);                               // other dimensions
  EXPECT_EQ(qp.solve().status, QpStatus::kSolved);
  test::load(qp, infeasible);
  EXPECT_EQ(qp.solve().status, QpStatus::kInfeasible);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace strider::qp
