#pragma once
// Lexicographic least-squares task hierarchy (paper eq. 31 and the algorithm after it):
// for levels i = 1..L in order,
//   x_i* = argmin ||A_i x - b_i||^2                          (31a)
//          s.t.  A_j x = A_j x_j*  for all j < i              (31b, priority)
//                l_in <= C x <= u_in,  lb <= x <= ub          (31c-d, shared by all levels)
// Solved in a shrinking null space (docs/qp.md): x = x_{i-1}* + Z_{i-1} w, so (31b) holds by
// construction and each level is a DenseQp in w of dimension dim null(A_1..A_{i-1}).
// Lifecycle as DenseQp: construct with maxima (allocates), resize, fill level() and
// constraints() in place, solve(). resize/solve are real-time safe (no allocation).
#include <Eigen/Dense>

#include <span>
#include <vector>

#include "control/qp/dense_qp.h"
#include "control/qp/pivoted_qr.h"

namespace strider::qp {

struct HqpSettings {
  QpSettings level;              ///< settings of the per-level DenseQp (warm start per level)
  double rank_tolerance = 1e-9;  ///< relative pivot below which a task direction counts as already fixed
};

/// One priority level: minimise ||A x - b||^2. Views onto preallocated storage.
struct HqpLevel {
  Eigen::Map<Eigen::MatrixXd> A{nullptr, 0, 0};  ///< m_i x n
  Eigen::Map<Eigen::VectorXd> b{nullptr, 0};     ///< m_i
};

/// Inequalities shared by every level (eq. 31c-d). Views onto preallocated storage.
struct HqpConstraints {
  Eigen::Map<Eigen::MatrixXd> C{nullptr, 0, 0};  ///< n_in x n
  Eigen::Map<Eigen::VectorXd> l_in{nullptr, 0};  ///< n_in (may be -inf)
  Eigen::Map<Eigen::VectorXd> u_in{nullptr, 0};  ///< n_in (may be +inf)
  Eigen::Map<Eigen::VectorXd> lb{nullptr, 0};    ///< n (may be -inf)
  Eigen::Map<Eigen::VectorXd> ub{nullptr, 0};    ///< n (may be +inf)
};

struct HqpResult {
  QpStatus status = QpStatus::kBadInput;  ///< kSolved, or the status of the first level that failed
  int failed_level = -1;                  ///< index of that level, -1 if none
  int levels_solved = 0;                  ///< x satisfies levels [0, levels_solved) as a hierarchy
  int iterations = 0;                     ///< active-set changes summed over levels
  double solve_time_us = 0.0;
  Eigen::VectorXd residual_norm;          ///< ||A_i x - b_i||_2 per level (max_levels storage, first L valid)
  Eigen::VectorXi null_dim;               ///< dim null(A_1..A_i) after level i
};

class HierarchicalQp {
 public:
  /// Allocates for up to max_n variables, max_levels levels of max_rows rows, max_in shared
  /// inequality rows. Throws std::invalid_argument on non-positive/negative sizes.
  HierarchicalQp(int max_n, int max_levels, int max_rows, int max_in, HqpSettings settings = {});

  /// Set n, n_in and the row count of each level (rows.size() levels). Resets data to zero
  /// tasks and unconstrained limits. Returns false beyond the maxima. Real-time safe.
  bool resize(int n, int n_in, std::span<const int> rows);

  HqpLevel& level(int i);
  HqpConstraints& constraints();
  int num_levels() const { return levels_; }

  /// Solve the hierarchy. Real-time safe. If a level fails, x keeps the solution of the
  /// levels above it (feasible, priorities intact) and the status says which level failed.
  const HqpResult& solve();

  DenseQp::ConstVecMap x() const { return DenseQp::ConstVecMap(x_.data(), n_); }  ///< solution (n)
  const HqpResult& result() const { return result_; }
  /// Forget every level's previous active set (next solve starts cold). Real-time safe.
  void reset_warm_start();
  HqpSettings& settings() { return settings_; }  ///< edits apply from the next solve()

 private:
  HqpSettings settings_;
  int max_n_, max_levels_, max_rows_, max_in_;
  int n_ = 0, n_in_ = 0, levels_ = 0;
  Eigen::VectorXd A_buf_, b_buf_, C_buf_, l_buf_, u_buf_, lb_buf_, ub_buf_;
  Eigen::VectorXi rows_;
  std::vector<HqpLevel> level_;  // max_levels views, sized in the constructor
  HqpConstraints constraints_;
  std::vector<DenseQp> qp_;      // one level problem in w per level (own warm start)
  PivotedQr qr_;                 // QR of (A_i Z)' for the next null space
  Eigen::MatrixXd Z_, Z_next_, AZ_, Q_;
  Eigen::VectorXd x_, r_, cx_;
  Eigen::VectorXi bound_var_;    // variables with a finite bound (rows of Z below level 1)
  HqpResult result_;
};

}  // namespace strider::qp
