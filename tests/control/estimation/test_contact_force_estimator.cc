#include "control/estimation/contact_force_estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include "expect_invalid_setting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace strider::estimation::test {
namespace {

// A J_ca' shaped like a leg's: the yaw-moment column is dimensionless (~1), the force columns are
// lever arms of 0.1-0.8 m; random but seeded, and kept away from singularity (kappa <= 20).
Eigen::Matrix4d random_leg_jacobian_T(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    Eigen::Matrix4d J;
    for (int r = 0; r < 4; ++r) {
      J(r, 0) = u(rng);
      for (int c = 1; c < 4; ++c) J(r, c) = 0.8 * u(rng);
    }
    const Eigen::JacobiSVD<Eigen::Matrix4d> svd(J);
    if (svd.singularValues()(0) / svd.singularValues()(3) < 20.0) return J;
  }
}

TEST(ContactForceEstimator, ExactOnNoiseFreeTorques) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ContactForceSettings s;
  s.damping_ratio = 0.0;  // undamped: the estimate must be the exact solution
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix4d J_T = random_leg_jacobian_T(rng);
    const Eigen::Vector4d f(20 * u(rng), 100 * u(rng), 100 * u(rng), 300 + 200 * u(rng));
    const Eigen::Vector4d tau_model(30 * u(rng), 30 * u(rng), 80 * u(rng), 80 * u(rng));
    // Eq. 10 actuated rows: tau = M_a udot + h_a - J_ca' f_c.
    const Eigen::Vector4d tau_meas = tau_model - J_T * f;
    ContactForceEstimator est(s);
    const ContactForceEstimate& e = est.update(J_T, tau_meas, tau_model, 1e-3);
    // Backward-stable SVD solve: error <= kappa * eps * |f| ~ 20 * 2e-16 * 500 ~ 2e-12 N; 1e-9 N margin.
    EXPECT_LT((e.f_c - f).norm(), 1e-9) << trial;
  }
}

TEST(ContactForceEstimator, DampedSolutionMatchesNormalEquationsAndTheBound) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix4d J_T = random_leg_jacobian_T(rng);
    const Eigen::Vector4d f(20 * u(rng), 100 * u(rng), 100 * u(rng), 300 + 200 * u(rng));
    const Eigen::Vector4d b = J_T * f;
    const double ratio = 1e-3;
    Eigen::Vector4d f_svd;
    damped_solve(J_T, b, ratio, f_svd);
    // Second method: Tikhonov normal equations (J J' + lambda^2 I) f = J b, J = J_T'.
    const double smax = Eigen::JacobiSVD<Eigen::Matrix4d>(J_T).singularValues()(0);
    const double lambda = ratio * smax;
    const Eigen::Matrix4d N = J_T.transpose() * J_T + lambda * lambda * Eigen::Matrix4d::Identity();
    const Eigen::Vector4d f_ne = N.ldlt().solve(J_T.transpose() * b);
    // Normal equations square the condition number (kappa^2 = 400): ~400 * eps * |f| ~ 5e-11.
    EXPECT_LT((f_svd - f_ne).norm(), 1e-8) << trial;
    // Damping bias: each component along a singular direction shrinks by lambda^2 / (s_i^2 + lambda^2)
    // <= (ratio * kappa)^2 = 4e-4 relative.
    EXPECT_LT((f_svd - f).norm(), 4e-4 * f.norm() + 1e-9) << trial;
  }
}

TEST(ContactForceEstimator, SingularLegGivesBoundedEstimate) {
  // Stretched knee: a force along the leg produces no joint torque -> a zero singular value.
  Eigen::Matrix4d J_T = Eigen::Matrix4d::Identity();
  J_T(3, 3) = 0.0;
  const Eigen::Vector4d b(1.0, 2.0, 3.0, 4.0);  // inconsistent in the unobservable direction
  ContactForceEstimator est;
  const ContactForceEstimate& e = est.update(J_T, Eigen::Vector4d::Zero(), b, 1e-3);
  EXPECT_EQ(e.status, EstimatorStatus::kInitialized);
  EXPECT_TRUE(e.f_c.allFinite());
  // The unobservable component is set to 0 (minimum norm), the others are recovered to the damping bias.
  EXPECT_EQ(e.f_c(3), 0.0);
  EXPECT_LT((e.f_c.head<3>() - b.head<3>()).norm(), 1e-5);
  EXPECT_EQ(e.sigma_min, 0.0);
}

TEST(ContactForceEstimator, HysteresisFlagAndEvents) {
  ContactForceSettings s;  // on at 80 N, off at 40 N
  s.damping_ratio = 0.0;   // exact forces, so the thresholds are hit exactly
  ContactForceEstimator est(s);
  const Eigen::Matrix4d J_T = Eigen::Matrix4d::Identity();
  auto feed = [&](double fz) {
    // tau_model - tau_meas = J' f  with f = [0, 0, 0, fz].
    return est.update(J_T, Eigen::Vector4d::Zero(), Eigen::Vector4d(0, 0, 0, fz), 1e-3);
  };
  EXPECT_FALSE(feed(0.0).in_contact);
  EXPECT_FALSE(feed(79.0).in_contact);           // below on: stays off
  EXPECT_DOUBLE_EQ(est.estimate().probability, 39.0 / 40.0);
  ContactForceEstimate e = feed(80.0);           // reaches on
  EXPECT_TRUE(e.in_contact);
  EXPECT_TRUE(e.touchdown);
  EXPECT_FALSE(feed(200.0).touchdown);           // event only once
  for (double fz : {60.0, 45.0, 70.0, 41.0}) {   // chatter inside the band: no toggling
    e = feed(fz);
    EXPECT_TRUE(e.in_contact) << fz;
    EXPECT_FALSE(e.liftoff) << fz;
  }
  e = feed(40.0);                                // reaches off
  EXPECT_FALSE(e.in_contact);
  EXPECT_TRUE(e.liftoff);
  EXPECT_FALSE(feed(60.0).in_contact);           // inside the band from below: stays off
  EXPECT_DOUBLE_EQ(est.estimate().probability, 0.5);
}

TEST(ContactForceEstimator, LowPassStepResponse) {
  ContactForceSettings s;
  s.filter_time_constant_s = 0.01;
  s.damping_ratio = 0.0;
  ContactForceEstimator est(s);
  const Eigen::Matrix4d J_T = Eigen::Matrix4d::Identity();
  est.update(J_T, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), 1e-3);  // starts at 0
  for (int k = 0; k < 10; ++k) est.update(J_T, Eigen::Vector4d::Zero(), Eigen::Vector4d(0, 0, 0, 100), 1e-3);
  // Exact discretisation: after t = tau the step response is 1 - e^-1 (to rounding).
  EXPECT_NEAR(est.estimate().f_c(3), 100.0 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(ContactForceEstimator, BadInputKeepsPreviousEstimate) {
  ContactForceSettings s;
  s.damping_ratio = 0.0;
  ContactForceEstimator est(s);
  const Eigen::Matrix4d J_T = Eigen::Matrix4d::Identity();
  est.update(J_T, Eigen::Vector4d::Zero(), Eigen::Vector4d(0, 0, 0, 300), 1e-3);
  Eigen::Vector4d tau_nan = Eigen::Vector4d::Zero();
  tau_nan(2) = std::nan("");
  const ContactForceEstimate& e = est.update(J_T, tau_nan, Eigen::Vector4d::Zero(), 1e-3);
  EXPECT_EQ(e.status, EstimatorStatus::kBadInput);
  EXPECT_EQ(e.f_c(3), 300.0);
  EXPECT_TRUE(e.in_contact);
  EXPECT_EQ(est.bad_input_count(), 1u);
}

TEST(ContactForceEstimator, SettingsValidationNamesTheField) {
  ContactForceSettings s;
  s.contact_off_N = 100.0;  // above contact_on_N
  expect_invalid_setting([&] { ContactForceEstimator f(s); }, "contact_off_N");
}

}  // namespace
}  // namespace strider::estimation::test
