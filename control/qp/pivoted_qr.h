#pragma once
// Householder QR with column pivoting, M P = Q R, on preallocated storage: the
// rank-revealing factorisation behind equality elimination (DenseQp) and the
// task null spaces (HierarchicalQp). Sizes up to the constructor's maxima;
// compute() and the accessors never allocate and are real-time safe.
#include <Eigen/Dense>

namespace strider::qp {

class PivotedQr {
 public:
  /// Allocates for matrices up to max_rows x max_cols (max_rows >= max_cols not required).
  PivotedQr(int max_rows, int max_cols);

  /// Factor the rows x cols matrix M (rows <= max_rows, cols <= max_cols). Columns whose
  /// remaining norm falls below rank_tol * (largest column norm) are counted as dependent.
  /// Returns the numerical rank. Real-time safe.
  int compute(const Eigen::Ref<const Eigen::MatrixXd>& M, double rank_tol);

  /// Writable rows x cols block to fill in place, then factor_input(): avoids a copy
  /// (and the temporary an expression like A.transpose() would need). Real-time safe.
  Eigen::Block<Eigen::MatrixXd> input(int rows, int cols);
  /// Factor what was written into input(); same semantics as compute(). Real-time safe.
  int factor_input(double rank_tol);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int rank() const { return rank_; }

  /// Columns first_col..rows-1 of Q = H_0 H_1 ... H_{k-1}, written into the same columns of
  /// Q_out (at least rows x rows); other columns untouched. Real-time safe.
  void form_q(Eigen::Ref<Eigen::MatrixXd> Q_out, int first_col = 0) const;

  /// out = Q' v (rows). In place allowed (out may alias v). Real-time safe.
  void apply_qt(Eigen::Ref<Eigen::VectorXd> v) const;
  /// out = Q v (rows), in place. Real-time safe.
  void apply_q(Eigen::Ref<Eigen::VectorXd> v) const;

  /// R(i, j) of the factor (upper triangular, rows x cols; column j is pivoted column perm(j)).
  double r(int i, int j) const { return qr_(i, j); }
  /// Original column index of pivoted column j.
  int perm(int j) const { return perm_(j); }

  /// Solve R11' w = c for w (rank), where R11 is the leading rank x rank block. In place on c.
  void solve_r11_transpose(Eigen::Ref<Eigen::VectorXd> c) const;
  /// Solve R11 w = c for w (rank). In place on c.
  void solve_r11(Eigen::Ref<Eigen::VectorXd> c) const;

 private:
  Eigen::MatrixXd qr_;       // max_rows x max_cols: R above the diagonal, reflectors below
  Eigen::VectorXd tau_;      // max_cols reflector coefficients
  Eigen::VectorXd colnorm_;      // max_cols downdated squared column norms
  Eigen::VectorXd colnorm_ref_;  // max_cols squared norms at their last exact computation
  Eigen::VectorXi perm_;     // max_cols
  int rows_ = 0;
  int cols_ = 0;
  int rank_ = 0;
  int reflectors_ = 0;
};

}  // namespace strider::qp
