// strider_model against its own physics: finite differences, energy, gravity,
// symmetry/definiteness, and the real-time contract (no allocation).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "control/model/algorithms.h"
#include "control/model/configuration.h"
#include "control/model/split.h"
#include "tests/control/model/random_state.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_paths.h"

namespace strider::model {
namespace {

using test::rel_err;

Model controller_model() {
  return load_model(strider::test::source_path("config/robot/strider.urdf"),
                    ModelOptions{{"l_ankle_pitch", "r_ankle_pitch"}});
}
Model full_model() { return load_model(strider::test::source_path("config/robot/strider.urdf")); }

// Potential energy -m g . p_CoM plus kinetic energy 1/2 u' M u.
double total_energy(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  compute_all(model, data, q, u);
  return 0.5 * u.dot(data.M * u) - model.total_mass * model.gravity_W.dot(data.p_WCoM);
}

class ModelProperties : public ::testing::TestWithParam<bool> {
 protected:
  Model model_ = GetParam() ? controller_model() : full_model();
};

TEST_P(ModelProperties, MassMatrixSymmetricPositiveDefinite) {
  Data data(model_);
  std::mt19937 rng(11);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(model_, rng);
    compute_all(model_, data, s.q, s.u);
    // CRBA fills both triangles from the same product: exactly symmetric.
    EXPECT_EQ((data.M - data.M.transpose()).cwiseAbs().maxCoeff(), 0.0);
    Eigen::LLT<Eigen::MatrixXd> llt(data.M);
    EXPECT_EQ(llt.info(), Eigen::Success);
  }
}

// Kinetic energy from the mass matrix against the sum over bodies of
// 1/2 m |v_com|^2 + 1/2 w' I w, with body velocities taken by central finite
// differences of the forward-kinematics poses along q(t) = q (+) u t (independent
// of the velocity recursion and of the CRBA).
TEST_P(ModelProperties, KineticEnergyMatchesBodySumFromFiniteDifferences) {
  Data data(model_), plus(model_), minus(model_);
  std::mt19937 rng(12);
  const double eps = 1e-6;  // central difference: O(eps^2) ~ 1e-12 truncation, ~1e-10 rounding
  Eigen::VectorXd qp(model_.nq), qm(model_.nq), zero = Eigen::VectorXd::Zero(model_.nv);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(model_, rng);
    compute_all(model_, data, s.q, s.u);
    integrate(model_, s.q, s.u, eps, qp);
    integrate(model_, s.q, s.u, -eps, qm);
    forward_kinematics(model_, plus, qp, zero);
    forward_kinematics(model_, minus, qm, zero);
    double T_bodies = 0.0;
    for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
      const Body& body = model_.bodies[b];
      const Eigen::Vector3d c_p = plus.X_WBody[b] * body.com_B, c_m = minus.X_WBody[b] * body.com_B;
      const Eigen::Vector3d v_com = (c_p - c_m) / (2 * eps);
      const Eigen::AngleAxisd dR(plus.X_WBody[b].linear() * minus.X_WBody[b].linear().transpose());
      const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * eps);
      T_bodies += 0.5 * body.mass * v_com.squaredNorm() + 0.5 * w.dot(data.I_com_W[b] * w);
    }
    const double T_M = 0.5 * s.u.dot(data.M * s.u);
    EXPECT_NEAR(T_M, T_bodies, 1e-6 * std::max(1.0, T_M)) << "state " << n;
  }
}

// Power balance: along a motion with acceleration udot, d/dt(T + V) = u' tau_rnea
// where tau_rnea = M udot + h (the generalized force that produces udot; its
// base rows are the external wrench). dE/dt by central differences of E along
// q(t) = q (+) (u t + udot t^2 / 2), u(t) = u + udot t. Checks M, gravity and the
// velocity-product accelerations; it is blind by nature to the gyroscopic
// term V x* I V (it does no work: V . (V x* I V) = 0), which the MuJoCo test covers.
TEST_P(ModelProperties, PowerOfInverseDynamicsEqualsEnergyRate) {
  Data data(model_), work(model_);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double eps = 1e-5;  // truncation O(eps^2 * d3E) ~ 1e-9 J/s, rounding 1e-16 E / eps ~ 1e-9 J/s
  Eigen::VectorXd udot(model_.nv), qp(model_.nq), qm(model_.nq), dq(model_.nv);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(model_, rng);
    for (int k = 0; k < model_.nv; ++k) udot[k] = 5.0 * unit(rng);
    forward_kinematics(model_, data, s.q, s.u);
    rnea(model_, data, udot);
    const double power = s.u.dot(data.tau);

    dq = s.u + 0.5 * udot * eps;
    integrate(model_, s.q, dq, eps, qp);
    dq = s.u - 0.5 * udot * eps;
    integrate(model_, s.q, dq, -eps, qm);
    const double E_p = total_energy(model_, work, qp, s.u + udot * eps);
    const double E_m = total_energy(model_, work, qm, s.u - udot * eps);
    const double rate = (E_p - E_m) / (2 * eps);
    EXPECT_NEAR(power, rate, 1e-5 * std::max(1.0, std::abs(power))) << "state " << n;
  }
}

// h(q, 0) is pure gravity: -J_com' m g (potential energy -m g . p_com).
TEST_P(ModelProperties, GravityPartOfBiasIsComJacobianTransposeWeight) {
  Data data(model_);
  std::mt19937 rng(14);
  for (int n = 0; n < 200; ++n) {
    test::State s = test::random_state(model_, rng);
    s.u.setZero();
    compute_all(model_, data, s.q, s.u);
    const Eigen::VectorXd g_term = -data.J_com.transpose() * (model_.total_mass * model_.gravity_W);
    EXPECT_LT(rel_err(data.h, g_term), 1e-12);  // two exact formulas, rounding only
  }
}

// CoM Jacobian against central differences of the CoM along q (+) u t.
TEST_P(ModelProperties, ComJacobianMatchesFiniteDifferences) {
  Data data(model_), work(model_);
  std::mt19937 rng(15);
  const double eps = 1e-6;
  Eigen::VectorXd qp(model_.nq), qm(model_.nq);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(model_, rng);
    compute_all(model_, data, s.q, s.u);
    integrate(model_, s.q, s.u, eps, qp);
    integrate(model_, s.q, s.u, -eps, qm);
    compute_all(model_, work, qp, s.u);
    const Eigen::Vector3d c_p = work.p_WCoM;
    compute_all(model_, work, qm, s.u);
    const Eigen::Vector3d v_fd = (c_p - work.p_WCoM) / (2 * eps);
    EXPECT_LT(rel_err(data.J_com * s.u, v_fd), 1e-7);  // O(eps^2) truncation, 1e-10 rounding
  }
}

// Jdot u of every frame against central differences of J(q(t)) u along q(t) = q (+) u t,
// and the frame Jacobian itself against differences of the frame pose.
TEST_P(ModelProperties, FrameJacobianAndJdotUMatchFiniteDifferences) {
  Data data(model_), plus(model_), minus(model_);
  std::mt19937 rng(16);
  const double eps = 1e-6;
  const int nv = model_.nv;
  Eigen::MatrixXd J(6, nv), Jp(6, nv), Jm(6, nv);
  Eigen::VectorXd qp(model_.nq), qm(model_.nq);
  for (int n = 0; n < 200; ++n) {
    const test::State s = test::random_state(model_, rng);
    forward_kinematics(model_, data, s.q, s.u);
    integrate(model_, s.q, s.u, eps, qp);
    integrate(model_, s.q, s.u, -eps, qm);
    forward_kinematics(model_, plus, qp, s.u);
    forward_kinematics(model_, minus, qm, s.u);
    for (int f = 0; f < static_cast<int>(model_.frames.size()); ++f) {
      frame_jacobian(model_, data, f, J);
      frame_jacobian(model_, plus, f, Jp);
      frame_jacobian(model_, minus, f, Jm);
      const Eigen::Matrix<double, 6, 1> jdot_fd = (Jp - Jm) * s.u / (2 * eps);
      // Truncation O(eps^2 |d3 J|) and rounding 1e-16 |J u| / eps ~ 1e-10: 1e-6 relative.
      ASSERT_LT(rel_err(frame_jdot_u(model_, data, f), jdot_fd), 1e-6) << model_.frames[f].name;

      const Eigen::Isometry3d Xp = frame_pose(model_, plus, f), Xm = frame_pose(model_, minus, f);
      const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
      Eigen::Matrix<double, 6, 1> twist_fd;
      twist_fd << dR.angle() * dR.axis() / (2 * eps), (Xp.translation() - Xm.translation()) / (2 * eps);
      ASSERT_LT(rel_err(J * s.u, twist_fd), 1e-7) << model_.frames[f].name;
    }
  }
}

// Contact Jacobian (eq. 8-9) = rows [w_z, v_x, v_y, v_z] of the frame Jacobian; the
// eq. 10 split views are the documented row/column ranges.
TEST_P(ModelProperties, ContactJacobianAndSplitViews) {
  Data data(model_);
  std::mt19937 rng(17);
  const test::State s = test::random_state(model_, rng);
  compute_all(model_, data, s.q, s.u);
  const int f = model_.frame_id("l_ankle_pitch");
  ASSERT_GE(f, 0);
  Eigen::MatrixXd J6(6, model_.nv), J4(4, model_.nv);
  frame_jacobian(model_, data, f, J6);
  contact_jacobian(model_, data, f, J4);
  EXPECT_EQ((J4.row(0) - J6.row(2)).norm(), 0.0);
  EXPECT_EQ((J4.bottomRows(3) - J6.bottomRows(3)).norm(), 0.0);
  const Eigen::Matrix<double, 6, 1> a6 = frame_jdot_u(model_, data, f);
  const Eigen::Vector4d a4 = contact_jdot_u(model_, data, f);
  EXPECT_EQ(a4[0], a6[2]);
  EXPECT_EQ((a4.tail<3>() - a6.tail<3>()).norm(), 0.0);

  EXPECT_EQ(base_rows(data.M).rows(), 6);
  EXPECT_EQ(actuated_rows(data.M).rows(), model_.n_a);
  EXPECT_EQ(actuated_rows(data.h)(0), data.h(6));
  EXPECT_EQ(base_cols(J4).cols(), 6);
  EXPECT_EQ(actuated_cols(J4)(0, 0), J4(0, 6));
}

// Everything the real-time threads call runs without touching the heap.
TEST_P(ModelProperties, RealTimeCallsDoNotAllocate) {
  Data data(model_);
  std::mt19937 rng(18);
  const test::State s = test::random_state(model_, rng);
  Eigen::VectorXd udot = Eigen::VectorXd::Ones(model_.nv), q_next(model_.nq);
  Eigen::MatrixXd J6(6, model_.nv), J4(4, model_.nv);
  const int f = model_.frame_id("r_ankle_pitch");
  double sink = 0.0;
  strider::test::AllocationGuard guard;
  compute_all(model_, data, s.q, s.u);
  rnea(model_, data, udot);
  frame_jacobian(model_, data, f, J6);
  contact_jacobian(model_, data, f, J4);
  sink += frame_jdot_u(model_, data, f)[0] + contact_jdot_u(model_, data, f)[0];
  sink += frame_pose(model_, data, f).translation().x();
  integrate(model_, s.q, s.u, 0.002, q_next);
  sink += euler_zyx(base_rotation(s.q))[0];
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

INSTANTIATE_TEST_SUITE_P(ControllerAndFull, ModelProperties, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Locked" : "Full"; });

// Euler helpers: eq. 4 maps Euler rates to the world angular velocity, checked by
// differentiating euler_zyx along R(t) = exp([w] t) R.
TEST(EulerAngles, RatesMapToWorldAngularVelocity) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double eps = 1e-6;
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d rpy(3.0 * unit(rng), 1.4 * unit(rng), 3.0 * unit(rng));
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    ASSERT_LT((euler_zyx(R) - rpy).norm(), 1e-12);
    const Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
    const Eigen::Matrix3d Rp = Eigen::AngleAxisd(w.norm() * eps, w.normalized()).toRotationMatrix() * R;
    const Eigen::Matrix3d Rm = Eigen::AngleAxisd(-w.norm() * eps, w.normalized()).toRotationMatrix() * R;
    const Eigen::Vector3d rates = (euler_zyx(Rp) - euler_zyx(Rm)) / (2 * eps);
    // Away from the pitch singularity (|pitch| <= 1.4): FD error ~1e-9.
    EXPECT_LT((euler_rates_to_omega_W(rpy) * rates - w).norm(), 1e-7);
  }
}

}  // namespace
}  // namespace strider::model
