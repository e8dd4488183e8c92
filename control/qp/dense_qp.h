#pragma once
// Dense convex QP solver for the controller's problem sizes (tens to ~150 variables).
//
//   minimise    1/2 x' H x + g' x
//   subject to  A_eq x  = b_eq                 (n_eq rows)
//               l_in <= C x <= u_in            (n_in rows, two-sided; +-inf allowed)
//               lb   <= x   <= ub              (bounds; +-inf allowed)
//
// H may be only positive semi-definite (see docs/qp.md for how this is handled).
// Lifecycle (STYLE.md 8): construct with maximum dimensions (allocates), then per
// tick resize within the maxima, fill the problem in place, solve(). resize(),
// problem() and solve() never allocate and are real-time safe.
#include <Eigen/Dense>

#include <cstdint>

namespace strider::qp {

enum class QpStatus : std::uint8_t {
  kSolved = 0,
  kInfeasible,       ///< constraints cannot all hold (reported, never hidden)
  kIterationLimit,   ///< max_iterations reached; x holds the last iterate
  kBadInput,         ///< NaN/Inf in the data, inconsistent bounds (l > u) or sizes beyond the maxima
};
const char* to_string(QpStatus s);

/// Settings with documented defaults.
struct QpSettings {
  int max_iterations = 200;          ///< active-set changes per solve, >= 1
  double regularization = 1e-9;      ///< added to H's diagonal when H is only PSD (relative to max|H_ii|), >= 0
  double feasibility_tol = 1e-9;     ///< constraint violation accepted as satisfied
  bool warm_start = true;            ///< start from the previous solve's active set when dimensions match
};

/// Where the problem data lives; sized by resize(). Fill these in place.
struct QpProblem {
  Eigen::MatrixXd H;      ///< n x n, symmetric PSD
  Eigen::VectorXd g;      ///< n
  Eigen::MatrixXd A_eq;   ///< n_eq x n
  Eigen::VectorXd b_eq;   ///< n_eq
  Eigen::MatrixXd C;      ///< n_in x n
  Eigen::VectorXd l_in;   ///< n_in (may be -inf)
  Eigen::VectorXd u_in;   ///< n_in (may be +inf)
  Eigen::VectorXd lb;     ///< n (may be -inf)
  Eigen::VectorXd ub;     ///< n (may be +inf)
};

struct QpResult {
  QpStatus status = QpStatus::kBadInput;
  int iterations = 0;
  double primal_residual = 0.0;   ///< max constraint violation at x
  double dual_residual = 0.0;     ///< ||H x + g - A_eq' y - C' z - w||_inf (stationarity)
  double solve_time_us = 0.0;
};

class DenseQp {
 public:
  /// Allocates every workspace for up to the given sizes. Throws std::invalid_argument on negative sizes.
  DenseQp(int max_n, int max_eq, int max_in, QpSettings settings = {});

  /// Set the current dimensions (<= maxima) and reset data to H=0, g=0, no constraints active
  /// (bounds +-inf, l_in=-inf, u_in=+inf). Real-time safe. Returns false if beyond the maxima.
  bool resize(int n, int n_eq, int n_in);

  QpProblem& problem();
  const QpProblem& problem() const;

  /// Solve the current problem. Real-time safe (no allocation).
  const QpResult& solve();

  const Eigen::VectorXd& x() const;          ///< primal solution (n)
  const Eigen::VectorXd& y_eq() const;       ///< equality multipliers (n_eq)
  const Eigen::VectorXd& z_in() const;       ///< inequality multipliers (n_in), >0 at upper, <0 at lower
  const Eigen::VectorXd& z_bound() const;    ///< bound multipliers (n)
  const QpResult& result() const;
  const QpSettings& settings() const;
  QpSettings& settings();

  /// Forget the previous active set (next solve starts cold).
  void reset_warm_start();

  // Implementation detail; defined in dense_qp.cc.
  struct Workspace;
  ~DenseQp();
  DenseQp(DenseQp&&) noexcept;
  DenseQp& operator=(DenseQp&&) noexcept;

 private:
  Workspace* ws_;
};

}  // namespace strider::qp
