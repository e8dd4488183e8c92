#include "control/estimation/orientation_filter.h"
#include "synthetic_walk.h"

#include "expect_invalid_setting.h"

#include <gtest/gtest.h>

#include <cmath>

namespace strider::estimation::test {
namespace {

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.conjugate() * b).angle();
}

TEST(OrientationFilter, PassthroughReturnsImuQuaternionAndRawGyro) {
  OrientationFilterSettings s;
  s.kp_per_s = 0.0;
  OrientationFilter f(s);
  const SyntheticWalk walk;
  SensorSynth sensors(SensorNoise{}, 11);
  for (int k = 0; k < 500; ++k) {
    const double t = k * 1e-3;
    const ImuSample imu = sensors.imu(walk.truth(t), t);
    ASSERT_NE(f.update(imu, 1e-3), EstimatorStatus::kBadInput);
    // Passthrough is an identity up to normalisation (rounding ~1e-16).
    EXPECT_LT(angle_between(f.quat_WB(), imu.quat_WB.normalized()), 1e-9);
    EXPECT_EQ(f.w_WB_B(), imu.gyro_B_radps);
  }
}

// Complementary filter on a walking trajectory with MEMS noise, bias and heading drift.
TEST(OrientationFilter, FiltersQuaternionNoiseAndLearnsGyroBias) {
  OrientationFilter f;  // defaults
  const SyntheticWalk walk;
  const SensorNoise noise;
  SensorSynth sensors(noise, 12);
  const double dt = 1e-3;
  double sum_err_filter = 0.0, sum_err_imu = 0.0, sum_w_err = 0.0;
  int n = 0;
  const int steps = 60000;  // 60 s: the bias loop settles in ~8 s (critically damped, 2 / kp time constant)
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const Truth x = walk.truth(t);
    const ImuSample imu = sensors.imu(x, t);
    ASSERT_NE(f.update(imu, dt), EstimatorStatus::kBadInput);
    if (t < 30.0) continue;
    // The reference is the drifting AHRS frame: yaw drift is unobservable and passes through.
    const Eigen::Quaterniond ref = sensors.drifted(x, t);
    sum_err_filter += std::pow(angle_between(f.quat_WB(), ref), 2);
    sum_err_imu += std::pow(angle_between(imu.quat_WB, ref), 2);
    // w_WB_W lives in the same drifting frame.
    sum_w_err += (f.w_WB_W() - ref * (x.R_WB.transpose() * x.w_WB_W)).squaredNorm();
    ++n;
  }
  const double rms_filter = std::sqrt(sum_err_filter / n), rms_imu = std::sqrt(sum_err_imu / n);
  // The IMU's own attitude noise is sqrt(3) * 3.5 mrad ~ 6 mrad RMS. The filter passes it only below
  // kp/(2 pi) ~ 0.16 Hz, i.e. a fraction sqrt(kp dt / 2) ~ 2 % of white noise, plus gyro-noise random walk
  // and residual bias effects of < 1 mrad: require at least a 3x improvement (observed ~10x).
  EXPECT_LT(rms_filter, rms_imu / 3.0) << rms_filter << " vs " << rms_imu;
  // Bias: the drifting reference adds its yaw rate (2.9e-4 rad/s) to the z estimate, the quaternion and
  // gyro noise through the bias loop leave ~3e-4 RMS: 1e-3 rad/s is an eighth of the true bias.
  EXPECT_LT((f.gyro_bias_B() - noise.gyro_bias_B).cwiseAbs().maxCoeff(), 1e-3) << f.gyro_bias_B().transpose();
  // w_WB_W error: per-axis gyro noise 5 mrad/s (8.7 mrad/s as a 3-vector) plus the residual bias.
  EXPECT_LT(std::sqrt(sum_w_err / n), 0.0087 + 1.5e-3);
}

TEST(OrientationFilter, RejectsBadInputWithoutTouchingState) {
  OrientationFilter f;
  ImuSample good;
  good.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  ASSERT_EQ(f.update(good, 1e-3), EstimatorStatus::kInitialized);
  const Eigen::Quaterniond before = f.quat_WB();
  ImuSample bad = good;
  bad.gyro_B_radps.x() = std::nan("");
  EXPECT_EQ(f.update(bad, 1e-3), EstimatorStatus::kBadInput);
  bad = good;
  bad.quat_WB.coeffs().setZero();
  EXPECT_EQ(f.update(bad, 1e-3), EstimatorStatus::kBadInput);
  EXPECT_EQ(f.update(good, -1e-3), EstimatorStatus::kBadInput);
  EXPECT_EQ(f.bad_input_count(), 3u);
  EXPECT_EQ(f.quat_WB().coeffs(), before.coeffs());
  EXPECT_EQ(f.update(good, 1e-3), EstimatorStatus::kOk);
}

TEST(OrientationFilter, SettingsValidationNamesTheField) {
  OrientationFilterSettings s;
  s.ki_per_s2 = -1.0;
  expect_invalid_setting([&] { OrientationFilter f(s); }, "ki_per_s2");
}

}  // namespace
}  // namespace strider::estimation::test
