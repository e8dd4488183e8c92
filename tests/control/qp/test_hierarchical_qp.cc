// HierarchicalQp against independent truth: the paper's algorithm after eq. 31 run with
// DenseQp and explicitly accumulated equalities, closed-form small hierarchies, and the
// strict-priority property under random lower-level data.
#include "control/qp/hierarchical_qp.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <span>
#include <vector>

#include "tests/control/qp/qp_test_util.h"
#include "tests/support/alloc_counter.h"

namespace strider::qp {
namespace {

using test::kInf;

struct Hierarchy {
  std::vector<Eigen::MatrixXd> A;
  std::vector<Eigen::VectorXd> b;
  Eigen::MatrixXd C;
  Eigen::VectorXd l, u, lb, ub;
};

// Random hierarchy whose shared inequalities hold at a random point (so every level is feasible).
Hierarchy random_hierarchy(std::mt19937& rng, int n, const std::vector<int>& rows, int n_in, bool bounds) {
  Hierarchy h;
  const Eigen::VectorXd x_f = test::random_matrix(rng, n, 1);
  for (int m : rows) {
    h.A.push_back(test::random_matrix(rng, m, n));
    h.b.push_back(3.0 * test::random_matrix(rng, m, 1));  // targets mostly out of reach: constraints bind
  }
  h.C = test::random_matrix(rng, n_in, n);
  const Eigen::VectorXd cx = h.C * x_f;
  h.l = cx - 0.3 * Eigen::VectorXd::Ones(n_in);
  h.u = cx + 0.3 * Eigen::VectorXd::Ones(n_in);
  h.lb = Eigen::VectorXd::Constant(n, -kInf);
  h.ub = Eigen::VectorXd::Constant(n, kInf);
  if (bounds) {
    h.lb = x_f - Eigen::VectorXd::Constant(n, 0.5);
    h.ub = x_f + Eigen::VectorXd::Constant(n, 0.5);
  }
  return h;
}

// Copy h into the solver. Allocation-free: only fixed arrays and copies into the solver's views.
void load(HierarchicalQp& hqp, const Hierarchy& h) {
  std::array<int, 8> rows{};
  const std::size_t L = h.A.size();
  for (std::size_t i = 0; i < L; ++i) rows[i] = static_cast<int>(h.A[i].rows());
  ASSERT_TRUE(hqp.resize(static_cast<int>(h.A[0].cols()), static_cast<int>(h.C.rows()),
                         std::span<const int>(rows.data(), L)));
  for (std::size_t i = 0; i < L; ++i) {
    hqp.level(static_cast<int>(i)).A = h.A[i];
    hqp.level(static_cast<int>(i)).b = h.b[i];
  }
  auto& c = hqp.constraints();
  c.C = h.C;
  c.l_in = h.l;
  c.u_in = h.u;
  c.lb = h.lb;
  c.ub = h.ub;
}

// The paper's algorithm literally: level i solves quadprog(A_i'A_i, -A_i'b_i, C, D, A_eq, b_eq)
// and appends A_eq = [A_eq; A_i], b_eq = [b_eq; A_i x]. Returns the per-level residual norms.
std::vector<double> sequential_reference(const Hierarchy& h) {
  const int n = static_cast<int>(h.A[0].cols());
  int total = 0;
  for (const auto& A : h.A) total += static_cast<int>(A.rows());
  Eigen::MatrixXd A_eq(0, n);
  Eigen::VectorXd b_eq(0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  DenseQp qp(n, total, static_cast<int>(h.C.rows()));
  for (std::size_t i = 0; i < h.A.size(); ++i) {
    test::QpData d;
    d.H = h.A[i].transpose() * h.A[i];
    d.g = -h.A[i].transpose() * h.b[i];
    d.A_eq = A_eq;
    d.b_eq = b_eq;
    d.C = h.C;
    d.l = h.l;
    d.u = h.u;
    d.lb = h.lb;
    d.ub = h.ub;
    test::load(qp, d);
    qp.reset_warm_start();
    EXPECT_EQ(qp.solve().status, QpStatus::kSolved) << "reference level " << i;
    x = qp.x();
    Eigen::MatrixXd A_next(A_eq.rows() + h.A[i].rows(), n);
    A_next << A_eq, h.A[i];
    Eigen::VectorXd b_next(b_eq.size() + h.A[i].rows());
    b_next << b_eq, h.A[i] * x;
    A_eq = A_next;
    b_eq = b_next;
  }
  std::vector<double> res;
  for (std::size_t i = 0; i < h.A.size(); ++i) res.push_back((h.A[i] * x - h.b[i]).norm());
  return res;
}

const std::vector<int> kThocRows = {6, 8, 6, 4, 8, 8};  // THOC shape: eq. 21, 23, 25, 27, 29, 30

TEST(HierarchicalQp, MatchesSequentialDenseQpWithAccumulatedEqualities) {
  std::mt19937 rng(101);
  HierarchicalQp hqp(22, 6, 14, 40);
  for (int t = 0; t < 30; ++t) {
    const bool bounds = t % 2 == 0;
    // Fewer rows than kThocRows on some trials so that later levels still have freedom.
    const std::vector<int> rows = t % 3 == 0 ? kThocRows : std::vector<int>{3, 4, 2, 5, 3, 6};
    const Hierarchy h = random_hierarchy(rng, 22, rows, 20 + t % 20, bounds);
    load(hqp, h);
    const HqpResult& r = hqp.solve();
    ASSERT_EQ(r.status, QpStatus::kSolved) << "trial " << t;
    const std::vector<double> ref = sequential_reference(h);
    for (std::size_t i = 0; i < ref.size(); ++i) {
      // The optimal value of each level is unique (A_j x_j* is unique because the level
      // cost is strictly convex in A_j x), so both methods must agree to solver accuracy;
      // 1e-7 covers the 1e-9 feasibility tolerance amplified through six levels.
      EXPECT_NEAR(r.residual_norm(static_cast<int>(i)), ref[i], 1e-7 * (1.0 + ref[i])) << "trial " << t << " level " << i;
    }
    // The shared inequalities hold at the answer.
    const Eigen::VectorXd x = hqp.x();
    const Eigen::VectorXd cx = h.C * x;
    EXPECT_LT((cx - h.u).maxCoeff(), 1e-8);
    EXPECT_LT((h.l - cx).maxCoeff(), 1e-8);
    if (bounds) {
      EXPECT_LT((x - h.ub).maxCoeff(), 1e-8);
      EXPECT_LT((h.lb - x).maxCoeff(), 1e-8);
    }
  }
}

TEST(HierarchicalQp, LowerLevelsNeverChangeHigherResiduals) {
  std::mt19937 rng(202);
  HierarchicalQp hqp(22, 6, 14, 40);
  for (int t = 0; t < 20; ++t) {
    Hierarchy h = random_hierarchy(rng, 22, {4, 6, 5, 4, 8, 8}, 30, true);
    load(hqp, h);
    ASSERT_EQ(hqp.solve().status, QpStatus::kSolved);
    const Eigen::VectorXd before = hqp.result().residual_norm;
    // Replace the data of levels 3..5 by unrelated random tasks.
    for (int i = 3; i < 6; ++i) {
      h.A[i] = test::random_matrix(rng, static_cast<int>(h.A[i].rows()), 22);
      h.b[i] = 10.0 * test::random_matrix(rng, static_cast<int>(h.b[i].size()), 1);
    }
    load(hqp, h);
    ASSERT_EQ(hqp.solve().status, QpStatus::kSolved);
    for (int i = 0; i < 3; ++i) {
      // Levels 0..2 do not see levels 3..5 at all: identical up to the level solver's accuracy.
      EXPECT_NEAR(hqp.result().residual_norm(i), before(i), 1e-8 * (1.0 + before(i))) << "trial " << t << " level " << i;
    }
  }
}

TEST(HierarchicalQp, ConflictingLowerTaskYieldsToHigher) {
  // Level 0: x0 + x1 = 1. Level 1: x0 = 2 (compatible: x = (2, -1)). Level 2: x1 = 5
  // conflicts and no freedom is left: x stays (2, -1), residuals 0, 0, 6.
  HierarchicalQp hqp(2, 3, 1, 0);
  const int rows[] = {1, 1, 1};
  ASSERT_TRUE(hqp.resize(2, 0, rows));
  hqp.level(0).A << 1, 1;
  hqp.level(0).b << 1;
  hqp.level(1).A << 1, 0;
  hqp.level(1).b << 2;
  hqp.level(2).A << 0, 1;
  hqp.level(2).b << 5;
  const HqpResult& r = hqp.solve();
  ASSERT_EQ(r.status, QpStatus::kSolved);
  // Closed form; only rounding in 2x2 factorisations remains.
  EXPECT_LT((Eigen::Vector2d(hqp.x()) - Eigen::Vector2d(2, -1)).norm(), 1e-9);
  EXPECT_NEAR(r.residual_norm(0), 0.0, 1e-9);
  EXPECT_NEAR(r.residual_norm(1), 0.0, 1e-9);
  EXPECT_NEAR(r.residual_norm(2), 6.0, 1e-9);
  EXPECT_EQ(r.null_dim(0), 1);
  EXPECT_EQ(r.null_dim(1), 0);
}

TEST(HierarchicalQp, InequalitiesLimitEveryLevel) {
  // x <= 1 componentwise, x0 - x1 >= -0.5. Level 0: x0 = 2 -> x0 = 1 (bound active), residual 1.
  // Level 1: x0 + x1 = 4 with x0 fixed at 1 -> x1 = min(1, ...) = 1, residual 2.
  HierarchicalQp hqp(2, 2, 1, 1);
  const int rows[] = {1, 1};
  ASSERT_TRUE(hqp.resize(2, 1, rows));
  hqp.level(0).A << 1, 0;
  hqp.level(0).b << 2;
  hqp.level(1).A << 1, 1;
  hqp.level(1).b << 4;
  hqp.constraints().C << 1, -1;
  hqp.constraints().l_in << -0.5;
  hqp.constraints().ub << 1, 1;
  const HqpResult& r = hqp.solve();
  ASSERT_EQ(r.status, QpStatus::kSolved);
  EXPECT_LT((Eigen::Vector2d(hqp.x()) - Eigen::Vector2d(1, 1)).norm(), 1e-9);
  EXPECT_NEAR(r.residual_norm(0), 1.0, 1e-9);
  EXPECT_NEAR(r.residual_norm(1), 2.0, 1e-9);
  // Level 0 is fixed by its value A_0 x = 1, not by the active bound: level 1 could still move
  // x1, but the bound x1 <= 1 stops it.
  EXPECT_EQ(r.null_dim(0), 1);
}

TEST(HierarchicalQp, InfeasibleConstraintsAndBadInputAreReported) {
  HierarchicalQp hqp(3, 2, 2, 2);
  const int rows[] = {2, 1};
  ASSERT_TRUE(hqp.resize(3, 2, rows));
  hqp.level(0).A.setIdentity();
  hqp.constraints().C << 1, 1, 0,  //
      1, 1, 0;
  hqp.constraints().l_in << 1, -kInf;
  hqp.constraints().u_in << kInf, 0;  // x0 + x1 >= 1 and <= 0
  EXPECT_EQ(hqp.solve().status, QpStatus::kInfeasible);
  EXPECT_EQ(hqp.result().failed_level, 0);

  ASSERT_TRUE(hqp.resize(3, 2, rows));
  hqp.level(1).b(0) = std::nan("");
  EXPECT_EQ(hqp.solve().status, QpStatus::kBadInput);

  const int too_many_rows[] = {3};
  EXPECT_FALSE(hqp.resize(3, 0, too_many_rows));
  const int too_many_levels[] = {1, 1, 1};
  EXPECT_FALSE(hqp.resize(3, 0, too_many_levels));
  EXPECT_FALSE(hqp.resize(4, 0, rows));
}

TEST(HierarchicalQp, SolveDoesNotAllocate) {
  std::mt19937 rng(303);
  HierarchicalQp hqp(22, 6, 14, 40);
  const Hierarchy h1 = random_hierarchy(rng, 22, kThocRows, 30, true);
  const Hierarchy h2 = random_hierarchy(rng, 22, {3, 4, 2, 5, 3, 6}, 16, false);
  load(hqp, h1);
  hqp.solve();
  const strider::test::AllocationGuard guard;
  for (int rep = 0; rep < 3; ++rep) {
    load(hqp, rep % 2 ? h2 : h1);  // vectors above exist already; only copies into maps
    EXPECT_EQ(hqp.solve().status, QpStatus::kSolved);
  }
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace strider::qp
