// Bezier swing trajectory (eq. 18): endpoints, the exact apex, derivatives against finite
// differences, C1-continuous replanning that still lands on the new target.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "control/gait/swing_trajectory.h"
#include "tests/support/alloc_counter.h"

namespace strider::gait {
namespace {

const Eigen::Vector3d kP0(0.10, 0.12, 0.0), kPd(0.45, 0.08, 0.0);

TEST(SwingTrajectory, EndpointsAndControlPoints) {
  SwingTrajectory sw;
  sw.start(kP0, kPd, 0.25);
  EXPECT_LT((sw.evaluate(0.0).p_W - kP0).norm(), 1e-15);
  EXPECT_LT((sw.evaluate(1.0).p_W - kPd).norm(), 1e-15);
  EXPECT_LT((sw.p1() - Eigen::Vector3d(0.275, 0.10, 0.15)).norm(), 1e-15);
  EXPECT_LT((sw.p2() - Eigen::Vector3d(0.45, 0.08, 0.15)).norm(), 1e-15);
}

TEST(SwingTrajectory, ApexIsThreeQuartersOfStepHeightAtMidSwing) {
  // z(m) = z0 + 3 m (1-m) H for p_d_z = p0_z: maximum 0.75 H at m = 1/2 (exact).
  SwingTrajectory sw;
  sw.start(kP0, kPd, 0.25);
  double best = -1.0, m_best = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double m = k / 1000.0, z = sw.evaluate(m).p_W.z();
    if (z > best) best = z, m_best = m;
  }
  EXPECT_NEAR(best, 0.75 * 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(m_best, 0.5);
  EXPECT_NEAR(sw.evaluate(0.5).v_W.z(), 0.0, 1e-14);
}

TEST(SwingTrajectory, DerivativesMatchFiniteDifferencesInTime) {
  const double T = 0.25;
  SwingTrajectory sw;
  sw.start(kP0, Eigen::Vector3d(0.45, 0.08, -0.01), T);
  const double h = 1e-6;  // in time; central differences, error O(h^2) + rounding 1e-16/h
  for (double m : {0.05, 0.3, 0.5, 0.77, 0.95}) {
    const double t = m * T;
    const SwingPoint p = sw.evaluate(m), pp = sw.evaluate((t + h) / T), pm = sw.evaluate((t - h) / T);
    EXPECT_LT((p.v_W - (pp.p_W - pm.p_W) / (2 * h)).norm(), 1e-7) << m;
    EXPECT_LT((p.a_W - (pp.v_W - pm.v_W) / (2 * h)).norm(), 1e-5) << m;
  }
}

TEST(SwingTrajectory, TouchdownSpeedBoundLowersOnlyP2) {
  // The paper's p2 lands at 3 (p2_z - p_d_z) / T = 3 x 0.16 / 0.25 = 1.92 m/s (target 1 cm down).
  const Eigen::Vector3d pd = kPd - Eigen::Vector3d(0.0, 0.0, 0.01);
  const double T = 0.25;
  SwingTrajectory paper;
  paper.start(kP0, pd, T);
  EXPECT_NEAR(paper.evaluate(1.0).v_W.z(), -3.0 * 0.16 / T, 1e-12);
  SwingSettings s;
  s.touchdown_speed_mps = 0.4;
  SwingTrajectory soft(s);
  soft.start(kP0, pd, T);
  // Landing velocity: vertical -0.4 m/s (finite difference of the position too), horizontal 0.
  const double h = 1e-6;
  const double vz_fd = (soft.evaluate(1.0).p_W.z() - soft.evaluate(1.0 - h).p_W.z()) / (h * T);
  EXPECT_NEAR(soft.evaluate(1.0).v_W.z(), -0.4, 1e-12);
  EXPECT_NEAR(vz_fd, -0.4, 1e-5);
  EXPECT_LT(soft.evaluate(1.0).v_W.head<2>().norm(), 1e-12);
  EXPECT_LT((soft.evaluate(1.0).p_W - pd).norm(), 1e-15);
  // p0, p1 as the paper; p2 keeps its x-y and is lowered to p_d_z + v T / 3.
  EXPECT_LT((soft.p1() - paper.p1()).norm(), 1e-15);
  EXPECT_LT((soft.p2().head<2>() - paper.p2().head<2>()).norm(), 1e-15);
  EXPECT_NEAR(soft.p2().z(), pd.z() + 0.4 * T / 3.0, 1e-15);
  // A bound above the paper's own landing speed changes nothing.
  s.touchdown_speed_mps = 5.0;
  SwingTrajectory loose(s);
  loose.start(kP0, pd, T);
  EXPECT_LT((loose.p2() - paper.p2()).norm(), 1e-15);
}

TEST(SwingTrajectory, StartAtRestGivesSmoothStepInXyAndKeepsZ) {
  // With p1_xy = p0_xy the x-y part is p0 + D (3m^2 - 2m^3): zero velocity at both ends, peak
  // 1.5 D / T at m = 1/2, acceleration 6 D / T^2 at lift-off. The paper's p1 starts at 1.5 D / T.
  const double T = 0.2;
  const Eigen::Vector2d D = (kPd - kP0).head<2>();
  SwingTrajectory paper;
  paper.start(kP0, kPd, T);
  EXPECT_LT((paper.evaluate(0.0).v_W.head<2>() - 1.5 * D / T).norm(), 1e-12);
  SwingSettings s;
  s.start_at_rest = true;
  SwingTrajectory rest(s);
  rest.start(kP0, kPd, T);
  EXPECT_LT((rest.p1() - Eigen::Vector3d(kP0.x(), kP0.y(), 0.15)).norm(), 1e-15);
  EXPECT_LT((rest.p2() - paper.p2()).norm(), 1e-15);
  EXPECT_LT(rest.evaluate(0.0).v_W.head<2>().norm(), 1e-15);
  EXPECT_LT(rest.evaluate(1.0).v_W.head<2>().norm(), 1e-12);
  EXPECT_LT((rest.evaluate(1.0).p_W - kPd).norm(), 1e-15);
  EXPECT_LT((rest.evaluate(0.5).v_W.head<2>() - 1.5 * D / T).norm(), 1e-12);
  EXPECT_LT((rest.evaluate(0.0).a_W.head<2>() - 6.0 * D / (T * T)).norm(), 1e-10);
  for (double m : {0.1, 0.37, 0.5, 0.8}) {
    const double smooth = 3.0 * m * m - 2.0 * m * m * m;
    EXPECT_LT((rest.evaluate(m).p_W.head<2>() - (kP0.head<2>() + smooth * D)).norm(), 1e-15) << m;
    // z is untouched by the option.
    EXPECT_NEAR(rest.evaluate(m).p_W.z(), paper.evaluate(m).p_W.z(), 1e-15) << m;
  }
  // The x-y speed never exceeds its mid-swing peak.
  for (int k = 0; k <= 100; ++k)
    EXPECT_LE(rest.evaluate(k / 100.0).v_W.head<2>().norm(), 1.5 * D.norm() / T + 1e-12) << k;
}

TEST(SwingTrajectory, ReplanKeepsPositionAndVelocityContinuousAndLandsOnTheNewTarget) {
  const double T = 0.25;
  SwingTrajectory sw;
  sw.start(kP0, kPd, T);
  const double m_r = 0.4;
  const SwingPoint before = sw.evaluate(m_r);
  const Eigen::Vector3d new_target(0.55, 0.02, -0.01);
  ASSERT_TRUE(sw.replan(new_target, m_r));
  const SwingPoint after = sw.evaluate(m_r);
  EXPECT_LT((after.p_W - before.p_W).norm(), 1e-14);
  EXPECT_LT((after.v_W - before.v_W).norm(), 1e-12);
  EXPECT_LT((sw.evaluate(1.0).p_W - new_target).norm(), 1e-14);
  // Derivatives stay consistent after the replan (FD check on the corrected curve).
  const double h = 1e-6;
  for (double m : {0.5, 0.8}) {
    const double t = m * T;
    const SwingPoint p = sw.evaluate(m), pp = sw.evaluate((t + h) / T), pm = sw.evaluate((t - h) / T);
    EXPECT_LT((p.v_W - (pp.p_W - pm.p_W) / (2 * h)).norm(), 1e-7) << m;
    EXPECT_LT((p.a_W - (pp.v_W - pm.v_W) / (2 * h)).norm(), 1e-5) << m;
  }
  // A second replan composes: still continuous, still lands.
  const SwingPoint b2 = sw.evaluate(0.6);
  ASSERT_TRUE(sw.replan(Eigen::Vector3d(0.50, 0.05, -0.01), 0.6));
  EXPECT_LT((sw.evaluate(0.6).p_W - b2.p_W).norm(), 1e-14);
  EXPECT_LT((sw.evaluate(0.6).v_W - b2.v_W).norm(), 1e-12);
  EXPECT_LT((sw.evaluate(1.0).p_W - Eigen::Vector3d(0.50, 0.05, -0.01)).norm(), 1e-14);
  // Frozen near touchdown.
  EXPECT_FALSE(sw.replan(Eigen::Vector3d::Zero(), 0.95));
}

TEST(SwingTrajectory, XyEndPhaseRunsTheHorizontalPartOnItsOwnClock) {
  const double T = 0.2, e = 0.8;
  const Eigen::Vector3d pd(0.45, 0.08, -0.01);
  SwingTrajectory one;
  one.start(kP0, pd, T);
  SwingSettings s;
  s.xy_end_phase = e;
  SwingTrajectory fast(s);
  fast.start(kP0, pd, T);
  for (double m : {0.0, 0.2, 0.5, 0.79}) {
    const SwingPoint a = fast.evaluate(m), b = one.evaluate(m / e);
    // x-y: the one-clock curve at m / e, its velocity 1/e and acceleration 1/e^2 times faster.
    EXPECT_LT((a.p_W.head<2>() - b.p_W.head<2>()).norm(), 1e-15) << m;
    EXPECT_LT((a.v_W.head<2>() - b.v_W.head<2>() / e).norm(), 1e-12) << m;
    EXPECT_LT((a.a_W.head<2>() - b.a_W.head<2>() / (e * e)).norm(), 1e-9) << m;
    // z: unchanged.
    EXPECT_EQ(a.p_W.z(), one.evaluate(m).p_W.z()) << m;
  }
  // From m = e on the foot is over the target and only descends.
  for (double m : {0.8, 0.9, 1.0}) {
    const SwingPoint a = fast.evaluate(m);
    EXPECT_LT((a.p_W.head<2>() - pd.head<2>()).norm(), 1e-15) << m;
    EXPECT_EQ(a.v_W.head<2>().norm(), 0.0) << m;
    EXPECT_EQ(a.a_W.head<2>().norm(), 0.0) << m;
  }
  EXPECT_LT((fast.evaluate(1.0).p_W - pd).norm(), 1e-15);
  // Derivatives against finite differences in time on both sides of e.
  const double h = 1e-6;
  for (double m : {0.1, 0.45, 0.7, 0.9}) {
    const double t = m * T;
    const SwingPoint p = fast.evaluate(m), pp = fast.evaluate((t + h) / T), pm = fast.evaluate((t - h) / T);
    EXPECT_LT((p.v_W - (pp.p_W - pm.p_W) / (2 * h)).norm(), 1e-6) << m;
    EXPECT_LT((p.a_W - (pp.v_W - pm.v_W) / (2 * h)).norm(), 1e-4) << m;
  }
  // Replanning stays C1 and lands on the new target at m = e.
  const double m_r = 0.3;
  const SwingPoint before = fast.evaluate(m_r);
  const Eigen::Vector3d target(0.55, 0.02, -0.02);
  ASSERT_TRUE(fast.replan(target, m_r));
  EXPECT_LT((fast.evaluate(m_r).p_W - before.p_W).norm(), 1e-14);
  EXPECT_LT((fast.evaluate(m_r).v_W - before.v_W).norm(), 1e-11);
  EXPECT_LT((fast.evaluate(e).p_W.head<2>() - target.head<2>()).norm(), 1e-14);
  EXPECT_LT((fast.evaluate(1.0).p_W - target).norm(), 1e-14);
  for (double m : {0.5, 0.85}) {
    const double t = m * T;
    const SwingPoint p = fast.evaluate(m), pp = fast.evaluate((t + h) / T), pm = fast.evaluate((t - h) / T);
    EXPECT_LT((p.v_W - (pp.p_W - pm.p_W) / (2 * h)).norm(), 1e-6) << m;
    EXPECT_LT((p.a_W - (pp.v_W - pm.v_W) / (2 * h)).norm(), 1e-4) << m;
  }
  // Frozen once the x-y part reaches replan_freeze_phase of its own phase: m = 0.9 e.
  EXPECT_FALSE(fast.replan(Eigen::Vector3d::Zero(), 0.9 * e + 1e-9));
  EXPECT_TRUE(fast.replan(target, 0.9 * e - 1e-3));
  // Out of range.
  s.xy_end_phase = 0.0;
  EXPECT_THROW(SwingTrajectory{s}, std::invalid_argument);
  s.xy_end_phase = 1.1;
  EXPECT_THROW(SwingTrajectory{s}, std::invalid_argument);
}

TEST(SwingTrajectory, LateExtensionMovesDownAndEvaluateDoesNotAllocate) {
  SwingTrajectory sw;
  sw.start(kP0, kPd, 0.25);
  test::AllocationGuard guard;
  const SwingPoint late = sw.evaluate_late(0.05);
  sw.replan(kPd + Eigen::Vector3d(0.01, 0, 0), 0.3);
  const SwingPoint mid = sw.evaluate(0.5);
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_NEAR(late.p_W.z(), kPd.z() - 0.3 * 0.05, 1e-15);
  EXPECT_LT(late.v_W.z(), 0.0);
  EXPECT_GT(mid.p_W.z(), 0.1);
}

}  // namespace
}  // namespace strider::gait
