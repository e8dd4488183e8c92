#pragma once
// Test helpers for control/qp: seeded random convex QPs with a known feasible point, an
// independent KKT check, and a brute-force active-set enumeration (the second method).
#include <Eigen/Dense>

#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "control/qp/dense_qp.h"

namespace strider::qp::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct QpData {
  Eigen::MatrixXd H, A_eq, C;
  Eigen::VectorXd g, b_eq, l, u, lb, ub;
};

struct RandomQpOptions {
  int n = 10, n_eq = 0, n_in = 0;
  int redundant_eq = 0;      ///< of the n_eq rows, this many are combinations of the others
  bool psd = false;          ///< H = M'M with rank n/2 instead of positive definite
  bool bounds = true;        ///< finite bounds around the feasible point
  double g_scale = 3.0;      ///< large g pushes the optimum onto constraints
};

inline double uniform(std::mt19937& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

inline Eigen::MatrixXd random_matrix(std::mt19937& rng, int r, int c) {
  Eigen::MatrixXd M(r, c);
  for (int j = 0; j < c; ++j)
    for (int i = 0; i < r; ++i) M(i, j) = uniform(rng, -1.0, 1.0);
  return M;
}

/// Random feasible QP: constraints are placed around a random point x_f, so x_f is feasible.
inline QpData random_qp(std::mt19937& rng, const RandomQpOptions& o) {
  QpData d;
  const int n = o.n;
  const Eigen::VectorXd x_f = random_matrix(rng, n, 1);
  if (o.psd) {
    const Eigen::MatrixXd M = random_matrix(rng, std::max(1, n / 2), n);
    d.H = M.transpose() * M;
  } else {
    const Eigen::MatrixXd M = random_matrix(rng, n, n);
    d.H = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
  }
  d.g = o.g_scale * random_matrix(rng, n, 1);
  d.A_eq = random_matrix(rng, o.n_eq, n);
  for (int k = 0; k < o.redundant_eq && k < o.n_eq - 1; ++k) {
    const int row = o.n_eq - 1 - k;
    d.A_eq.row(row).setZero();
    for (int i = 0; i < o.n_eq - o.redundant_eq; ++i) d.A_eq.row(row) += uniform(rng, -1.0, 1.0) * d.A_eq.row(i);
  }
  d.b_eq = d.A_eq * x_f;
  d.C = random_matrix(rng, o.n_in, n);
  const Eigen::VectorXd cx = d.C * x_f;
  d.l.resize(o.n_in);
  d.u.resize(o.n_in);
  for (int i = 0; i < o.n_in; ++i) {
    const double kind = uniform(rng, 0.0, 1.0);
    d.l(i) = kind < 0.25 ? -kInf : cx(i) - uniform(rng, 0.0, 0.5);
    d.u(i) = (kind >= 0.25 && kind < 0.5) ? kInf : cx(i) + uniform(rng, 0.0, 0.5);
  }
  d.lb = Eigen::VectorXd::Constant(n, -kInf);
  d.ub = Eigen::VectorXd::Constant(n, kInf);
  if (o.bounds) {
    for (int i = 0; i < n; ++i) {
      d.lb(i) = x_f(i) - uniform(rng, 0.1, 1.0);
      d.ub(i) = x_f(i) + uniform(rng, 0.1, 1.0);
    }
  }
  return d;
}

/// Copy d into the solver (resizing it). Allocation-free when d's storage exists.
inline void load(DenseQp& qp, const QpData& d) {
  qp.resize(static_cast<int>(d.H.rows()), static_cast<int>(d.A_eq.rows()), static_cast<int>(d.C.rows()));
  QpProblem& p = qp.problem();
  p.H = d.H;
  p.g = d.g;
  p.A_eq = d.A_eq;
  p.b_eq = d.b_eq;
  p.C = d.C;
  p.l_in = d.l;
  p.u_in = d.u;
  p.lb = d.lb;
  p.ub = d.ub;
}

struct Kkt {
  double primal = 0, stationarity = 0, complementarity = 0, dual_sign = 0;
  double worst() const { return std::max({primal, stationarity, complementarity, dual_sign}); }
};

/// KKT residuals of (x, y, z, w) for d, computed here from the data alone (not the solver's).
/// Convention: H x + g + A_eq' y + C' z + w = 0, z_i > 0 only at the upper limit.
inline Kkt kkt(const QpData& d, const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& z,
               const Eigen::VectorXd& w) {
  Kkt k;
  const Eigen::VectorXd s = d.H * x + d.g + d.A_eq.transpose() * y + d.C.transpose() * z + w;
  k.stationarity = s.size() ? s.cwiseAbs().maxCoeff() : 0.0;
  if (d.A_eq.rows()) k.primal = (d.A_eq * x - d.b_eq).cwiseAbs().maxCoeff();
  const Eigen::VectorXd cx = d.C * x;
  auto side = [&](double v, double lo, double hi, double mult) {
    k.primal = std::max({k.primal, lo - v, v - hi});
    if (mult > 0) {
      k.complementarity = std::max(k.complementarity, mult * (hi - v));
    } else if (mult < 0) {
      k.complementarity = std::max(k.complementarity, -mult * (v - lo));
    }
    // A multiplier pushing towards an infinite limit is a sign error.
    if ((mult > 0 && hi == kInf) || (mult < 0 && lo == -kInf)) k.dual_sign = std::max(k.dual_sign, std::abs(mult));
  };
  for (int i = 0; i < cx.size(); ++i) side(cx(i), d.l(i), d.u(i), z(i));
  for (int i = 0; i < x.size(); ++i) side(x(i), d.lb(i), d.ub(i), w(i));
  return k;
}

inline double objective(const QpData& d, const Eigen::VectorXd& x) { return 0.5 * x.dot(d.H * x) + d.g.dot(x); }

/// Second method: enumerate every assignment (inactive / lower / upper) of the inequality
/// rows and bounds, solve each equality-constrained KKT system directly, and keep the
/// primal- and dual-feasible point of lowest objective. Exponential: only for tiny problems.
inline std::optional<Eigen::VectorXd> brute_force(const QpData& d, double tol = 1e-9) {
  const int n = static_cast<int>(d.H.rows());
  const int ne = static_cast<int>(d.A_eq.rows());
  const int ni = static_cast<int>(d.C.rows());
  const int m = ni + n;
  Eigen::MatrixXd rows(m, n);
  rows << d.C, Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd lo(m), hi(m);
  lo << d.l, d.lb;
  hi << d.u, d.ub;
  std::optional<Eigen::VectorXd> best;
  double best_obj = kInf;
  // Only rows with a finite limit can be active.
  std::vector<int> cand;
  for (int i = 0; i < m; ++i)
    if (lo(i) > -kInf || hi(i) < kInf) cand.push_back(i);
  const int mc = static_cast<int>(cand.size());
  std::vector<int> state(m, 0);
  for (;;) {
    std::vector<int> act;
    bool ok = true;
    for (int c = 0; c < mc; ++c) {
      const int i = cand[c];
      if (state[i] == 1 && lo(i) == -kInf) ok = false;
      if (state[i] == 2 && hi(i) == kInf) ok = false;
      if (state[i]) act.push_back(i);
    }
    const int na = static_cast<int>(act.size());
    if (ok && ne + na <= n) {
      const int k = n + ne + na;
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(k, k);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(k);
      K.topLeftCorner(n, n) = d.H;
      rhs.head(n) = -d.g;
      for (int e = 0; e < ne; ++e) {
        K.block(n + e, 0, 1, n) = d.A_eq.row(e);
        K.block(0, n + e, n, 1) = d.A_eq.row(e).transpose();
        rhs(n + e) = d.b_eq(e);
      }
      for (int a = 0; a < na; ++a) {
        const int i = act[a];
        K.block(n + ne + a, 0, 1, n) = rows.row(i);
        K.block(0, n + ne + a, n, 1) = rows.row(i).transpose();
        rhs(n + ne + a) = state[i] == 1 ? lo(i) : hi(i);
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
      if (lu.isInvertible()) {
        // K [x; mult] = rhs is stationarity H x + g + A' mult = 0 plus the active rows.
        const Eigen::VectorXd sol = lu.solve(rhs);
        const Eigen::VectorXd x = sol.head(n);
        bool feasible = (rows * x - hi).maxCoeff() <= tol && (lo - rows * x).maxCoeff() <= tol;
        if (ne) feasible = feasible && (d.A_eq * x - d.b_eq).cwiseAbs().maxCoeff() <= tol;
        for (int a = 0; a < na && feasible; ++a) {
          const double mult = sol(n + ne + a);
          if (state[act[a]] == 1 && mult > tol) feasible = false;   // lower limit needs mult <= 0
          if (state[act[a]] == 2 && mult < -tol) feasible = false;  // upper limit needs mult >= 0
        }
        if (feasible && objective(d, x) < best_obj) {
          best_obj = objective(d, x);
          best = x;
        }
      }
    }
    int c = 0;
    while (c < mc && ++state[cand[c]] == 3) state[cand[c++]] = 0;
    if (c == mc) break;
  }
  return best;
}

}  // namespace strider::qp::test
