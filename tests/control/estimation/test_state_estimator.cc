#include "control/estimation/contact_force_estimator.h"
#include "control/estimation/state_estimator.h"
#include "synthetic_walk.h"
#include "tests/support/alloc_counter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace strider::estimation::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Warm the estimator up on the walk so that every code path (stance, swing) is exercised.
void warm_up(StateEstimator& est, const SyntheticWalk& walk, SensorSynth& sensors, int ticks) {
  for (int k = 0; k < ticks; ++k) {
    const double t = k * 1e-3;
    const Truth x = walk.truth(t);
    est.update(sensors.imu(x, t), sensors.feet(x), 1e-3);
  }
}

TEST(StateEstimator, OrientationPassesThroughToTheState) {
  StateEstimatorSettings s;
  s.orientation.kp_per_s = 0.0;  // passthrough
  StateEstimator est(s);
  ImuSample imu;
  imu.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  imu.gyro_B_radps = {0.1, 0.2, 0.3};
  imu.f_B_mps2 = {0.0, 0.0, 9.81};
  FeetKinematics feet;
  feet[0] = {{0.0, 0.1, -0.75}, Eigen::Vector3d::Zero(), 1.0};
  feet[1] = {{0.0, -0.1, -0.75}, Eigen::Vector3d::Zero(), 1.0};
  EXPECT_EQ(est.update(imu, feet, 1e-3), EstimatorStatus::kInitialized);
  EXPECT_EQ(est.update(imu, feet, 1e-3), EstimatorStatus::kOk);
  const BaseState& st = est.state();
  EXPECT_TRUE(st.valid);
  // Passthrough and ZYX angles of the same rotation: rounding only.
  EXPECT_LT(Eigen::AngleAxisd(st.quat_WB.conjugate() * imu.quat_WB).angle(), 1e-12);
  EXPECT_LT((st.rpy_rad - Eigen::Vector3d(0.3, -0.2, 0.1)).norm(), 1e-12);
  EXPECT_LT((st.w_WB_W - st.R_WB * imu.gyro_B_radps).norm(), 1e-12);
  // Initialised with both feet on the ground: base height is minus the feet's world z.
  EXPECT_NEAR(st.p_WB.z(), -(st.R_WB * feet[0].p_BF_B).z() * 0.5 - (st.R_WB * feet[1].p_BF_B).z() * 0.5, 1e-3);
}

TEST(StateEstimator, NaNInputReturnsStatusThenResetsAndRecovers) {
  const SyntheticWalk walk;
  SensorSynth sensors(SensorNoise{}, 21);
  StateEstimator est;
  warm_up(est, walk, sensors, 1000);
  const BaseState before = est.state();

  // A single NaN sample: skipped, state untouched.
  const Truth x = walk.truth(1.0);
  ImuSample imu = sensors.imu(x, 1.0);
  imu.f_B_mps2.y() = kNaN;
  EXPECT_EQ(est.update(imu, sensors.feet(x), 1e-3), EstimatorStatus::kBadInput);
  EXPECT_EQ(est.state().p_WB, before.p_WB);
  FeetKinematics feet_nan = sensors.feet(x);
  feet_nan[1].v_BF_B.x() = kNaN;
  EXPECT_EQ(est.update(sensors.imu(x, 1.0), feet_nan, 1e-3), EstimatorStatus::kBadInput);
  EXPECT_EQ(est.base_filter().bad_input_count(), 2u);

  // A lasting fault: after max_consecutive_bad_inputs ticks the base filter resets.
  int resets = 0, k = 0;
  for (; k < 50 && resets == 0; ++k) resets += est.update(imu, sensors.feet(x), 1e-3) == EstimatorStatus::kReset;
  EXPECT_EQ(resets, 1);
  EXPECT_EQ(est.base_filter().reset_count(), 1u);
  EXPECT_FALSE(est.state().valid);

  // Valid data again: re-initialised from the feet, then tracking.
  bool reinit = false;
  for (int j = 0; j < 2000; ++j) {
    const double t = 1.0 + j * 1e-3;
    const Truth y = walk.truth(t);
    const EstimatorStatus s = est.update(sensors.imu(y, t), sensors.feet(y), 1e-3);
    reinit |= s == EstimatorStatus::kInitialized;
    ASSERT_TRUE(est.state().p_WB.allFinite());
  }
  EXPECT_TRUE(reinit);
  EXPECT_TRUE(est.state().valid);
  // Re-initialised at rest (v = 0) while walking at 1 m/s: converged again within 2 s to the
  // same budget as the convergence test.
  EXPECT_LT((est.state().v_WB_W - walk.truth(2.999).v_WB_W).norm(), 0.1);
}

TEST(StateEstimator, OutOfRangeInputIsRejected) {
  const SyntheticWalk walk;
  SensorSynth sensors(SensorNoise{}, 22);
  StateEstimator est;
  warm_up(est, walk, sensors, 500);
  const Truth x = walk.truth(0.5);
  ImuSample imu = sensors.imu(x, 0.5);
  imu.f_B_mps2 = Eigen::Vector3d::Constant(1.7e308);  // finite, but would overflow inside the filter
  EXPECT_EQ(est.update(imu, sensors.feet(x), 1e-3), EstimatorStatus::kBadInput);
  FeetKinematics feet = sensors.feet(x);
  feet[0].p_BF_B = {0.0, 0.0, -5.0};  // no leg is 5 m long
  EXPECT_EQ(est.update(sensors.imu(x, 0.5), feet, 1e-3), EstimatorStatus::kBadInput);
  EXPECT_EQ(est.base_filter().bad_input_count(), 2u);
  EXPECT_EQ(est.update(sensors.imu(x, 0.5), sensors.feet(x), 1e-3), EstimatorStatus::kOk);
}

TEST(StateEstimator, NumericalOverflowIsCaughtAndCounted) {
  // A finite but absurd setting: the swing-foot process noise squared overflows to inf, so the first
  // prediction with a swing foot makes P non-finite. The guard must restore a finite state.
  StateEstimatorSettings s;
  s.base.foot_swing_rw_mps_rtHz = 1e200;
  StateEstimator est(s);
  const SyntheticWalk walk;  // foot 0 swings from t = 0
  SensorSynth sensors(SensorNoise{}, 24);
  const Truth x0 = walk.truth(0.0), x1 = walk.truth(0.001);
  ASSERT_EQ(est.update(sensors.imu(x0, 0.0), sensors.feet(x0), 1e-3), EstimatorStatus::kInitialized);
  const Eigen::Vector3d p0 = est.state().p_WB;
  EXPECT_EQ(est.update(sensors.imu(x1, 0.001), sensors.feet(x1), 1e-3), EstimatorStatus::kReset);
  EXPECT_EQ(est.base_filter().reset_count(), 1u);
  EXPECT_EQ(est.state().p_WB, p0);  // the last finite state
  EXPECT_TRUE(est.base_filter().P().allFinite());
}

TEST(StateEstimator, UpdateDoesNotAllocate) {
  const SyntheticWalk walk;
  SensorSynth sensors(SensorNoise{}, 23);
  StateEstimator est;
  ContactForceEstimator contact;
  warm_up(est, walk, sensors, 100);
  // Precompute the inputs so the guard counts only the estimator.
  std::vector<ImuSample> imus;
  std::vector<FeetKinematics> feet;
  for (int k = 100; k < 700; ++k) {  // spans swing, stance and double support of both feet
    const double t = k * 1e-3;
    imus.push_back(sensors.imu(walk.truth(t), t));
    feet.push_back(sensors.feet(walk.truth(t)));
  }
  ImuSample bad = imus[0];
  bad.f_B_mps2.x() = kNaN;
  const Eigen::Matrix4d J_T = Eigen::Matrix4d::Identity() * 0.5;
  strider::test::AllocationGuard guard;
  for (std::size_t k = 0; k < imus.size(); ++k) {
    est.update(imus[k], feet[k], 1e-3);
    contact.update(J_T, Eigen::Vector4d::Constant(1.0), Eigen::Vector4d::Constant(50.0), 1e-3);
  }
  est.update(bad, feet[0], 1e-3);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace strider::estimation::test
