#include "control/qp/dual_active_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace strider::qp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A new normal whose component outside the active span is below this fraction of its
// length is treated as linearly dependent on the active rows (z = 0 in Goldfarb-Idnani).
constexpr double kDependentRatio = 1e-10;
}  // namespace

DualActiveSet::DualActiveSet(int max_n, int max_m) {
  if (max_n < 0 || max_m < 0) throw std::invalid_argument("DualActiveSet: negative maximum size");
  N_.setZero(max_m, max_n);
  J_.setZero(max_n, max_n);
  R_.setZero(max_n, max_n);
  L_.setZero(max_n, max_n);
  lo_.setZero(max_m);
  hi_.setZero(max_m);
  row_norm_.setZero(max_m);
  w_.setZero(max_n);
  u_.setZero(max_n + 1);
  d_.setZero(max_n);
  z_.setZero(max_n);
  r_.setZero(max_n);
  np_.setZero(max_n);
  tmp_.setZero(max_n);
  active_.setZero(max_n + 1);
  side_.setZero(max_n + 1);
  state_.setZero(max_m);
}

Eigen::Block<Eigen::MatrixXd> DualActiveSet::resize(int n, int m) {
  n_ = n;
  m_ = m;
  q_ = 0;
  state_.head(m_).setZero();
  lo_.head(m_).setConstant(-kInf);
  hi_.head(m_).setConstant(kInf);
  return N_.topLeftCorner(m_, n_);
}

bool DualActiveSet::factor(const Eigen::Ref<const Eigen::MatrixXd>& G) {
  const int n = n_;
  // Cholesky G = L L' (lower), column by column.
  for (int j = 0; j < n; ++j) {
    double djj = G(j, j);
    for (int k = 0; k < j; ++k) djj -= L_(j, k) * L_(j, k);
    if (!(djj > 0.0)) return false;
    const double ljj = std::sqrt(djj);
    L_(j, j) = ljj;
    for (int i = j + 1; i < n; ++i) {
      double s = G(i, j);
      for (int k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
      L_(i, j) = s / ljj;
    }
  }
  // J = L^-T (upper triangular): row j of J' = L^-1 solves L x = e_j by forward substitution.
  J_.topLeftCorner(n, n).setZero();
  for (int j = 0; j < n; ++j) {
    // x_i = 0 for i < j.
    for (int i = j; i < n; ++i) {
      double s = (i == j) ? 1.0 : 0.0;
      for (int k = j; k < i; ++k) s -= L_(i, k) * J_(j, k);
      J_(j, i) = s / L_(i, i);  // J(j, i) = (L^-1)(i, j)
    }
  }
  clear_active();
  return true;
}

void DualActiveSet::clear_active() {
  q_ = 0;
  state_.head(m_).setZero();
}

void DualActiveSet::normal(int i, int side, Eigen::Ref<Eigen::VectorXd> out) const {
  out = static_cast<double>(side) * N_.row(i).head(n_).transpose();
}

void DualActiveSet::step_directions() {
  const int n = n_;
  const int q = q_;
  // z = J2 d2 (primal step direction in the null space of the active rows).
  z_.head(n).noalias() = J_.block(0, q, n, n - q) * d_.segment(q, n - q);
  // r = R^-1 d1 (change of the active multipliers), back substitution.
  for (int i = q - 1; i >= 0; --i) {
    double s = d_(i);
    for (int j = i + 1; j < q; ++j) s -= R_(i, j) * r_(j);
    r_(i) = s / R_(i, i);
  }
}

void DualActiveSet::add_column() {
  const int n = n_;
  // Givens rotations zero d(q+1..n-1) into d(q); the same rotations act on J's columns.
  for (int j = n - 1; j > q_; --j) {
    const double a = d_(j - 1);
    const double b = d_(j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    d_(j - 1) = h;
    d_(j) = 0.0;
    for (int r = 0; r < n; ++r) {
      const double x = J_(r, j - 1);
      const double y = J_(r, j);
      J_(r, j - 1) = c * x + s * y;
      J_(r, j) = -s * x + c * y;
    }
  }
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  ++q_;
}

void DualActiveSet::drop(int k) {
  const int n = n_;
  state_(active_(k)) = 0;
  // Remove column k of R and the k-th active entry.
  for (int j = k; j < q_ - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_(j) = active_(j + 1);
    side_(j) = side_(j + 1);
    u_(j) = u_(j + 1);
  }
  --q_;
  // R is now upper Hessenberg from column k: rotate rows (j, j+1) to restore the triangle,
  // applying the same rotation to J's columns j, j+1 (R = J1' N_A must stay consistent).
  for (int j = k; j < q_; ++j) {
    const double a = R_(j, j);
    const double b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    for (int col = j; col < q_; ++col) {
      const double x = R_(j, col);
      const double y = R_(j + 1, col);
      R_(j, col) = c * x + s * y;
      R_(j + 1, col) = -s * x + c * y;
    }
    R_(j + 1, j) = 0.0;
    for (int r = 0; r < n; ++r) {
      const double x = J_(r, j);
      const double y = J_(r, j + 1);
      J_(r, j) = c * x + s * y;
      J_(r, j + 1) = -s * x + c * y;
    }
  }
}

bool DualActiveSet::push_active(int i, int side) {
  if (q_ >= n_ || state_(i) != 0 || !std::isfinite(limit(i, side))) return false;
  normal(i, side, np_.head(n_));
  d_.head(n_).noalias() = J_.topLeftCorner(n_, n_).transpose() * np_.head(n_);
  const double outside = d_.segment(q_, n_ - q_).norm();
  if (!(outside > kDependentRatio * d_.head(n_).norm())) return false;
  active_(q_) = i;
  side_(q_) = side;
  u_(q_) = 0.0;
  state_(i) = side;
  add_column();
  return true;
}

void DualActiveSet::primal_dual_from_active(const Eigen::Ref<const Eigen::VectorXd>& a) {
  // With J' G J = I and J' N_A = [R; 0]: the minimiser on the active rows is
  //   w = J1 R^-T b_A - J2 J2' a,   multipliers u = R^-1 (R^-T b_A + J1' a).
  const int n = n_;
  const int q = q_;
  auto alpha = tmp_.head(q);
  for (int i = 0; i < q; ++i) {  // alpha = R^-T b_A (forward substitution)
    double s = limit(active_(i), side_(i));
    for (int j = 0; j < i; ++j) s -= R_(j, i) * alpha(j);
    alpha(i) = s / R_(i, i);
  }
  d_.head(n).noalias() = J_.topLeftCorner(n, n).transpose() * a;  // J' a
  w_.head(n).noalias() = J_.block(0, 0, n, q) * alpha;
  w_.head(n).noalias() -= J_.block(0, q, n, n - q) * d_.segment(q, n - q);
  for (int i = q - 1; i >= 0; --i) {  // u = R^-1 (alpha + J1' a)
    double s = alpha(i) + d_(i);
    for (int j = i + 1; j < q; ++j) s -= R_(i, j) * u_(j);
    u_(i) = s / R_(i, i);
  }
}

DualActiveSet::Outcome DualActiveSet::solve(const Eigen::Ref<const Eigen::VectorXd>& a, int max_iterations,
                                            double tol, int& iterations) {
  const int n = n_;
  const int m = m_;
  iterations = 0;
  for (int i = 0; i < m; ++i) row_norm_(i) = std::max(N_.row(i).head(n).norm(), 1e-300);

  // Start: minimiser on the current (warm) active set; drop rows whose multiplier is negative.
  for (;;) {
    primal_dual_from_active(a);
    int worst = -1;
    double worst_u = 0.0;
    for (int k = 0; k < q_; ++k) {
      if (u_(k) < worst_u) {
        worst_u = u_(k);
        worst = k;
      }
    }
    if (worst < 0) break;
    drop(worst);
  }

  for (;;) {
    // Step 1: most violated row (violation relative to the row norm).
    int p = -1;
    int p_side = 0;
    double p_viol = tol;
    for (int i = 0; i < m; ++i) {
      if (state_(i) != 0) continue;
      const double v = N_.row(i).head(n).dot(w_.head(n));
      const double viol_lo = (lo_(i) - v) / row_norm_(i);
      const double viol_hi = (v - hi_(i)) / row_norm_(i);
      if (viol_lo > p_viol) {
        p_viol = viol_lo;
        p = i;
        p_side = 1;
      }
      if (viol_hi > p_viol) {
        p_viol = viol_hi;
        p = i;
        p_side = -1;
      }
    }
    if (p < 0) return Outcome::kOptimal;

    normal(p, p_side, np_.head(n));
    double u_p = 0.0;
    // Step 2: move towards satisfying row p, dropping blocking rows on the way.
    for (;;) {
      if (iterations >= max_iterations) return Outcome::kIterationLimit;
      d_.head(n).noalias() = J_.topLeftCorner(n, n).transpose() * np_.head(n);
      step_directions();
      const double dz2 = d_.segment(q_, n - q_).squaredNorm();
      const bool z_zero = !(dz2 > kDependentRatio * kDependentRatio * d_.head(n).squaredNorm());
      // Partial (dual) step: largest t keeping every active multiplier >= 0.
      double t1 = kInf;
      int k_block = -1;
      for (int k = 0; k < q_; ++k) {
        if (r_(k) > 0.0) {
          const double t = std::max(u_(k), 0.0) / r_(k);
          if (t < t1) {
            t1 = t;
            k_block = k;
          }
        }
      }
      // Full (primal) step: makes row p active.
      double t2 = kInf;
      if (!z_zero) {
        const double slack = limit(p, p_side) - np_.head(n).dot(w_.head(n));
        t2 = slack / dz2;  // z' n_p = ||d2||^2
      }
      if (t1 == kInf && t2 == kInf) return Outcome::kInfeasible;  // no dual direction bounded
      const double t = std::min(t1, t2);
      if (!z_zero) w_.head(n) += t * z_.head(n);
      u_.head(q_) -= t * r_.head(q_);
      u_p += t;
      ++iterations;
      if (t2 <= t1) {
        active_(q_) = p;
        side_(q_) = p_side;
        state_(p) = p_side;
        add_column();  // d_ still holds J' n_p for the current J
        u_(q_ - 1) = u_p;
        break;
      }
      u_(k_block) = 0.0;
      drop(k_block);
    }
  }
}

}  // namespace strider::qp
