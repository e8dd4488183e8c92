// Roll/pitch/yaw integral of the posture task: integrates the error per axis, clamps each
// component's feedforward to max_wdot_radps2, is off at zero gain, resets, and allocates nothing.
#include "control/controller/posture_integral.h"
#include "tests/support/alloc_counter.h"

#include <gtest/gtest.h>

namespace strider::controller {
namespace {

TEST(PostureIntegral, IntegratesTheErrorPerAxis) {
  PostureIntegralSettings s;
  s.ki_per_s3 = {10.0, 40.0, 5.0};
  s.max_wdot_radps2 = 100.0;
  PostureIntegral pi;
  EXPECT_TRUE(pi.active(s));
  test::AllocationGuard guard;
  for (int k = 0; k < 500; ++k) pi.update(s, Eigen::Vector3d(0.02, -0.05, 0.1), 0.002);  // 1 s
  EXPECT_EQ(guard.count(), 0u);
  const Eigen::Vector3d w = pi.wdot_H(s);
  EXPECT_NEAR(w.x(), 10.0 * 0.02 * 1.0, 1e-9);   // ki * e * t
  EXPECT_NEAR(w.y(), 40.0 * -0.05 * 1.0, 1e-9);
  EXPECT_NEAR(w.z(), 5.0 * 0.1 * 1.0, 1e-9);
  pi.reset();
  EXPECT_EQ(pi.wdot_H(s), Eigen::Vector3d::Zero());
}

TEST(PostureIntegral, FeedforwardIsClampedPerAxisAndRecoversAtOnce) {
  PostureIntegralSettings s;
  s.ki_per_s3 = {20.0, 20.0, 20.0};
  s.max_wdot_radps2 = 1.5;
  PostureIntegral pi;
  for (int k = 0; k < 5000; ++k) pi.update(s, Eigen::Vector3d(0.1, 0.001, -0.1), 0.002);  // 10 s
  EXPECT_NEAR(pi.wdot_H(s).x(), 1.5, 1e-12);        // clamped
  EXPECT_NEAR(pi.wdot_H(s).y(), 20.0 * 0.001 * 10.0, 1e-9);  // 0.2, inside the clamp
  EXPECT_NEAR(pi.wdot_H(s).z(), -1.5, 1e-12);
  // Anti wind-up: a reversed error unwinds from the clamp, not from the unclamped sum.
  pi.update(s, Eigen::Vector3d(-0.1, 0.0, 0.0), 0.002);
  EXPECT_NEAR(pi.wdot_H(s).x(), 1.5 - 20.0 * 0.1 * 0.002, 1e-12);
}

TEST(PostureIntegral, ZeroGainIsOffAndHoldsNothing) {
  PostureIntegralSettings s;  // default: off
  PostureIntegral pi;
  EXPECT_FALSE(pi.active(s));
  s.ki_per_s3 = {0.0, 30.0, 0.0};  // pitch only
  EXPECT_TRUE(pi.active(s));
  for (int k = 0; k < 100; ++k) pi.update(s, Eigen::Vector3d(0.3, 0.01, 0.2), 0.002);
  EXPECT_EQ(pi.wdot_H(s).x(), 0.0);
  EXPECT_EQ(pi.wdot_H(s).z(), 0.0);
  EXPECT_NEAR(pi.wdot_H(s).y(), 30.0 * 0.01 * 0.2, 1e-9);
}

}  // namespace
}  // namespace strider::controller
