#include "control/qp/hierarchical_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <utility>

namespace strider::qp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

HierarchicalQp::HierarchicalQp(int max_n, int max_levels, int max_rows, int max_in, HqpSettings settings)
    : settings_(settings),
      max_n_(max_n),
      max_levels_(max_levels),
      max_rows_(max_rows),
      max_in_(max_in),
      qr_(std::max(max_n, 0), std::max(max_rows, 0)) {
  if (max_n < 0 || max_levels < 1 || max_rows < 0 || max_in < 0)
    throw std::invalid_argument("HierarchicalQp: need max_n >= 0, max_levels >= 1, max_rows >= 0, max_in >= 0");
  A_buf_.setZero(static_cast<Eigen::Index>(max_levels) * max_rows * max_n);
  b_buf_.setZero(static_cast<Eigen::Index>(max_levels) * max_rows);
  C_buf_.setZero(static_cast<Eigen::Index>(max_in) * max_n);
  l_buf_.setZero(max_in);
  u_buf_.setZero(max_in);
  lb_buf_.setZero(max_n);
  ub_buf_.setZero(max_n);
  rows_.setZero(max_levels);
  level_.resize(max_levels);
  qp_.reserve(max_levels);
  for (int i = 0; i < max_levels; ++i) qp_.emplace_back(max_n, 0, max_in + max_n, settings.level);
  Z_.setZero(max_n, max_n);
  Z_next_.setZero(max_n, max_n);
  AZ_.setZero(max_rows, max_n);
  Q_.setZero(max_n, max_n);
  x_.setZero(max_n);
  r_.setZero(max_rows);
  cx_.setZero(max_in);
  bound_var_.setZero(max_n);
  result_.residual_norm.setZero(max_levels);
  result_.null_dim.setZero(max_levels);
  const int all_rows[1] = {0};
  resize(max_n, max_in, std::span<const int>(all_rows, 1));
}

bool HierarchicalQp::resize(int n, int n_in, std::span<const int> rows) {
  const int L = static_cast<int>(rows.size());
  if (n < 0 || n > max_n_ || n_in < 0 || n_in > max_in_ || L < 1 || L > max_levels_) return false;
  for (int r : rows)
    if (r < 0 || r > max_rows_) return false;
  n_ = n;
  n_in_ = n_in;
  levels_ = L;
  for (int i = 0; i < L; ++i) {
    rows_(i) = rows[i];
    double* A = A_buf_.data() + static_cast<Eigen::Index>(i) * max_rows_ * max_n_;
    double* b = b_buf_.data() + static_cast<Eigen::Index>(i) * max_rows_;
    new (&level_[i].A) Eigen::Map<Eigen::MatrixXd>(A, rows[i], n);
    new (&level_[i].b) Eigen::Map<Eigen::VectorXd>(b, rows[i]);
    level_[i].A.setZero();
    level_[i].b.setZero();
  }
  new (&constraints_.C) Eigen::Map<Eigen::MatrixXd>(C_buf_.data(), n_in, n);
  new (&constraints_.l_in) Eigen::Map<Eigen::VectorXd>(l_buf_.data(), n_in);
  new (&constraints_.u_in) Eigen::Map<Eigen::VectorXd>(u_buf_.data(), n_in);
  new (&constraints_.lb) Eigen::Map<Eigen::VectorXd>(lb_buf_.data(), n);
  new (&constraints_.ub) Eigen::Map<Eigen::VectorXd>(ub_buf_.data(), n);
  constraints_.C.setZero();
  constraints_.l_in.setConstant(-kInf);
  constraints_.u_in.setConstant(kInf);
  constraints_.lb.setConstant(-kInf);
  constraints_.ub.setConstant(kInf);
  return true;
}

HqpLevel& HierarchicalQp::level(int i) { return level_[i]; }
HqpConstraints& HierarchicalQp::constraints() { return constraints_; }

void HierarchicalQp::reset_warm_start() {
  for (DenseQp& qp : qp_) qp.reset_warm_start();
}

const HqpResult& HierarchicalQp::solve() {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = n_;
  const HqpConstraints& c = constraints_;
  result_.status = QpStatus::kSolved;
  result_.failed_level = -1;
  result_.levels_solved = 0;
  result_.iterations = 0;
  result_.residual_norm.setZero();
  result_.null_dim.setZero();
  x_.head(n).setZero();

  bool finite = true;
  for (int i = 0; i < levels_; ++i) finite = finite && level_[i].A.allFinite() && level_[i].b.allFinite();
  if (!finite) {
    result_.status = QpStatus::kBadInput;
    result_.failed_level = 0;
  }
  // Variables with a finite bound become rows of Z once Z is no longer the identity.
  int nb = 0;
  for (int j = 0; j < n; ++j)
    if (c.lb(j) > -kInf || c.ub(j) < kInf) bound_var_(nb++) = j;

  // Z = I: the first level sees the full space (x_0* = 0 is only the start, not a constraint).
  auto Z0 = Z_.topLeftCorner(n, n);
  Z0.setIdentity();
  int nz = n;
  for (int i = 0; i < levels_ && result_.status == QpStatus::kSolved; ++i) {
    const HqpLevel& lv = level_[i];
    const int m = rows_(i);
    if (nz > 0 && m > 0) {
      auto Z = Z_.topLeftCorner(n, nz);
      auto AZ = AZ_.topLeftCorner(m, nz);
      auto r = r_.head(m);
      const bool first = (nz == n);  // Z is still the identity
      // Level problem in w (eq. 31a): H = (A Z)'(A Z), g = -(A Z)'(b - A x).
      for (int j = 0; j < nz; ++j) AZ.col(j).noalias() = lv.A * Z.col(j);
      r = lv.b;
      r.noalias() -= lv.A * x_.head(n);
      DenseQp& qp = qp_[i];
      qp.settings() = settings_.level;  // settings() may have been edited since construction
      const int rows_in = first ? n_in_ : n_in_ + nb;
      qp.resize(nz, 0, rows_in);
      QpProblem& p = qp.problem();
      for (int j = 0; j < nz; ++j) p.H.col(j).noalias() = AZ.transpose() * AZ.col(j);
      p.g.noalias() = AZ.transpose() * r;
      p.g = -p.g;  // (a product inside an expression would be evaluated into a heap temporary)
      // Shared inequalities (eq. 31c-d) in w: l - C x <= C Z w <= u - C x, bounds likewise.
      auto cx = cx_.head(n_in_);
      cx.noalias() = c.C * x_.head(n);
      for (int j = 0; j < nz; ++j) p.C.col(j).head(n_in_).noalias() = c.C * Z.col(j);
      p.l_in.head(n_in_) = c.l_in - cx;
      p.u_in.head(n_in_) = c.u_in - cx;
      if (i > 0) {
        // x_{i-1}* satisfies the shared limits (it solved the level above), so
        // w = 0 must stay feasible; round-off in C x can put it a hair outside
        // an active limit, which the level QP would call infeasible.
        p.l_in.head(n_in_) = p.l_in.head(n_in_).cwiseMin(0.0);
        p.u_in.head(n_in_) = p.u_in.head(n_in_).cwiseMax(0.0);
      }
      if (first) {
        p.lb = c.lb;
        p.ub = c.ub;
      } else {
        for (int k = 0; k < nb; ++k) {
          const int j = bound_var_(k);
          p.C.row(n_in_ + k) = Z.row(j);
          p.l_in(n_in_ + k) = std::min(c.lb(j) - x_(j), 0.0);  // w = 0 feasible, as above
          p.u_in(n_in_ + k) = std::max(c.ub(j) - x_(j), 0.0);
        }
      }
      const QpResult& qr = qp.solve();
      result_.iterations += qr.iterations;
      if (qr.status != QpStatus::kSolved) {
        result_.status = qr.status;
        result_.failed_level = i;
        break;
      }
      x_.head(n).noalias() += Z * qp.x();

      // Next null space (eq. 31b): Z <- Z Q2 with (A Z)' = Q R, Q2 the columns beyond rank.
      qr_.input(nz, m) = AZ.transpose();
      const int k = qr_.factor_input(settings_.rank_tolerance);
      if (k > 0) {
        qr_.form_q(Q_, k);
        const int nz_next = nz - k;
        for (int j = 0; j < nz_next; ++j) Z_next_.col(j).head(n).noalias() = Z * Q_.col(k + j).head(nz);
        Z_.swap(Z_next_);  // swaps storage pointers: no allocation
        nz = nz_next;
      }
    }
    result_.null_dim(i) = nz;
    result_.levels_solved = i + 1;
  }
  for (int i = 0; i < levels_; ++i) {
    auto r = r_.head(rows_(i));
    r = -level_[i].b;
    r.noalias() += level_[i].A * x_.head(n);
    result_.residual_norm(i) = r.norm();
  }
  result_.solve_time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return result_;
}

}  // namespace strider::qp
