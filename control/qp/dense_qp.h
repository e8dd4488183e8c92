#pragma once
// Dense convex QP solver for the controller's problem sizes (tens to ~150 variables).
//
//   minimise    1/2 x' H x + g' x
//   subject to  A_eq x  = b_eq                 (n_eq rows)
//               l_in <= C x <= u_in            (n_in rows, two-sided; +-inf allowed)
//               lb   <= x   <= ub              (bounds; +-inf allowed)
//
// Method (docs/qp.md): equalities eliminated through a rank-revealing QR of A_eq' (dependent
// rows dropped, inconsistent ones reported as infeasible), then Goldfarb-Idnani on the reduced
// problem with a small Tikhonov term that proximal refinement removes again, so a merely PSD
// H is handled soundly. H is read as its symmetric part.
// Lifecycle (STYLE.md 8): construct with maximum dimensions (allocates), then per
// tick resize within the maxima, fill the problem in place, solve(). resize(),
// problem() and solve() never allocate and are real-time safe.
#include <Eigen/Dense>

#include <cstdint>

namespace strider::qp {

enum class QpStatus : std::uint8_t {
  kSolved = 0,
  kInfeasible,       ///< constraints cannot all hold (reported, never hidden)
  kIterationLimit,   ///< max_iterations reached (or no convergence, e.g. unbounded); x holds the last iterate
  kBadInput,         ///< NaN/Inf in the data, inconsistent bounds (l > u), H not PSD, or sizes beyond the maxima
};
const char* to_string(QpStatus s);

/// Settings with documented defaults.
struct QpSettings {
  int max_iterations = 200;          ///< active-set changes per solve (all refinement passes), >= 1
  double regularization = 1e-9;      ///< Tikhonov rho added to the reduced Hessian, relative to max|H_ii| (>= 0);
                                     ///< removed again by proximal refinement (docs/qp.md)
  int max_refinements = 8;           ///< proximal refinement passes after the first solve, >= 0
  double feasibility_tol = 1e-9;     ///< constraint violation accepted as satisfied (per unit row norm)
  double rank_tolerance = 1e-10;     ///< relative pivot below which an equality row counts as dependent
  bool warm_start = true;            ///< start from the previous solve's active set when n and n_in match
};

/// Where the problem data lives; views onto storage allocated for the maxima, sized by
/// resize(). Fill these in place (element-wise, blocks, or assign same-sized matrices).
struct QpProblem {
  using MatMap = Eigen::Map<Eigen::MatrixXd>;
  using VecMap = Eigen::Map<Eigen::VectorXd>;
  MatMap H{nullptr, 0, 0};     ///< n x n, symmetric PSD
  VecMap g{nullptr, 0};        ///< n
  MatMap A_eq{nullptr, 0, 0};  ///< n_eq x n
  VecMap b_eq{nullptr, 0};     ///< n_eq
  MatMap C{nullptr, 0, 0};     ///< n_in x n
  VecMap l_in{nullptr, 0};     ///< n_in (may be -inf)
  VecMap u_in{nullptr, 0};     ///< n_in (may be +inf)
  VecMap lb{nullptr, 0};       ///< n (may be -inf)
  VecMap ub{nullptr, 0};       ///< n (may be +inf)
};

struct QpResult {
  QpStatus status = QpStatus::kBadInput;
  int iterations = 0;             ///< active-set changes (a warm-start set taken as is costs none)
  double primal_residual = 0.0;   ///< max constraint violation at x
  double dual_residual = 0.0;     ///< ||H x + g + A_eq' y + C' z + w||_inf (stationarity)
  double solve_time_us = 0.0;
  int eq_rank = 0;                ///< numerical rank of A_eq (n_eq - rank rows were dependent)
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

  // Results are views of the current size onto preallocated storage (valid until the next
  // resize/solve); a VectorXd of changing size could not be resized without allocating.
  using ConstVecMap = Eigen::Map<const Eigen::VectorXd>;
  ConstVecMap x() const;          ///< primal solution (n)
  ConstVecMap y_eq() const;       ///< equality multipliers (n_eq), sign as in dual_residual
  ConstVecMap z_in() const;       ///< inequality multipliers (n_in), >0 at upper, <0 at lower
  ConstVecMap z_bound() const;    ///< bound multipliers (n), >0 at upper, <0 at lower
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
