// The leg momentum observer on the robot model: a swinging leg on a moving, turning base
// with a known foot wrench. The torques come from the model's RNEA (inverse dynamics), the
// observer uses CRBA's M and h: two algorithms, so agreement checks the observer's algebra
// and discretisation, not a copy of it.
#include "control/estimation/momentum_observer.h"
#include "control/model/algorithms.h"
#include "tests/support/alloc_counter.h"
#include "controller_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace strider::estimation::test {
namespace {

// A fast swing of the left leg (hip pitch +-0.6 rad and knee 0.4-1.2 rad at 2.5 Hz: foot
// accelerations of tens of m/s^2, as in a 0.2 s step) on a base that yaws, sways and bobs.
struct Trajectory {
  const model::Model& m;
  static constexpr double kW = 2.0 * M_PI * 2.5;  // rad/s
  Eigen::VectorXd q, u, udot;
  explicit Trajectory(const model::Model& model) : m(model), q(model.nq), u(model.nv), udot(model.nv) {}
  void at(double t) {
    const double yaw = 0.3 * std::sin(2.0 * t);
    const Eigen::Quaterniond quat(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
    q.setZero();
    u.setZero();
    udot.setZero();
    q.head<3>() << 1.0 * t, 0.0, 0.75;
    q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    // u = [w_WB_W, v_WB_W, qdot_a] (model.h); the rotation is about the world z axis.
    u[2] = 0.6 * std::cos(2.0 * t);
    udot[2] = -1.2 * std::sin(2.0 * t);
    u.segment<3>(3) << 1.0 + 0.3 * std::sin(3.0 * t), 0.2 * std::cos(3.0 * t), 0.1 * std::sin(5.0 * t);
    udot.segment<3>(3) << 0.9 * std::cos(3.0 * t), -0.6 * std::sin(3.0 * t), 0.5 * std::cos(5.0 * t);
    const int hp = m.joint_id("l_hip_pitch"), kn = m.joint_id("l_knee"), rk = m.joint_id("r_knee");
    q[7 + hp] = 0.6 * std::sin(kW * t);
    u[6 + hp] = 0.6 * kW * std::cos(kW * t);
    udot[6 + hp] = -0.6 * kW * kW * std::sin(kW * t);
    q[7 + kn] = 0.8 + 0.4 * std::cos(kW * t);
    u[6 + kn] = -0.4 * kW * std::sin(kW * t);
    udot[6 + kn] = -0.4 * kW * kW * std::cos(kW * t);
    q[7 + rk] = 0.6;  // stance-like right knee
  }
};

// Runs the observer over [0, T] at dt with foot wrench f_of(t) on the left leg; returns the
// largest error of the residual against J_ca' f over [t_check, T], and the same for the
// quasi-static estimate h_a - tau (which misses M_a udot).
struct Errors {
  double observer = 0.0;
  double quasi_static = 0.0;
};

template <class F>
Errors run(const model::Model& m, double gain, double dt, double T, double t_check, F f_of) {
  model::Data d(m);
  Trajectory traj(m);
  LegMomentumObserver obs(m.nv, gain);
  const int frame = m.frame_id("l_ankle_pitch");
  const int j0 = 6 + m.joint_id("l_hip_yaw");
  Eigen::MatrixXd Jc(4, m.nv);
  Errors e;
  for (int k = 0; static_cast<double>(k) * dt <= T + 1e-12; ++k) {
    const double t = static_cast<double>(k) * dt;
    traj.at(t);
    model::forward_kinematics(m, d, traj.q, traj.u);
    model::contact_jacobian(m, d, frame, Jc);
    const Eigen::Vector4d Jtf = Jc.middleCols(j0, 4).transpose() * f_of(t);
    model::rnea(m, d, traj.udot);  // M udot + h
    const Eigen::Vector4d tau = d.tau.segment<4>(j0) - Jtf;  // eq. 10 actuated rows
    model::crba(m, d);
    model::nonlinear_effects(m, d);
    const Eigen::Vector4d h_a = d.h.segment<4>(j0);
    const Eigen::Vector4d r = obs.update(d.M.middleRows(j0, 4), traj.u, h_a, tau, dt);
    if (t >= t_check) {
      e.observer = std::max(e.observer, (r - Jtf).norm());
      e.quasi_static = std::max(e.quasi_static, (h_a - tau - Jtf).norm());
    }
  }
  return e;
}

TEST(LegMomentumObserver, RecoversTheFootWrenchOfASwingingLegWhereTheQuasiStaticEstimateCannot) {
  const model::Model m = load_controller_model();
  const Eigen::Vector4d f(3.0, 40.0, -20.0, 300.0);  // [tau_yaw Nm, f_x, f_y, f_z N]
  const Errors e = run(m, 100.0, 1e-3, 1.0, 0.1, [&](double) { return f; });
  // Inertial torques of this swing are tens of N m: the quasi-static estimate is off by that much.
  EXPECT_GT(e.quasi_static, 10.0);
  // The observer's error is its first-order lag (1/K = 10 ms) on the changing inertial torque,
  // about omega / K = 0.16 of it at 2.5 Hz, plus O(dt) from the backward differences.
  EXPECT_LT(e.observer, 0.25 * e.quasi_static);
  // Halving dt and raising K shrinks it (consistency of the discretisation).
  const Errors fine = run(m, 400.0, 2.5e-4, 1.0, 0.1, [&](double) { return f; });
  EXPECT_LT(fine.observer, 0.35 * e.observer);
  RecordProperty("quasi_static_error_Nm", std::to_string(e.quasi_static));  // 125 when written
  RecordProperty("observer_error_Nm", std::to_string(e.observer));          // 21.7: omega / K = 0.16 of it
  RecordProperty("observer_error_fine_Nm", std::to_string(fine.observer));  // 5.5
}

TEST(LegMomentumObserver, StepResponseIsFirstOrderWithBandwidthK) {
  // Leg at rest on a still base: the residual follows a force step as 1 - exp(-K t).
  const model::Model m = load_controller_model();
  model::Data d(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq), u = Eigen::VectorXd::Zero(m.nv);
  q[2] = 0.75;
  q[3] = 1.0;
  q[7 + m.joint_id("l_knee")] = 0.6;
  model::forward_kinematics(m, d, q, u);
  model::crba(m, d);
  model::nonlinear_effects(m, d);
  const int j0 = 6 + m.joint_id("l_hip_yaw");
  const Eigen::Vector4d h_a = d.h.segment<4>(j0);
  const Eigen::Vector4d Jtf(1.0, -20.0, 35.0, 60.0);  // N m on the leg's joints
  const double K = 50.0, dt = 1e-3;
  LegMomentumObserver obs(m.nv, K);
  obs.update(d.M.middleRows(j0, 4), u, h_a, h_a, dt);  // initialise, no force
  for (int k = 1; k <= 100; ++k) {
    const Eigen::Vector4d& r = obs.update(d.M.middleRows(j0, 4), u, h_a, h_a - Jtf, dt);
    const double expected = 1.0 - std::exp(-K * dt * k);
    ASSERT_NEAR((r - expected * Jtf).norm(), 0.0, 1e-9 * Jtf.norm()) << k;
  }
}

TEST(LegMomentumObserver, FirstUpdateOnlyInitialisesAndResetForgets) {
  const model::Model m = load_controller_model();
  const Eigen::MatrixXd M_a = Eigen::MatrixXd::Identity(4, m.nv);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(m.nv);
  Eigen::VectorXd u1 = u0;
  u1[1] = 100.0;  // a huge jump between the first two samples (M_a picks u[0..3])
  const Eigen::Vector4d zero = Eigen::Vector4d::Zero();
  LegMomentumObserver obs(m.nv, 50.0);
  EXPECT_EQ(obs.update(M_a, u1, zero, zero, 1e-3).norm(), 0.0);  // no history: no residual
  EXPECT_GT(obs.update(M_a, u0, zero, zero, 1e-3).norm(), 0.0);
  obs.reset();
  EXPECT_EQ(obs.residual().norm(), 0.0);
  EXPECT_EQ(obs.update(M_a, u1, zero, zero, 1e-3).norm(), 0.0);
}

TEST(LegMomentumObserver, BadInputKeepsTheResidualAndConstructionNamesTheParameter) {
  const model::Model m = load_controller_model();
  const Eigen::MatrixXd M_a = Eigen::MatrixXd::Identity(4, m.nv);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(m.nv);
  const Eigen::Vector4d tau(1.0, 2.0, 3.0, 4.0), zero = Eigen::Vector4d::Zero();
  LegMomentumObserver obs(m.nv, 50.0);
  obs.update(M_a, u, zero, zero, 1e-3);
  const Eigen::Vector4d r = obs.update(M_a, u, zero, tau, 1e-3);
  EXPECT_EQ(obs.update(M_a, u, zero, tau, 0.0), r);
  EXPECT_EQ(obs.update(M_a, u, zero, tau, std::numeric_limits<double>::quiet_NaN()), r);
  EXPECT_EQ(obs.update(M_a, Eigen::VectorXd::Zero(m.nv + 1), zero, tau, 1e-3), r);
  Eigen::Vector4d nan_tau = tau;
  nan_tau[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(obs.update(M_a, u, zero, nan_tau, 1e-3), r);
  try {
    LegMomentumObserver bad(m.nv, 0.0);
    FAIL() << "gain 0 accepted";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("gain_per_s"), std::string::npos) << ex.what();
  }
  EXPECT_THROW(LegMomentumObserver(0, 50.0), std::invalid_argument);
}

TEST(LegMomentumObserver, UpdateDoesNotAllocate) {
  const model::Model m = load_controller_model();
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(m.nv, m.nv);
  const Eigen::VectorXd u = Eigen::VectorXd::Ones(m.nv);
  const Eigen::Vector4d zero = Eigen::Vector4d::Zero();
  LegMomentumObserver obs(m.nv, 50.0);
  obs.update(M.middleRows(6, 4), u, zero, zero, 1e-3);
  strider::test::AllocationGuard guard;
  for (int k = 0; k < 10; ++k) obs.update(M.middleRows(6, 4), u, zero, zero, 1e-3);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace strider::estimation::test
