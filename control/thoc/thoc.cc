#include "control/thoc/thoc.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "control/model/algorithms.h"
#include "control/mpc/strip_foot_cone.h"
#include "control/qp/hierarchical_qp.h"

namespace strider::thoc {

const char* to_string(ThocStatus s) {
  switch (s) {
    case ThocStatus::kOk: return "ok";
    case ThocStatus::kSolverFailed: return "solver_failed";
    case ThocStatus::kBadInput: return "bad_input";
  }
  return "?";
}

Eigen::Vector3d rotation_error_W(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_des * R.transpose());
  return aa.angle() * aa.axis();
}

namespace {
constexpr int kMaxRowsPerLevel = 6 + kNumFeet * kWrenchDim;       // level 1 with both feet in swing
constexpr int kSolverLevels = kNumLevels + 1;                     // paper levels + the base yaw level
constexpr int kConeRows = mpc::kConeRowsPerFoot + 1;              // eq. 14b-c rows + the f_z row of 14a
}  // namespace

struct Thoc::Impl {
  const model::Model& model;
  ThocSettings settings;
  mpc::MpcSettings cone;            // carries mu, L_toe, L_heel for the shared cone rows (eq. 14 = 31d)
  int nv, na, n;
  std::array<int, kNumFeet> contact_frame{};
  qp::HierarchicalQp hqp;
  Eigen::MatrixXd Jc;               // 8 x nv contact Jacobians, left then right (eq. 8)
  Eigen::Matrix<double, 8, 1> Jdot_u_c;
  Eigen::MatrixXd cone_C;           // cone rows for one foot on its 4 wrench entries (scratch, per stance foot)
  Eigen::VectorXd cone_l, cone_u;
  Eigen::VectorXd tau_max;
  Eigen::VectorXd tau_offset;       // J_ca' f_mpc - h_a (na), scratch
  Eigen::Matrix<double, mpc::kConeRowsPerFoot, 1> cone_shift;
  ThocOutput out;

  Impl(const model::Model& m, const ThocSettings& s)
      : model(m), settings(s), nv(m.nv), na(m.n_a), n(m.nv + kNumFeet * kWrenchDim),
        hqp(m.nv + kNumFeet * kWrenchDim, kSolverLevels, kMaxRowsPerLevel,
            m.n_a + kNumFeet * kConeRows, qp::HqpSettings{}) {
    validate(s);
    cone.mu = s.mu;
    cone.fore_aft_mu_scale = s.fore_aft_mu_scale;
    cone.l_toe_m = s.l_toe_m;
    cone.l_heel_m = s.l_heel_m;
    const char* names[kNumFeet] = {"l_ankle_pitch", "r_ankle_pitch"};
    for (int f = 0; f < kNumFeet; ++f) {
      contact_frame[f] = m.frame_id(names[f]);
      if (contact_frame[f] < 0)
        throw std::invalid_argument(m.source + ": THOC needs contact frame '" + names[f] +
                                    "' (controller model with locked ankles)");
    }
    if (m.limits.tau_max_Nm.size() != na) throw std::invalid_argument(m.source + ": torque limits missing");
    hqp.settings().level.regularization = s.regularization;
    Jc.setZero(kNumFeet * kWrenchDim, nv);
    cone_C.setZero(mpc::kConeRowsPerFoot, kWrenchDim);
    cone_l.setZero(mpc::kConeRowsPerFoot);
    cone_u.setZero(mpc::kConeRowsPerFoot);
    mpc::add_strip_foot_cone_rows(cone, 0.0, 0, 0, cone_C, cone_l, cone_u);
    tau_max = s.torque_limit_fraction * m.limits.tau_max_Nm;
    tau_offset.setZero(na);
    out.tau_Nm.setZero(na);
    out.udot.setZero(nv);
  }
};

Thoc::Thoc(const model::Model& model, const ThocSettings& settings)
    : impl_(std::make_unique<Impl>(model, settings)) {}
Thoc::~Thoc() = default;
Thoc::Thoc(Thoc&&) noexcept = default;
Thoc& Thoc::operator=(Thoc&&) noexcept = default;
const ThocOutput& Thoc::output() const { return impl_->out; }
const ThocSettings& Thoc::settings() const { return impl_->settings; }

const ThocOutput& Thoc::update(const model::Data& data, const ThocInput& in) {
  Impl& I = *impl_;
  ThocOutput& out = I.out;
  const auto t_start = std::chrono::steady_clock::now();
  const int nv = I.nv, na = I.na, nf = kNumFeet * kWrenchDim;
  const ThocSettings& s = I.settings;

  if (!in.f_mpc.allFinite() || !data.M.allFinite() || !data.h.allFinite()) {
    out.status = ThocStatus::kBadInput;
    return out;
  }

  // Contact Jacobians and biases of both feet (eq. 8; rows [w_z; v_x; v_y; v_z]).
  for (int f = 0; f < kNumFeet; ++f) {
    model::contact_jacobian(I.model, data, I.contact_frame[f], I.Jc.middleRows(kWrenchDim * f, kWrenchDim));
    I.Jdot_u_c.segment<kWrenchDim>(kWrenchDim * f) = model::contact_jdot_u(I.model, data, I.contact_frame[f]);
  }
  const auto Jcb_T = I.Jc.leftCols(6).transpose();    // 6 x 8  (eq. 10, floating-base part)
  const auto Jca_T = I.Jc.rightCols(na).transpose();  // na x 8 (eq. 10, actuated part)
  const auto M_b = data.M.topRows(6);
  const auto M_a = data.M.bottomRows(na);
  const auto h_b = data.h.head(6);
  const auto h_a = data.h.tail(na);

  // Level sizes (levels with no rows are skipped, the order is kept).
  int n_stance = 0;
  for (int f = 0; f < kNumFeet; ++f) n_stance += in.stance[f] ? 1 : 0;
  const int n_swing = kNumFeet - n_stance;
  // Level 3 holds roll, pitch and height; the base yaw row gets its own level
  // below the swing foot (docs/thoc.md: the strip foot's yaw-moment cone, eq.
  // 14c, is small, and a yaw task above the swing foot freezes the swing leg).
  // settings.swing_yaw_with_base_yaw moves each swing foot's yaw row into the base yaw level.
  const int swing_rows = s.swing_yaw_with_base_yaw ? kWrenchDim - 1 : kWrenchDim;
  const int yaw_rows = s.swing_yaw_with_base_yaw ? 1 + n_swing : 1;
  std::array<int, kSolverLevels> rows_full = {6 + kWrenchDim * n_swing, kWrenchDim * n_stance, 3,
                                              swing_rows * n_swing, yaw_rows, na, nf};
  std::array<int, kSolverLevels> rows{};
  std::array<int, kSolverLevels> paper_level{};  // solver level -> index into rows_full
  int L = 0;
  for (int i = 0; i < kSolverLevels; ++i)
    if (rows_full[i] > 0) { rows[L] = rows_full[i]; paper_level[L] = i; ++L; }
  const int n_in = na + kConeRows * n_stance;
  if (!I.hqp.resize(I.n, n_in, std::span<const int>(rows.data(), L))) {
    out.status = ThocStatus::kBadInput;
    return out;
  }

  int lv = 0;
  double yaw_row_target = 0.0;
  // Level 1 (eq. 21): [M_b, -J_cb'] X = J_cb' f_mpc - h_b; swing feet carry no wrench
  // (gait, eq. 15): delta_f = -f_mpc, which also covers an MPC plan that is a few
  // milliseconds older than the latest lift-off.
  {
    qp::HqpLevel& l = I.hqp.level(lv++);
    l.A.setZero();
    l.A.block(0, 0, 6, nv) = M_b;
    l.A.block(0, nv, 6, nf) = -Jcb_T;
    l.b.head(6).noalias() = Jcb_T * in.f_mpc;
    l.b.head(6) -= h_b;
    int r = 6;
    for (int f = 0; f < kNumFeet; ++f) {
      if (in.stance[f]) continue;
      l.A.block(r, nv + kWrenchDim * f, kWrenchDim, kWrenchDim).setIdentity();
      l.b.segment(r, kWrenchDim) = -in.f_mpc.segment<kWrenchDim>(kWrenchDim * f);
      r += kWrenchDim;
    }
  }
  // Level 2 (eq. 23): stance contact points do not accelerate: J_c udot = -Jdot_c u.
  if (n_stance > 0) {
    qp::HqpLevel& l = I.hqp.level(lv++);
    l.A.setZero();
    int r = 0;
    for (int f = 0; f < kNumFeet; ++f) {
      if (!in.stance[f]) continue;
      l.A.block(r, 0, kWrenchDim, nv) = I.Jc.middleRows(kWrenchDim * f, kWrenchDim);
      l.b.segment(r, kWrenchDim) = -I.Jdot_u_c.segment<kWrenchDim>(kWrenchDim * f);
      r += kWrenchDim;
    }
  }
  // Level 3 (eq. 24-25): base posture (world angular acceleration) and height.
  // Base task Jacobian (eq. 6) selects udot rows 0..2 and 5; its Jdot u is zero
  // because u holds the base's world-frame angular and linear velocity directly.
  {
    const Eigen::Matrix3d R_WB = Eigen::Quaterniond(data.q[3], data.q[4], data.q[5], data.q[6]).toRotationMatrix();
    const Eigen::Vector3d w = data.u.head<3>();
    const Eigen::Vector3d e_R = rotation_error_W(in.base.R_WB_des, R_WB);
    // Gains act on roll/pitch/yaw, i.e. in the heading (yaw) frame H.
    const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
    const Eigen::Matrix3d R_WH = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d e_H = R_WH.transpose() * e_R;
    const Eigen::Vector3d ew_H = R_WH.transpose() * (in.base.w_WB_W_des - w);
    const Eigen::Vector3d wdot_cmd =
        in.base.wdot_WB_W_des + R_WH * (s.kp_posture.cwiseProduct(e_H) + s.kd_posture.cwiseProduct(ew_H));
    const double ez = in.base.z_des_m - data.q[2];
    const double az_cmd = in.base.az_des_mps2 + s.kp_height * ez + s.kd_height * (in.base.vz_des_mps - data.u[5]);
    qp::HqpLevel& l = I.hqp.level(lv++);
    l.A.setZero();
    l.A(0, 0) = 1.0;  // roll and pitch rows: x and y components of the world angular acceleration
    l.A(1, 1) = 1.0;
    l.A(2, 5) = 1.0;  // height
    l.b[0] = wdot_cmd.x();
    l.b[1] = wdot_cmd.y();
    l.b[2] = az_cmd;
    yaw_row_target = wdot_cmd.z();
    out.task_error_base << e_H, ez;
  }
  // Level 4 (eq. 26-27): swing foot [x, y, z, yaw] of the contact point (its yaw row kept for
  // the base yaw level with settings.swing_yaw_with_base_yaw).
  std::array<double, kNumFeet> swing_yaw_b{};
  if (n_swing > 0) {
    qp::HqpLevel& l = I.hqp.level(lv++);
    l.A.setZero();
    int r = 0;
    for (int f = 0; f < kNumFeet; ++f) {
      if (in.stance[f]) continue;
      const auto J = I.Jc.middleRows(kWrenchDim * f, kWrenchDim);  // [w_z; v_xyz]
      const Eigen::Isometry3d X_WF = model::frame_pose(I.model, data, I.contact_frame[f]);
      const Eigen::Vector3d p = X_WF.translation();
      const Eigen::Vector3d v = J.bottomRows<3>() * data.u;
      const double yaw = std::atan2(X_WF.linear()(1, 0), X_WF.linear()(0, 0));
      const double yaw_rate = J.row(0).dot(data.u);
      const SwingReference& ref = in.swing[f];
      Eigen::Vector4d e, ed, a_ff;
      e << std::remainder(ref.yaw_des_rad - yaw, 2.0 * M_PI), ref.p_W_des - p;
      ed << ref.yaw_rate_des_radps - yaw_rate, ref.v_W_des - v;
      a_ff << 0.0, ref.a_W_des;
      // kp_swing / kd_swing are ordered [x, y, z, yaw]; the rows here are [yaw, x, y, z].
      const Eigen::Vector4d kp(s.kp_swing[3], s.kp_swing[0], s.kp_swing[1], s.kp_swing[2]);
      const Eigen::Vector4d kd(s.kd_swing[3], s.kd_swing[0], s.kd_swing[1], s.kd_swing[2]);
      const Eigen::Vector4d b = a_ff + kp.cwiseProduct(e) + kd.cwiseProduct(ed) -
                                I.Jdot_u_c.segment<kWrenchDim>(kWrenchDim * f);
      if (s.swing_yaw_with_base_yaw) {
        l.A.block(r, 0, kWrenchDim - 1, nv) = J.bottomRows<kWrenchDim - 1>();
        l.b.segment<kWrenchDim - 1>(r) = b.tail<kWrenchDim - 1>();
        swing_yaw_b[f] = b[0];
        r += kWrenchDim - 1;
      } else {
        l.A.block(r, 0, kWrenchDim, nv) = J;
        l.b.segment<kWrenchDim>(r) = b;
        r += kWrenchDim;
      }
      out.task_error_swing[f] << e[1], e[2], e[3], e[0];
    }
  }
  // Base yaw (the third row of eq. 24-25), below the swing foot.
  {
    qp::HqpLevel& l = I.hqp.level(lv++);
    l.A.setZero();
    l.A(0, 2) = 1.0;  // world z angular acceleration of the base
    l.b[0] = yaw_row_target;
    if (s.swing_yaw_with_base_yaw) {
      int r = 1;
      for (int f = 0; f < kNumFeet; ++f) {
        if (in.stance[f]) continue;
        l.A.block(r, 0, 1, nv) = I.Jc.row(kWrenchDim * f);  // the swing foot's yaw row [w_z]
        l.b[r] = swing_yaw_b[f];
        ++r;
      }
    }
  }
  // Level 5 (eq. 29): minimum joint torque, tau(X) = 0.
  {
    qp::HqpLevel& l = I.hqp.level(lv++);
    l.A.leftCols(nv) = M_a;
    l.A.rightCols(nf) = -Jca_T;  // coefficient-wise copy, no temporary
    l.b.noalias() = Jca_T * in.f_mpc;
    l.b -= h_a;
  }
  // Level 6 (eq. 30): minimum relaxation, delta_f = 0.
  {
    qp::HqpLevel& l = I.hqp.level(lv++);
    l.A.setZero();
    l.A.rightCols(nf).setIdentity();
    l.b.setZero();
  }

  // Shared inequalities: torque limits (eq. 31c) and the cone on f_mpc + delta_f (eq. 31d).
  qp::HqpConstraints& c = I.hqp.constraints();
  c.C.setZero();
  c.C.topLeftCorner(na, nv) = M_a;
  c.C.block(0, nv, na, nf) = -Jca_T;
  I.tau_offset.noalias() = Jca_T * in.f_mpc;
  I.tau_offset -= h_a;
  c.l_in.head(na) = I.tau_offset - I.tau_max;
  c.u_in.head(na) = I.tau_offset + I.tau_max;
  int r = na;
  for (int f = 0; f < kNumFeet; ++f) {
    if (!in.stance[f]) continue;
    const Eigen::Vector4d fm = in.f_mpc.segment<kWrenchDim>(kWrenchDim * f);
    const int col = nv + kWrenchDim * f;
    // Eq. 14b-c hold in the foot's frame: the rows at the stance foot's yaw.
    const Eigen::Matrix3d R_WF = model::frame_pose(I.model, data, I.contact_frame[f]).linear();
    mpc::add_strip_foot_cone_rows(I.cone, std::atan2(R_WF(1, 0), R_WF(0, 0)), 0, 0, I.cone_C, I.cone_l, I.cone_u);
    c.C.block(r, col, mpc::kConeRowsPerFoot, kWrenchDim) = I.cone_C;
    I.cone_shift.noalias() = I.cone_C * fm;
    c.l_in.segment(r, mpc::kConeRowsPerFoot) = I.cone_l - I.cone_shift;
    c.u_in.segment(r, mpc::kConeRowsPerFoot) = I.cone_u - I.cone_shift;
    r += mpc::kConeRowsPerFoot;
    c.C(r, col + 3) = 1.0;  // eq. 14a: fz_min <= f_z <= fz_max
    c.l_in[r] = s.fz_min_N - fm[3];
    c.u_in[r] = s.fz_max_N - fm[3];
    ++r;
  }

  const qp::HqpResult& res = I.hqp.solve();
  out.iterations = res.iterations;
  out.level_residual.fill(0.0);
  // Solver levels [0..6] = paper levels 1-4, base yaw, paper levels 5-6.
  static constexpr std::array<int, kSolverLevels> kPaperIndex = {0, 1, 2, 3, -1, 4, 5};
  out.yaw_residual = 0.0;
  for (int i = 0; i < L; ++i) {
    const int p = kPaperIndex[paper_level[i]];
    if (p >= 0) out.level_residual[p] = res.residual_norm[i];
    else out.yaw_residual = res.residual_norm[i];
  }
  out.failed_level = res.failed_level >= 0 ? paper_level[res.failed_level] + 1 : -1;  // 5 = base yaw
  // The last two levels (paper 5-6, minimum torque and relaxation) only choose
  // among solutions the tasks above allow; when one of them fails (e.g. an empty
  // null space judged infeasible by round-off) the solution of the levels above
  // (paper 1-4 and the base yaw row) is still dynamically consistent and feasible.
  const int essential_levels = L - 2;
  out.degraded = res.status != qp::QpStatus::kSolved && res.levels_solved >= essential_levels;
  if (res.status != qp::QpStatus::kSolved && !out.degraded) {
    out.status = ThocStatus::kSolverFailed;
  } else {
    const auto X = I.hqp.x();
    out.udot = X.head(nv);
    out.delta_f = X.tail(nf);
    out.f_total = in.f_mpc + out.delta_f;
    // Eq. 32: tau = M_a udot - J_ca' (f_mpc + delta_f) + h_a.
    out.tau_Nm.noalias() = M_a * out.udot;
    out.tau_Nm.noalias() -= Jca_T * out.f_total;
    out.tau_Nm += h_a;
    out.status = ThocStatus::kOk;
  }
  out.solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_start).count();
  return out;
}

}  // namespace strider::thoc
