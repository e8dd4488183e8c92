#include "control/qp/dense_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <utility>

#include "control/qp/dual_active_set.h"
#include "control/qp/pivoted_qr.h"

namespace strider::qp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Proximal refinement stops once the stationarity error the Tikhonov term leaves,
// rho * |w_k - w_{k-1}|_inf, is below this fraction of max(1, |g_r|_inf, max|H_ii| |w|_inf)
// (about 50 x machine epsilon: tight enough for least-squares levels H = A'A, where the
// task residual error is the gradient error divided by sigma_min(A)).
constexpr double kRefinementTol = 1e-14;
// If the passes run out, a stationarity error below this fraction still counts as solved.
constexpr double kRefinementAccept = 1e-9;

bool no_nan(const Eigen::Ref<const Eigen::VectorXd>& v) { return !v.hasNaN(); }
}  // namespace

const char* to_string(QpStatus s) {
  switch (s) {
    case QpStatus::kSolved: return "solved";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kBadInput: return "bad_input";
  }
  return "unknown";
}

struct DenseQp::Workspace {
  Workspace(int mn, int me, int mi, QpSettings s)
      : max_n(mn), max_eq(me), max_in(mi), settings(s), eq_qr(mn, me), das(mn, mi + mn) {
    H_buf.setZero(mn * mn);
    g_buf.setZero(mn);
    Aeq_buf.setZero(me * mn);
    beq_buf.setZero(me);
    C_buf.setZero(mi * mn);
    l_buf.setZero(mi);
    u_buf.setZero(mi);
    lb_buf.setZero(mn);
    ub_buf.setZero(mn);
    Hs.setZero(mn, mn);
    Q.setZero(mn, mn);
    HZ.setZero(mn, mn);
    Hr.setZero(mn, mn);
    x0.setZero(mn);
    gr.setZero(mn);
    tmp_n.setZero(mn);
    tmp_in.setZero(mi);
    w_prev.setZero(mn);
    a.setZero(mn);
    x.setZero(mn);
    x_prev.setZero(mn);
    y.setZero(me);
    z_in.setZero(mi);
    z_bound.setZero(mn);
    warm_row.setZero(mn);
    warm_side.setZero(mn);
  }

  void bind_problem() {
    new (&problem.H) QpProblem::MatMap(H_buf.data(), n, n);
    new (&problem.g) QpProblem::VecMap(g_buf.data(), n);
    new (&problem.A_eq) QpProblem::MatMap(Aeq_buf.data(), n_eq, n);
    new (&problem.b_eq) QpProblem::VecMap(beq_buf.data(), n_eq);
    new (&problem.C) QpProblem::MatMap(C_buf.data(), n_in, n);
    new (&problem.l_in) QpProblem::VecMap(l_buf.data(), n_in);
    new (&problem.u_in) QpProblem::VecMap(u_buf.data(), n_in);
    new (&problem.lb) QpProblem::VecMap(lb_buf.data(), n);
    new (&problem.ub) QpProblem::VecMap(ub_buf.data(), n);
  }

  bool valid_input() const;
  void solve();
  void finish_multipliers(int r);
  void residuals();

  int max_n, max_eq, max_in;
  QpSettings settings;
  int n = 0, n_eq = 0, n_in = 0;
  Eigen::VectorXd H_buf, g_buf, Aeq_buf, beq_buf, C_buf, l_buf, u_buf, lb_buf, ub_buf;
  QpProblem problem;
  PivotedQr eq_qr;            // QR of A_eq' (n x n_eq)
  DualActiveSet das;          // reduced problem, rows [C Z; Z]
  Eigen::MatrixXd Hs, Q, HZ, Hr;
  Eigen::VectorXd x0, gr, tmp_n, tmp_in, w_prev, a, x, x_prev, y, z_in, z_bound;
  Eigen::VectorXi warm_row, warm_side;
  int warm_count = 0, warm_n = -1, warm_in = -1;
  QpResult result;
};

bool DenseQp::Workspace::valid_input() const {
  const QpProblem& p = problem;
  if (!p.H.allFinite() || !p.g.allFinite() || !p.A_eq.allFinite() || !p.b_eq.allFinite() || !p.C.allFinite())
    return false;
  if (!no_nan(p.l_in) || !no_nan(p.u_in) || !no_nan(p.lb) || !no_nan(p.ub)) return false;
  for (int i = 0; i < n_in; ++i)
    if (p.l_in(i) > p.u_in(i) || p.l_in(i) == kInf || p.u_in(i) == -kInf) return false;
  for (int i = 0; i < n; ++i)
    if (p.lb(i) > p.ub(i) || p.lb(i) == kInf || p.ub(i) == -kInf) return false;
  return true;
}

void DenseQp::Workspace::solve() {
  const QpProblem& p = problem;
  const double tol = settings.feasibility_tol;
  result.iterations = 0;
  result.eq_rank = 0;
  x_prev.head(n) = x.head(n);
  x.head(n).setZero();
  y.head(n_eq).setZero();
  z_in.head(n_in).setZero();
  z_bound.head(n).setZero();
  if (!valid_input() || settings.max_iterations < 1 || settings.regularization < 0.0) {
    result.status = QpStatus::kBadInput;
    return;
  }
  auto Hsym = Hs.topLeftCorner(n, n);
  Hsym = 0.5 * (p.H + p.H.transpose());

  // 1. Equalities: A_eq' P = Q R; x = x0 + Z w with Z = Q2 spanning null(A_eq) (eq. 13d rows).
  const bool identity_z = (n_eq == 0);
  int r = 0;
  x0.head(n).setZero();
  if (!identity_z) {
    eq_qr.input(n, n_eq) = p.A_eq.transpose();
    r = eq_qr.factor_input(settings.rank_tolerance);
    eq_qr.form_q(Q, r);  // only Z = Q2 is needed as a matrix
    auto c = x0.head(n);
    c.setZero();
    for (int j = 0; j < r; ++j) c(j) = p.b_eq(eq_qr.perm(j));
    eq_qr.solve_r11_transpose(c.head(r));
    eq_qr.apply_q(c);  // x0 = Q1 R11^-T (P'b)_1 = Q [w; 0]
    // Dependent rows must agree with the independent ones, else the equalities are inconsistent.
    for (int i = 0; i < n_eq; ++i) {
      const double res = p.A_eq.row(i).dot(x0.head(n)) - p.b_eq(i);
      const double scale = std::max(1.0, p.A_eq.row(i).norm());
      if (std::abs(res) > tol * scale * (1.0 + std::abs(p.b_eq(i)))) {
        result.eq_rank = r;
        x.head(n) = x0.head(n);
        result.status = QpStatus::kInfeasible;
        return;
      }
    }
  }
  result.eq_rank = r;
  const int nr = n - r;
  auto Z = Q.block(0, r, n, nr);

  // 2. Reduced problem: Hr = Z' H Z, gr = Z'(H x0 + g); rows N = [C Z; Z] shifted by x0.
  auto Hred = Hr.topLeftCorner(nr, nr);
  auto g_red = gr.head(nr);
  const int m = n_in + n;
  auto N = das.resize(nr, m);
  if (identity_z) {
    Hred = Hsym;
    g_red = p.g;
    N.topRows(n_in) = p.C;
    N.bottomRows(n).setIdentity();
  } else {
    for (int j = 0; j < nr; ++j) {
      HZ.col(j).head(n).noalias() = Hsym * Z.col(j);
      Hred.col(j).noalias() = Z.transpose() * HZ.col(j).head(n);
      N.col(j).head(n_in).noalias() = p.C * Z.col(j);
    }
    N.bottomRows(n) = Z;
    tmp_n.head(n) = p.g;
    tmp_n.head(n).noalias() += Hsym * x0.head(n);
    g_red.noalias() = Z.transpose() * tmp_n.head(n);
  }
  tmp_in.head(n_in).noalias() = p.C * x0.head(n);
  das.lo().head(n_in) = p.l_in - tmp_in.head(n_in);
  das.hi().head(n_in) = p.u_in - tmp_in.head(n_in);
  das.lo().tail(n) = p.lb - x0.head(n);
  das.hi().tail(n) = p.ub - x0.head(n);

  if (nr == 0) {
    // x is fixed by the equalities: only check the inequalities (zero multipliers suffice).
    x.head(n) = x0.head(n);
    result.status = QpStatus::kSolved;
    for (int i = 0; i < m; ++i) {
      const double rn = std::max(N.row(i).norm(), 1.0);
      if (das.lo()(i) > tol * rn || das.hi()(i) < -tol * rn) result.status = QpStatus::kInfeasible;
    }
    if (result.status == QpStatus::kSolved) finish_multipliers(r);
    return;
  }

  // 3. Tikhonov term rho (relative to max|Hr_ii|), removed again by proximal refinement.
  const double hmax = Hred.diagonal().cwiseAbs().maxCoeff();
  const double rho = settings.regularization * (hmax > 0.0 ? hmax : 1.0);
  Hred.diagonal().array() += rho;
  if (!das.factor(Hred)) {
    result.status = QpStatus::kBadInput;  // H not positive semi-definite on null(A_eq)
    return;
  }

  // 4. Warm start: previous active rows (same row meaning needs the same n and n_in).
  auto w_c = w_prev.head(nr);
  w_c.setZero();
  if (settings.warm_start && warm_n == n && warm_in == n_in) {
    for (int k = 0; k < warm_count; ++k) das.push_active(warm_row(k), warm_side(k));
    // Centre the first proximal pass on the previous solution, expressed in w.
    tmp_n.head(n) = x_prev.head(n) - x0.head(n);
    if (identity_z) {
      w_c = tmp_n.head(n);
    } else {
      w_c.noalias() = Z.transpose() * tmp_n.head(n);
    }
  }

  // 5. Goldfarb-Idnani passes: pass k minimises the problem plus rho/2 |w - w_{k-1}|^2.
  result.status = QpStatus::kIterationLimit;
  int budget = settings.max_iterations;
  for (int pass = 0; pass <= settings.max_refinements; ++pass) {
    a.head(nr) = g_red - rho * w_c;
    int it = 0;
    const auto outcome = das.solve(a.head(nr), budget, tol, it);
    result.iterations += it;
    budget -= it;
    if (outcome == DualActiveSet::Outcome::kInfeasible) {
      result.status = QpStatus::kInfeasible;
      break;
    }
    if (outcome == DualActiveSet::Outcome::kIterationLimit) {
      result.status = QpStatus::kIterationLimit;
      break;
    }
    const double step = (das.w() - w_c).cwiseAbs().maxCoeff();
    w_c = das.w();
    const double scale = std::max({1.0, g_red.cwiseAbs().maxCoeff(), hmax * w_c.cwiseAbs().maxCoeff()});
    const bool last = pass == settings.max_refinements;
    if (rho * step <= kRefinementTol * scale || (last && rho * step <= kRefinementAccept * scale)) {
      result.status = QpStatus::kSolved;
      break;
    }
  }
  if (identity_z) {
    x.head(n) = das.w();
  } else {
    x.head(n) = x0.head(n);
    x.head(n).noalias() += Z * das.w();
  }
  if (result.status != QpStatus::kSolved) return;

  // 6. Multipliers (z > 0 at an upper limit) and the warm-start record.
  for (int k = 0; k < das.active_count(); ++k) {
    const int row = das.active_row(k);
    const double val = -das.active_side(k) * das.active_multiplier(k);
    if (row < n_in) {
      z_in(row) = val;
    } else {
      z_bound(row - n_in) = val;
    }
    warm_row(k) = row;
    warm_side(k) = das.active_side(k);
  }
  warm_count = das.active_count();
  warm_n = n;
  warm_in = n_in;
  finish_multipliers(r);
}

void DenseQp::Workspace::finish_multipliers(int r) {
  const QpProblem& p = problem;
  // y: least-squares solution of A_eq' y = -(H x + g + C' z + w) through the same QR.
  if (n_eq > 0) {
    auto rhs = tmp_n.head(n);
    rhs = -p.g;
    rhs.noalias() -= Hs.topLeftCorner(n, n) * x.head(n);
    rhs.noalias() -= p.C.transpose() * z_in.head(n_in);
    rhs -= z_bound.head(n);
    eq_qr.apply_qt(rhs);
    eq_qr.solve_r11(rhs.head(r));
    y.head(n_eq).setZero();
    for (int j = 0; j < r; ++j) y(eq_qr.perm(j)) = rhs(j);
  }
}

void DenseQp::Workspace::residuals() {
  const QpProblem& p = problem;
  if (result.status == QpStatus::kBadInput) {
    result.primal_residual = kInf;
    result.dual_residual = kInf;
    return;
  }
  auto xn = x.head(n);
  double primal = 0.0;
  for (int i = 0; i < n_eq; ++i) primal = std::max(primal, std::abs(p.A_eq.row(i).dot(xn) - p.b_eq(i)));
  for (int i = 0; i < n_in; ++i) {
    const double v = p.C.row(i).dot(xn);
    primal = std::max({primal, p.l_in(i) - v, v - p.u_in(i)});
  }
  for (int i = 0; i < n; ++i) primal = std::max({primal, p.lb(i) - xn(i), xn(i) - p.ub(i)});
  result.primal_residual = primal;

  auto s = tmp_n.head(n);
  s = p.g + z_bound.head(n);
  s.noalias() += Hs.topLeftCorner(n, n) * xn;
  s.noalias() += p.A_eq.transpose() * y.head(n_eq);
  s.noalias() += p.C.transpose() * z_in.head(n_in);
  result.dual_residual = n > 0 ? s.cwiseAbs().maxCoeff() : 0.0;
}

DenseQp::DenseQp(int max_n, int max_eq, int max_in, QpSettings settings) {
  if (max_n < 0 || max_eq < 0 || max_in < 0) throw std::invalid_argument("DenseQp: negative maximum size");
  ws_ = new Workspace(max_n, max_eq, max_in, settings);
  resize(max_n, max_eq, max_in);
}

DenseQp::~DenseQp() { delete ws_; }
DenseQp::DenseQp(DenseQp&& o) noexcept : ws_(std::exchange(o.ws_, nullptr)) {}
DenseQp& DenseQp::operator=(DenseQp&& o) noexcept {
  std::swap(ws_, o.ws_);
  return *this;
}

bool DenseQp::resize(int n, int n_eq, int n_in) {
  Workspace& w = *ws_;
  if (n < 0 || n_eq < 0 || n_in < 0 || n > w.max_n || n_eq > w.max_eq || n_in > w.max_in) return false;
  w.n = n;
  w.n_eq = n_eq;
  w.n_in = n_in;
  w.bind_problem();
  QpProblem& p = w.problem;
  p.H.setZero();
  p.g.setZero();
  p.A_eq.setZero();
  p.b_eq.setZero();
  p.C.setZero();
  p.l_in.setConstant(-kInf);
  p.u_in.setConstant(kInf);
  p.lb.setConstant(-kInf);
  p.ub.setConstant(kInf);
  return true;
}

QpProblem& DenseQp::problem() { return ws_->problem; }
const QpProblem& DenseQp::problem() const { return ws_->problem; }

const QpResult& DenseQp::solve() {
  Workspace& w = *ws_;
  const auto t0 = std::chrono::steady_clock::now();
  w.solve();
  w.residuals();
  w.result.solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return w.result;
}

DenseQp::ConstVecMap DenseQp::x() const { return ConstVecMap(ws_->x.data(), ws_->n); }
DenseQp::ConstVecMap DenseQp::y_eq() const { return ConstVecMap(ws_->y.data(), ws_->n_eq); }
DenseQp::ConstVecMap DenseQp::z_in() const { return ConstVecMap(ws_->z_in.data(), ws_->n_in); }
DenseQp::ConstVecMap DenseQp::z_bound() const { return ConstVecMap(ws_->z_bound.data(), ws_->n); }
const QpResult& DenseQp::result() const { return ws_->result; }
const QpSettings& DenseQp::settings() const { return ws_->settings; }
QpSettings& DenseQp::settings() { return ws_->settings; }
void DenseQp::reset_warm_start() { ws_->warm_count = 0; ws_->warm_n = -1; }

}  // namespace strider::qp
