#include "control/mpc/srb_mpc.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "control/mpc/strip_foot_cone.h"

namespace strider::mpc {

namespace {
constexpr int kMaxVars = kInputDim * kMaxHorizon;
constexpr int kMaxEq = kInputDim * kMaxHorizon;            // both feet in swing at every move
constexpr int kMaxIn = 2 * kConeRowsPerFoot * kMaxHorizon;  // both feet in stance at every move

bool finite(const SrbState& s) {
  return s.rpy_rad.allFinite() && s.p_WB_W.allFinite() && s.w_WB_W.allFinite() &&
         s.v_WB_W.allFinite();
}

double elapsed_us(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

const char* to_string(MpcStatus s) {
  switch (s) {
    case MpcStatus::kOk: return "ok";
    case MpcStatus::kBadInput: return "bad_input";
    case MpcStatus::kQpFailed: return "qp_failed";
  }
  return "unknown";
}

StateVector to_state_vector(const SrbState& s, double gravity_mps2) {
  StateVector x;
  x << s.rpy_rad, s.p_WB_W, s.w_WB_W, s.v_WB_W, gravity_mps2;
  return x;
}

void validate(const MpcSettings& s) {
  auto fail = [](const std::string& field, const std::string& expected) {
    throw std::invalid_argument("MpcSettings." + field + ": expected " + expected);
  };
  if (!(s.dt_s > 0.0)) fail("dt_s", "> 0");
  if (s.horizon_prediction < 1 || s.horizon_prediction > kMaxHorizon)
    fail("horizon_prediction", "1.." + std::to_string(kMaxHorizon));
  if (s.horizon_control < 1 || s.horizon_control > s.horizon_prediction)
    fail("horizon_control", "1..horizon_prediction");
  if (!(s.mass_kg > 0.0)) fail("mass_kg", "> 0");
  if (!(s.inertia_diag_B_kgm2.minCoeff() > 0.0)) fail("inertia_diag_B_kgm2", "all > 0");
  if (!(s.gravity_mps2 > 0.0)) fail("gravity_mps2", "> 0");
  if (!s.q_diag.allFinite() || s.q_diag.minCoeff() < 0.0) fail("q_diag", "finite, >= 0");
  if (!s.r_diag.allFinite() || !(s.r_diag.minCoeff() > 0.0)) fail("r_diag", "finite, > 0");
  if (!(s.mu > 0.0)) fail("mu", "> 0");
  if (!(s.fore_aft_mu_scale > 0.0)) fail("fore_aft_mu_scale", "> 0");
  if (!(s.fz_min_N >= 0.0)) fail("fz_min_N", ">= 0");
  if (!(s.fz_max_N > s.fz_min_N)) fail("fz_max_N", "> fz_min_N");
  if (!(s.l_toe_m > 0.0)) fail("l_toe_m", "> 0");
  if (!(s.l_heel_m > 0.0)) fail("l_heel_m", "> 0");
}

SrbMpc::SrbMpc(const MpcSettings& settings, qp::QpSettings qp_settings)
    : settings_(settings), qp_(kMaxVars, kMaxEq, kMaxIn, qp_settings) {
  validate(settings_);
  data_.Psi = Eigen::MatrixXd::Zero(kStateDim * kMaxHorizon, kStateDim);
  data_.Theta = Eigen::MatrixXd::Zero(kStateDim * kMaxHorizon, kMaxVars);
  data_.X_ref = Eigen::VectorXd::Zero(kStateDim * kMaxHorizon);
  data_.x0 = Eigen::VectorXd::Zero(kStateDim);
  data_.H = Eigen::MatrixXd::Zero(kMaxVars, kMaxVars);
  data_.G = Eigen::VectorXd::Zero(kMaxVars);
  data_.U_w = Eigen::VectorXd::Zero(kMaxVars);
  data_.n_p = settings_.horizon_prediction;
  data_.n_c = settings_.horizon_control;
}

bool SrbMpc::set_horizons(int n_p, int n_c) {
  if (n_p < 1 || n_p > kMaxHorizon || n_c < 1 || n_c > n_p) return false;
  settings_.horizon_prediction = n_p;
  settings_.horizon_control = n_c;
  return true;
}

void SrbMpc::build_model(const MpcInput& in) {
  const MpcSettings& s = settings_;
  const double dt = s.dt_s;
  data_.x0 = to_state_vector(in.state, s.gravity_mps2);

  // Reference yaw shifted by 2 pi k so that the yaw error is in (-pi, pi].
  const double two_pi = 2.0 * std::numbers::pi;
  double yaw_des = in.desired.rpy_rad.z();
  yaw_des -= two_pi * std::round((yaw_des - in.state.rpy_rad.z()) / two_pi);

  const double pitch = in.state.rpy_rad.y(), yaw = in.state.rpy_rad.z();
  StateMatrix A_c;
  InputMatrix B_c;
  for (int j = 0; j < data_.n_p; ++j) {
    // Linearisation point of step j: the CoM moved from now at the desired velocity.
    const Eigen::Vector3d p_lin = in.state.p_WB_W + (j * dt) * in.desired.v_WB_W;
    const Eigen::Vector3d r_BF_W[2] = {in.p_WF_W[0] - p_lin, in.p_WF_W[1] - p_lin};
    const bool stance[2] = {in.contacts.stance[j][0], in.contacts.stance[j][1]};
    srb_continuous(s, pitch, yaw, r_BF_W, stance, A_c, B_c);
    srb_discretize(A_c, B_c, dt, data_.A, data_.B[j]);

    // X_ref (eq. 16b text): desired pose integrated with the desired velocities.
    const double t = (j + 1) * dt;
    auto x_ref = data_.X_ref.segment<kStateDim>(kStateDim * j);
    x_ref.segment<3>(0) = in.desired.rpy_rad + t * in.desired.w_WB_W;
    x_ref(2) = yaw_des + t * in.desired.w_WB_W.z();
    x_ref.segment<3>(3) = in.desired.p_WB_W + t * in.desired.v_WB_W;
    x_ref.segment<3>(6) = in.desired.w_WB_W;
    x_ref.segment<3>(9) = in.desired.v_WB_W;
    x_ref(12) = s.gravity_mps2;
  }
}

void SrbMpc::condense(const MpcInput& in) {
  const int n_p = data_.n_p, n_c = data_.n_c;
  const auto& q = settings_.q_diag;
  using ThetaBlock = Eigen::Matrix<double, kStateDim, kInputDim>;

  // Psi_j = A^(j+1); Theta(j, c) = A Theta(j-1, c) + [move of step j == c] B_j  (eq. 16a),
  // with the move of step j = min(j, N_c - 1) (moves held after the control horizon).
  for (int j = 0; j < n_p; ++j) {
    if (j == 0) {
      data_.Psi.block<kStateDim, kStateDim>(0, 0) = data_.A;
    } else {
      data_.Psi.block<kStateDim, kStateDim>(kStateDim * j, 0) =
          data_.A * data_.Psi.block<kStateDim, kStateDim>(kStateDim * (j - 1), 0);
    }
    const int move = j < n_c ? j : n_c - 1;
    for (int c = 0; c < n_c; ++c) {
      ThetaBlock blk = ThetaBlock::Zero();
      if (j > 0) blk = data_.A * data_.Theta.block<kStateDim, kInputDim>(kStateDim * (j - 1), kInputDim * c);
      if (c == move) blk += data_.B[j];
      data_.Theta.block<kStateDim, kInputDim>(kStateDim * j, kInputDim * c) = blk;
    }
  }

  // H = Theta' Q Theta + R, G = 2 Theta' Q (Psi x0 - X_ref) - 2 R U_w  (eq. 16b).
  for (int c1 = 0; c1 < n_c; ++c1) {
    Eigen::Matrix<double, kInputDim, 1> g = Eigen::Matrix<double, kInputDim, 1>::Zero();
    for (int c2 = c1; c2 < n_c; ++c2) {
      Eigen::Matrix<double, kInputDim, kInputDim> h = Eigen::Matrix<double, kInputDim, kInputDim>::Zero();
      for (int j = c2; j < n_p; ++j) {  // Theta(j, c) = 0 for j < c
        const ThetaBlock QT2 = q.asDiagonal() * data_.Theta.block<kStateDim, kInputDim>(kStateDim * j, kInputDim * c2);
        h.noalias() += data_.Theta.block<kStateDim, kInputDim>(kStateDim * j, kInputDim * c1).transpose() * QT2;
      }
      if (c1 == c2) h.diagonal() += settings_.r_diag;
      data_.H.block<kInputDim, kInputDim>(kInputDim * c1, kInputDim * c2) = h;
      data_.H.block<kInputDim, kInputDim>(kInputDim * c2, kInputDim * c1) = h.transpose();
    }
    for (int j = c1; j < n_p; ++j) {
      const StateVector e = data_.Psi.block<kStateDim, kStateDim>(kStateDim * j, 0) * data_.x0 -
                            data_.X_ref.segment<kStateDim>(kStateDim * j);
      g.noalias() += data_.Theta.block<kStateDim, kInputDim>(kStateDim * j, kInputDim * c1).transpose() *
                     (q.cwiseProduct(e));
    }
    // Input-cost reference: the weight shared by the feet in stance at this move's step.
    auto u_w = data_.U_w.segment<kInputDim>(kInputDim * c1);
    u_w.setZero();
    const int n_stance = int(in.contacts.stance[c1][0]) + int(in.contacts.stance[c1][1]);
    if (settings_.r_about_weight_share && n_stance > 0) {
      for (int i = 0; i < 2; ++i)
        if (in.contacts.stance[c1][i]) u_w(kFootInputDim * i + 3) = settings_.mass_kg * settings_.gravity_mps2 / n_stance;
    }
    data_.G.segment<kInputDim>(kInputDim * c1) = 2.0 * g - 2.0 * settings_.r_diag.cwiseProduct(u_w);
  }
}

void SrbMpc::build_constraints(const MpcInput& in) {
  const int n_c = data_.n_c;
  const int n = kInputDim * n_c;
  int n_eq = 0, n_in = 0;
  for (int c = 0; c < n_c; ++c)
    for (int i = 0; i < 2; ++i) {
      if (in.contacts.stance[c][i]) {
        n_in += kConeRowsPerFoot;
      } else {
        n_eq += kFootInputDim;
      }
    }
  qp_.resize(n, n_eq, n_in);
  qp::QpProblem& p = qp_.problem();

  // Cost: the QP minimises 1/2 U' H_qp U + g' U, so H_qp = 2 H, g = G.
  p.H = 2.0 * data_.H.topLeftCorner(n, n);
  p.g = data_.G.head(n);
  p.A_eq.setZero();
  p.b_eq.setZero();
  p.C.setZero();

  constexpr double kInf = std::numeric_limits<double>::infinity();
  int r_eq = 0, r_in = 0;
  for (int c = 0; c < n_c; ++c) {
    for (int i = 0; i < 2; ++i) {
      const int col = kInputDim * c + kFootInputDim * i;
      p.lb.segment<kFootInputDim>(col).setConstant(-kInf);
      p.ub.segment<kFootInputDim>(col).setConstant(kInf);
      if (in.contacts.stance[c][i]) {
        // Eq. 14a as bounds, eq. 14b-c as rows.
        p.lb(col + 3) = settings_.fz_min_N;
        p.ub(col + 3) = settings_.fz_max_N;
        add_strip_foot_cone_rows(settings_, in.yaw_WF_rad[i], r_in, col, p.C, p.l_in, p.u_in);
        r_in += kConeRowsPerFoot;
      } else {
        // Eq. 15: the swing foot's wrench of this move is zero.
        for (int k = 0; k < kFootInputDim; ++k) p.A_eq(r_eq++, col + k) = 1.0;
      }
    }
  }
}

const MpcOutput& SrbMpc::update(const MpcInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  data_.n_p = settings_.horizon_prediction;
  data_.n_c = settings_.horizon_control;
  out_.horizon = data_.n_p;
  out_.iterations = 0;
  out_.solve_time_us = 0.0;

  const bool ok_input = finite(in.state) && finite(in.desired) && in.p_WF_W[0].allFinite() &&
                        in.p_WF_W[1].allFinite() && in.contacts.steps >= data_.n_p;
  if (!ok_input) {
    out_.status = MpcStatus::kBadInput;
    out_.qp_status = qp::QpStatus::kBadInput;
    out_.update_time_us = elapsed_us(t0);
    return out_;
  }

  build_model(in);
  condense(in);
  build_constraints(in);
  const qp::QpResult& r = qp_.solve();
  out_.qp_status = r.status;
  out_.iterations = r.iterations;
  out_.solve_time_us = r.solve_time_us;

  if (r.status != qp::QpStatus::kSolved) {
    out_.status = MpcStatus::kQpFailed;  // keep the last good f_c and prediction
    out_.update_time_us = elapsed_us(t0);
    return out_;
  }

  // Eq. 16d: apply the first move; predicted states X = Psi x0 + Theta U.
  const qp::DenseQp::ConstVecMap U = qp_.x();
  out_.f_c = U.head<kInputDim>();
  for (int j = 0; j < data_.n_p; ++j) {
    StateVector x = data_.Psi.block<kStateDim, kStateDim>(kStateDim * j, 0) * data_.x0;
    for (int c = 0; c < data_.n_c; ++c)
      x.noalias() += data_.Theta.block<kStateDim, kInputDim>(kStateDim * j, kInputDim * c) *
                     U.segment<kInputDim>(kInputDim * c);
    out_.x_pred[j] = x;
  }
  out_.status = MpcStatus::kOk;
  out_.update_time_us = elapsed_us(t0);
  return out_;
}

}  // namespace strider::mpc
