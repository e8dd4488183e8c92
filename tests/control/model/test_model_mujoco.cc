// strider_model against MuJoCo 2.2.2 on the same URDF: mass matrix, bias forces,
// Jacobians, body poses and CoM at random states; then the locked (controller)
// model against the full model.
//
// Velocity coordinates: MuJoCo qvel = [v_WB_W, w_WB_B, qdot (MuJoCo dof order)],
// ours u = [w_WB_W, v_WB_W, qdot_a (our order)], u = T(q) qvel. Kinetic energy
// 1/2 qvel' M_mj qvel = 1/2 u' T^-T M_mj T^-1 u gives M = T^-T M_mj T^-1, and
// power tau_mj' qvel = tau' u gives tau = T^-T tau_mj. Substituting
// qvel = T^-1 u, qveldot = T^-1 udot + (d/dt T^-1) u into M_mj qveldot + h_mj = tau_mj
// gives h = T^-T (h_mj + M_mj (d/dt T^-1) u). The only q-dependent block of
// T^-1 is w_WB_B = R_WB' w_WB_W, whose rate (d/dt R_WB') w_WB_W = -w_B x w_B
// is zero, but it is computed below rather than assumed.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "control/model/algorithms.h"
#include "control/model/configuration.h"
#include "sim_plant/mujoco/floating_model.h"
#include "tests/control/model/random_state.h"
#include "tests/support/test_paths.h"

namespace strider::model {
namespace {

using test::rel_err;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Both are double-precision implementations of the same physics with different
// operation orders; observed differences are ~1e-14 relative. 1e-8 (the brief's
// bar) would still catch any modelling error (a wrong inertia term is >= 1e-4).
constexpr double kTol = 1e-8;
constexpr int kStates = 250;

class MujocoComparison : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string urdf = strider::test::source_path("config/robot/strider.urdf");
    model_ = load_model(urdf, ModelOptions{});
    mj_ = plant::load_floating_model(urdf);
    d_ = plant::MjDataPtr(mj_makeData(mj_.get()));
    ASSERT_EQ(model_.n_a, 10);
    ASSERT_EQ(mj_->nv, model_.nv);
    ASSERT_EQ(mj_->nq, model_.nq);
    // Joint correspondence by name: our q_a index j -> MuJoCo qpos / dof address.
    for (int j = 0; j < model_.n_a; ++j) {
      const int id = mj_name2id(mj_.get(), mjOBJ_JOINT, model_.joint_names[j].c_str());
      ASSERT_GE(id, 0) << model_.joint_names[j];
      qpos_adr_.push_back(mj_->jnt_qposadr[id]);
      dof_adr_.push_back(mj_->jnt_dofadr[id]);
    }
  }

  // Load our state into MuJoCo and run the full forward pass.
  void to_mujoco(const test::State& s) {
    const Eigen::Matrix3d R_WB = base_rotation(s.q);
    for (int k = 0; k < 7; ++k) d_->qpos[k] = s.q[k];
    Eigen::Map<Eigen::Vector3d>(d_->qvel) = s.u.segment<3>(3);
    Eigen::Map<Eigen::Vector3d>(d_->qvel + 3) = R_WB.transpose() * s.u.head<3>();
    for (int j = 0; j < model_.n_a; ++j) {
      d_->qpos[qpos_adr_[j]] = s.q[7 + j];
      d_->qvel[dof_adr_[j]] = s.u[6 + j];
    }
    mj_forward(mj_.get(), d_.get());
  }

  // T^-1: qvel = Tinv u.
  Eigen::MatrixXd t_inverse(const Eigen::VectorXd& q) const {
    Eigen::MatrixXd Tinv = Eigen::MatrixXd::Zero(model_.nv, model_.nv);
    Tinv.block<3, 3>(0, 3).setIdentity();
    Tinv.block<3, 3>(3, 0) = base_rotation(q).transpose();
    for (int j = 0; j < model_.n_a; ++j) Tinv(dof_adr_[j], 6 + j) = 1.0;
    return Tinv;
  }

  Model model_;
  plant::MjModelPtr mj_;
  plant::MjDataPtr d_;
  std::vector<int> qpos_adr_, dof_adr_;
};

TEST_F(MujocoComparison, MassMatrixBiasJacobiansComAtRandomStates) {
  Data data(model_);
  std::mt19937 rng(20240611);
  const int nv = model_.nv;
  RowMajor M_mj(nv, nv), jacp(3, nv), jacr(3, nv);
  Eigen::MatrixXd J(6, nv), J_mj(6, nv);
  double worst_M = 0, worst_h = 0, worst_J = 0, worst_com = 0, worst_X = 0;
  for (int n = 0; n < kStates; ++n) {
    const test::State s = test::random_state(model_, rng);
    to_mujoco(s);
    compute_all(model_, data, s.q, s.u);
    const Eigen::MatrixXd Tinv = t_inverse(s.q);

    // Mass matrix.
    mj_fullM(mj_.get(), M_mj.data(), d_->qM);
    const Eigen::MatrixXd M_expected = Tinv.transpose() * M_mj * Tinv;
    worst_M = std::max(worst_M, rel_err(data.M, M_expected));

    // Bias forces, with the (d/dt T^-1) u term (zero, see the header comment).
    const Eigen::Vector3d w_B = Eigen::Map<const Eigen::Vector3d>(d_->qvel + 3);
    Eigen::VectorXd Tinv_dot_u = Eigen::VectorXd::Zero(nv);
    Tinv_dot_u.segment<3>(3) = -w_B.cross(base_rotation(s.q).transpose() * s.u.head<3>());
    const Eigen::VectorXd h_mj = Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, nv);
    const Eigen::VectorXd h_expected = Tinv.transpose() * (h_mj + M_mj * Tinv_dot_u);
    worst_h = std::max(worst_h, rel_err(data.h, h_expected));

    // Every frame's Jacobian at its origin, against mj_jac at the same point on the same body.
    for (std::size_t f = 0; f < model_.frames.size(); ++f) {
      const Frame& frame = model_.frames[f];
      const int body_mj = mj_name2id(mj_.get(), mjOBJ_BODY, model_.bodies[frame.body].name.c_str());
      ASSERT_GE(body_mj, 0) << model_.bodies[frame.body].name;
      const Eigen::Vector3d p_WF = frame_pose(model_, data, static_cast<int>(f)).translation();
      mj_jac(mj_.get(), d_.get(), jacp.data(), jacr.data(), p_WF.data(), body_mj);
      J_mj << jacr, jacp;
      frame_jacobian(model_, data, static_cast<int>(f), J);
      worst_J = std::max(worst_J, rel_err(J, J_mj * Tinv));
    }

    // Body poses against xpos / xmat.
    for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
      const int body_mj = mj_name2id(mj_.get(), mjOBJ_BODY, model_.bodies[b].name.c_str());
      const Eigen::Vector3d p_mj = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * body_mj);
      const Eigen::Matrix3d R_mj = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * body_mj);
      worst_X = std::max({worst_X, rel_err(data.X_WBody[b].translation(), p_mj), rel_err(data.X_WBody[b].linear(), R_mj)});
    }

    // Whole-robot CoM = subtree CoM of the root body (id 1; 0 is the world).
    worst_com = std::max(worst_com, rel_err(data.p_WCoM, Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3)));
  }
  EXPECT_LT(worst_M, kTol);
  EXPECT_LT(worst_h, kTol);
  EXPECT_LT(worst_J, kTol);
  EXPECT_LT(worst_X, kTol);
  EXPECT_LT(worst_com, kTol);
  RecordProperty("worst_M", std::to_string(worst_M));
  std::printf("worst relative errors over %d states: M %.2e h %.2e J %.2e X %.2e CoM %.2e\n", kStates, worst_M,
              worst_h, worst_J, worst_X, worst_com);
}

TEST_F(MujocoComparison, TotalMassMatchesMujoco) {
  // Mass is a load-time quantity: exact up to summation order.
  double mj_mass = 0.0;
  for (int b = 1; b < mj_->nbody; ++b) mj_mass += mj_->body_mass[b];
  EXPECT_NEAR(model_.total_mass, mj_mass, 1e-12);
  EXPECT_NEAR(model_.total_mass, 45.0, 1e-9);  // ARCHITECTURE.md: 45 kg robot
}

// The controller model (ankles locked at 0) must be the full model restricted
// to ankle angle 0 and ankle rate 0: same kinetic energy for every u with zero
// ankle rate, and the same generalized forces on the remaining coordinates
// (the ankle rows become constraint forces).
TEST(LockedModel, EqualsFullModelWithAnklesFixed) {
  const std::string urdf = strider::test::source_path("config/robot/strider.urdf");
  const Model full = load_model(urdf);
  const Model locked = load_model(urdf, ModelOptions{{"l_ankle_pitch", "r_ankle_pitch"}});
  ASSERT_EQ(locked.n_a, 8);
  ASSERT_EQ(locked.nq, 15);
  ASSERT_EQ(locked.nv, 14);
  EXPECT_NEAR(locked.total_mass, full.total_mass, 1e-12);
  EXPECT_EQ(locked.joint_id("l_ankle_pitch"), -1);

  // Index of each locked-model velocity coordinate in the full model.
  std::vector<int> idx{0, 1, 2, 3, 4, 5};
  for (const auto& name : locked.joint_names) idx.push_back(6 + full.joint_id(name));

  Data dl(locked), df(full);
  std::mt19937 rng(7);
  Eigen::MatrixXd Jl(6, locked.nv), Jf(6, full.nv);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(locked, rng);
    Eigen::VectorXd qf = Eigen::VectorXd::Zero(full.nq), uf = Eigen::VectorXd::Zero(full.nv);
    qf.head<7>() = s.q.head<7>();
    for (int k = 0; k < locked.nv; ++k) uf[idx[k]] = s.u[k];
    for (int k = 6; k < locked.nv; ++k) qf[idx[k] + 1] = s.q[k + 1];
    compute_all(locked, dl, s.q, s.u);
    compute_all(full, df, qf, uf);

    Eigen::MatrixXd M_sub(locked.nv, locked.nv);
    Eigen::VectorXd h_sub(locked.nv);
    for (int r = 0; r < locked.nv; ++r) {
      h_sub[r] = df.h[idx[r]];
      for (int c = 0; c < locked.nv; ++c) M_sub(r, c) = df.M(idx[r], idx[c]);
    }
    // Same arithmetic up to the merged-inertia summation order: 1e-12 relative.
    ASSERT_LT(rel_err(dl.M, M_sub), 1e-12) << "state " << n;
    ASSERT_LT(rel_err(dl.h, h_sub), 1e-12) << "state " << n;
    ASSERT_LT(rel_err(dl.p_WCoM, df.p_WCoM), 1e-12);

    // Frames survive the merge: same Jacobian columns for the foot and contact frames.
    for (const char* name : {"l_ankle_pitch", "r_ankle_pitch", "l_toe", "r_heel", "l_sole", "r_foot"}) {
      ASSERT_GE(locked.frame_id(name), 0) << name;
      frame_jacobian(locked, dl, locked.frame_id(name), Jl);
      frame_jacobian(full, df, full.frame_id(name), Jf);
      Eigen::MatrixXd Jf_sub(6, locked.nv);
      for (int c = 0; c < locked.nv; ++c) Jf_sub.col(c) = Jf.col(idx[c]);
      ASSERT_LT(rel_err(Jl, Jf_sub), 1e-12) << name;
    }
  }
}

}  // namespace
}  // namespace strider::model
