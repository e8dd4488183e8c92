#include "control/qp/pivoted_qr.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace strider::qp {

PivotedQr::PivotedQr(int max_rows, int max_cols) {
  if (max_rows < 0 || max_cols < 0) throw std::invalid_argument("PivotedQr: negative maximum size");
  qr_.setZero(max_rows, max_cols);
  tau_.setZero(max_cols);
  colnorm_.setZero(max_cols);
  colnorm_ref_.setZero(max_cols);
  perm_.setZero(max_cols);
}

Eigen::Block<Eigen::MatrixXd> PivotedQr::input(int rows, int cols) {
  rows_ = rows;
  cols_ = cols;
  return qr_.topLeftCorner(rows, cols);
}

int PivotedQr::compute(const Eigen::Ref<const Eigen::MatrixXd>& M, double rank_tol) {
  input(static_cast<int>(M.rows()), static_cast<int>(M.cols())) = M;
  return factor_input(rank_tol);
}

int PivotedQr::factor_input(double rank_tol) {
  const int m = rows_;
  const int n = cols_;
  for (int j = 0; j < n; ++j) perm_(j) = j;
  const int kmax = std::min(m, n);
  double first_norm = -1.0;
  rank_ = 0;
  reflectors_ = 0;
  // Squared column norms, downdated after each reflector and recomputed when cancellation
  // has eaten more than 99 % of the value they were last computed from.
  for (int j = 0; j < n; ++j) {
    colnorm_(j) = qr_.col(j).head(m).squaredNorm();
    colnorm_ref_(j) = colnorm_(j);
  }
  for (int k = 0; k < kmax; ++k) {
    // Pivot: the remaining column of largest norm.
    int best = k;
    double best_sq = -1.0;
    for (int j = k; j < n; ++j) {
      if (colnorm_(j) <= 1e-2 * colnorm_ref_(j)) {
        colnorm_(j) = qr_.col(j).segment(k, m - k).squaredNorm();
        colnorm_ref_(j) = colnorm_(j);
      }
      if (colnorm_(j) > best_sq) {
        best_sq = colnorm_(j);
        best = j;
      }
    }
    // Exact norm of the chosen column (the downdated value only ranks the candidates).
    if (best != k) {
      qr_.col(k).head(m).swap(qr_.col(best).head(m));
      std::swap(perm_(k), perm_(best));
      std::swap(colnorm_(k), colnorm_(best));
      std::swap(colnorm_ref_(k), colnorm_ref_(best));
    }
    const double best_norm = qr_.col(k).segment(k, m - k).norm();
    if (first_norm < 0.0) first_norm = best_norm;
    if (best_norm <= rank_tol * first_norm || best_norm == 0.0) break;
    // Householder reflector H = I - tau v v' with v(0) = 1 mapping column k to beta e_1.
    const double x0 = qr_(k, k);
    const double beta = (x0 >= 0.0) ? -best_norm : best_norm;
    const double tau = (beta - x0) / beta;
    const double scale = 1.0 / (x0 - beta);
    qr_.col(k).segment(k + 1, m - k - 1) *= scale;
    qr_(k, k) = beta;
    tau_(k) = tau;
    // Apply to the trailing columns.
    for (int j = k + 1; j < n; ++j) {
      const double w = qr_(k, j) + qr_.col(k).segment(k + 1, m - k - 1).dot(qr_.col(j).segment(k + 1, m - k - 1));
      qr_(k, j) -= tau * w;
      qr_.col(j).segment(k + 1, m - k - 1) -= (tau * w) * qr_.col(k).segment(k + 1, m - k - 1);
      colnorm_(j) = std::max(colnorm_(j) - qr_(k, j) * qr_(k, j), 0.0);
    }
    ++rank_;
    ++reflectors_;
  }
  return rank_;
}

namespace {
// v <- H_k v for the reflector stored in column k below the diagonal.
inline void apply_reflector(const Eigen::MatrixXd& qr, const Eigen::VectorXd& tau, int k, int m,
                            Eigen::Ref<Eigen::VectorXd> v) {
  const double w = v(k) + qr.col(k).segment(k + 1, m - k - 1).dot(v.segment(k + 1, m - k - 1));
  v(k) -= tau(k) * w;
  v.segment(k + 1, m - k - 1) -= (tau(k) * w) * qr.col(k).segment(k + 1, m - k - 1);
}
}  // namespace

void PivotedQr::form_q(Eigen::Ref<Eigen::MatrixXd> Q_out, int first_col) const {
  const int m = rows_;
  auto Q = Q_out.topLeftCorner(m, m);
  // Q = H_0 ... H_{k-1} I: apply reflectors right to left to each wanted column.
  for (int j = first_col; j < m; ++j) {
    Q.col(j).setZero();
    Q(j, j) = 1.0;
    for (int k = reflectors_ - 1; k >= 0; --k) {
      if (k > j) continue;  // H_k (support k..m-1) leaves e_j unchanged for j < k
      apply_reflector(qr_, tau_, k, m, Q.col(j));
    }
  }
}

void PivotedQr::apply_qt(Eigen::Ref<Eigen::VectorXd> v) const {
  for (int k = 0; k < reflectors_; ++k) apply_reflector(qr_, tau_, k, rows_, v);
}

void PivotedQr::apply_q(Eigen::Ref<Eigen::VectorXd> v) const {
  for (int k = reflectors_ - 1; k >= 0; --k) apply_reflector(qr_, tau_, k, rows_, v);
}

void PivotedQr::solve_r11_transpose(Eigen::Ref<Eigen::VectorXd> c) const {
  // R11' is lower triangular: forward substitution.
  for (int i = 0; i < rank_; ++i) {
    double s = c(i);
    for (int j = 0; j < i; ++j) s -= qr_(j, i) * c(j);
    c(i) = s / qr_(i, i);
  }
}

void PivotedQr::solve_r11(Eigen::Ref<Eigen::VectorXd> c) const {
  for (int i = rank_ - 1; i >= 0; --i) {
    double s = c(i);
    for (int j = i + 1; j < rank_; ++j) s -= qr_(i, j) * c(j);
    c(i) = s / qr_(i, i);
  }
}

}  // namespace strider::qp
