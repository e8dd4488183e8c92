#include "control/estimation/base_kalman_filter.h"
#include "estimator_run.h"

#include "expect_invalid_setting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace strider::estimation::test {
namespace {

TEST(BaseKalmanFilter, StandingConvergesFromWrongVelocityAndHeight) {
  WalkParams wp;
  wp.walking = false;  // feet fixed, base sways and bobs at the gait frequencies
  StateEstimator est;
  RunOptions o;
  o.duration_s = 5.0;
  o.settle_s = 0.5;
  o.p_offset = {0.0, 0.0, 0.05};   // 5 cm too high
  o.v_offset = {0.5, -0.3, 0.2};   // well off
  const RunStats st = run_estimator(est, SyntheticWalk(wp), SensorNoise{}, o);
  std::printf("standing: v_rms %.4f z_rms %.4f\n", st.v_rms_mps, st.z_rms_m);
  // Velocity is measured directly through two stance legs (sigma 0.05 m/s per sample at 1 kHz)
  // and propagated with the IMU: the steady-state std is ~sqrt(sigma_v * q_a^0.5 * dt^0.5) ~ 0.02 m/s.
  EXPECT_LT(st.v_rms_mps, 0.05);
  // Height: feet anchored to z = 0 with 2 cm per sample at 1 kHz, kinematics 2 mm: mm-level.
  EXPECT_LT(st.z_rms_m, 0.01);
  EXPECT_EQ(st.non_ok_ticks, 0);
}

TEST(BaseKalmanFilter, WalkingHasNoVelocityDriftAndBoundedPositionDrift) {
  const SyntheticWalk walk;  // 1 m/s, alternating single support, 0.25 s swings
  const SensorNoise noise;
  StateEstimator est;
  RunOptions o;
  o.duration_s = 20.0;
  const RunStats st = run_estimator(est, walk, noise, o);
  std::printf("walking: v_rms %.4f v_mean %.4f %.4f %.4f z_rms %.4f p_err %.4f %.4f %.4f xy_max %.4f\n",
              st.v_rms_mps, st.v_mean_err.x(), st.v_mean_err.y(), st.v_mean_err.z(), st.z_rms_m,
              st.p_err_final.x(), st.p_err_final.y(), st.p_err_final.z(), st.p_xy_err_max_m);
  EXPECT_LT(st.v_rms_mps, 0.05);
  // No drift: the mean velocity error over 19 s. The AHRS heading drift (1 deg/min) rotates the
  // estimated velocity by at most 5.8 mrad x 1 m/s = 6 mm/s at the end (3 mm/s on average).
  EXPECT_LT(st.v_mean_err.head<2>().norm(), 0.01);
  EXPECT_LT(std::abs(st.v_mean_err.z()), 0.005);
  // x-y is only dead-reckoned: the heading drift alone gives 0.5 * 2.9e-4 rad/s * 20^2 s^2 * 1 m/s
  // = 0.058 m of lateral error by the end; the foot-handover noise adds a random walk of about
  // sigma_kin / sqrt(samples per stance) per step, ~1 mm x sqrt(67 steps) ~ 1 cm, and the gyro bias
  // before the orientation filter has learnt it (~8 s) biases the leg velocity by bias x leg length,
  // 0.008 rad/s x 0.75 m x ~3 s ~ 2 cm. Sum ~0.09 m: bound 0.1 m (observed ~0.06 m).
  EXPECT_LT(st.p_xy_err_max_m, 0.1);
  EXPECT_LT(st.z_rms_m, 0.01);
  EXPECT_EQ(st.non_ok_ticks, 0);
}

TEST(BaseKalmanFilter, HorizontalOffsetIsUnobservableAndKept) {
  // Leg kinematics only relate the base to the feet: a start offset in x-y must neither grow nor be
  // "corrected" (there is no absolute x-y information), while a z offset is removed by the anchor.
  const SyntheticWalk walk;
  SensorNoise noise;
  noise.yaw_drift_radps = 0.0;  // isolate the offset from the heading drift and from the gyro bias
  noise.gyro_bias_B.setZero();  // (unlearnt, it biases the leg velocity by bias x leg length for ~8 s)
  StateEstimator est;
  RunOptions o;
  o.duration_s = 5.0;
  o.p_offset = {0.3, -0.2, 0.0};
  const RunStats st = run_estimator(est, walk, noise, o);
  // Same random-walk argument as above over 17 steps: ~5 mm; 2 cm bound.
  EXPECT_LT(st.p_xy_err_max_m, 0.02);
  EXPECT_LT((st.p_err_final.head<2>() - o.p_offset.head<2>()).norm(), 0.02);
}

TEST(BaseKalmanFilter, LearnsAccelerometerBias) {
  const SyntheticWalk walk;
  SensorNoise noise;
  noise.yaw_drift_radps = 0.0;
  StateEstimator est;
  RunOptions o;
  o.duration_s = 30.0;
  const RunStats st = run_estimator(est, walk, noise, o);
  std::printf("bias: %.4f %.4f %.4f (true %.3f %.3f %.3f)\n", st.accel_bias_final.x(), st.accel_bias_final.y(),
              st.accel_bias_final.z(), noise.accel_bias_B.x(), noise.accel_bias_B.y(), noise.accel_bias_B.z());
  // The residual attitude error of the AHRS (~1 mrad after filtering) tilts gravity into x-y by
  // ~0.01 m/s^2 and the bias random walk allows a few mm/s^2: 0.05 m/s^2 is a quarter of the bias.
  EXPECT_LT((st.accel_bias_final - noise.accel_bias_B).cwiseAbs().maxCoeff(), 0.05);
}

// One 1 kHz tick k of the estimator on the walk's sensors; the first tick also resets the base
// to the truth plus v_start_offset. Returns the truth at that tick.
Truth tick(StateEstimator& est, SensorSynth& sensors, const SyntheticWalk& walk, int k,
           const Eigen::Vector3d& v_start_offset = Eigen::Vector3d::Zero()) {
  const double t = k * 1e-3;
  const Truth x = walk.truth(t);
  const FeetKinematics feet = sensors.feet(x);
  est.update(sensors.imu(x, t), feet, 1e-3);
  if (k == 0) est.reset_base(x.p_WB, x.v_WB_W + v_start_offset, feet);
  return x;
}

TEST(BaseKalmanFilter, SwingFeetFloatStanceFeetStay) {
  const SyntheticWalk walk;
  StateEstimator est;
  SensorSynth sensors(SensorNoise{}, 5);
  for (int k = 0; k <= 3000; ++k) {
    const Truth x = tick(est, sensors, walk, k);
    if (k < 500) continue;
    for (int i = 0; i < kNumFeet; ++i) {
      // Swing feet follow the kinematics (foot within ~1 cm of the truth even at 3 m/s swing speed);
      // stance feet stay on their footholds. Both are bounded by the same centimetre budget.
      EXPECT_LT((est.state().p_WF[i] - x.p_WF[i]).norm(), 0.03) << "tick " << k << " foot " << i;
    }
  }
}

// Standing on both feet; from 1.0 s to 1.1 s foot 0 slides at 1 m/s in +x (a slip or a rocking
// foot: its leg kinematics move although the base does not). Returns the largest base-velocity
// error during and after the slip, and the filter's gated-tick count.
std::pair<double, std::uint64_t> slip_run(double gate_chi2) {
  WalkParams wp;
  wp.walking = false;
  const SyntheticWalk walk(wp);
  StateEstimatorSettings s;
  s.base.velocity_gate_chi2 = gate_chi2;
  StateEstimator est(s);
  SensorSynth sensors(SensorNoise{}, 7);
  const Eigen::Vector3d v_slip_W(1.0, 0.0, 0.0);
  double worst = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 1e-3;
    const Truth x = walk.truth(t);
    FeetKinematics feet = sensors.feet(x);
    const double slip_s = std::clamp(t - 1.0, 0.0, 0.1);
    if (t > 1.0 && t <= 1.1) feet[0].v_BF_B += x.R_WB.transpose() * v_slip_W;
    feet[0].p_BF_B += x.R_WB.transpose() * (v_slip_W * slip_s);
    est.update(sensors.imu(x, t), feet, 1e-3);
    if (k == 0) est.reset_base(x.p_WB, x.v_WB_W, feet);
    if (t >= 0.9) worst = std::max(worst, (est.state().v_WB_W - x.v_WB_W).norm());
  }
  return {worst, est.base_filter().gated_count()};
}

TEST(BaseKalmanFilter, SlippingStanceFootIsGatedOut) {
  const auto [err_gated, n_gated] = slip_run(16.3);
  const auto [err_open, n_open] = slip_run(0.0);
  std::printf("slip 1 m/s for 0.1 s: v error max %.3f m/s gated (%llu ticks), %.3f m/s without the gate\n",
              err_gated, static_cast<unsigned long long>(n_gated), err_open);
  // Without the gate the other stance foot and the IMU hold only part of it: the base follows the
  // slipping foot by ~0.5 m/s. With it, the slip is rejected within a few ticks (innovation 1 m/s
  // against S^0.5 ~ 0.05 m/s) and the error stays at the standing noise level.
  EXPECT_GT(err_open, 0.2);
  EXPECT_LT(err_gated, 0.08);
  EXPECT_GE(n_gated, 90u);  // ~all 100 slipping ticks
  EXPECT_EQ(n_open, 0u);
}

TEST(BaseKalmanFilter, GatedFootIsAcceptedAgainAfterTheLimit) {
  // A filter confidently wrong (1 m/s off with a 1 cm/s initial sigma) while both feet are at rest:
  // the gate rejects the feet for max_gated_ticks, then accepts them and the estimate converges.
  WalkParams wp;
  wp.walking = false;
  const SyntheticWalk walk(wp);
  StateEstimatorSettings s;
  s.base.initial_velocity_sigma_mps = 0.01;
  StateEstimator est(s);
  SensorSynth sensors(SensorNoise{}, 3);
  for (int k = 0; k <= 1500; ++k) tick(est, sensors, walk, k, Eigen::Vector3d(1.0, 0.0, 0.0));
  const std::uint64_t gated = est.base_filter().gated_count();
  EXPECT_GE(gated, 2u * 50u);  // both feet, max_gated_ticks each
  EXPECT_LE(gated, 2u * 60u);
  EXPECT_LT((est.state().v_WB_W - walk.truth(1.5).v_WB_W).norm(), 0.05);
}

TEST(BaseKalmanFilter, SettingsValidationNamesTheField) {
  BaseKalmanFilterSettings s;
  s.kin_velocity_sigma_mps = 0.0;
  expect_invalid_setting([&] { BaseKalmanFilter f(s); }, "kin_velocity_sigma_mps");
}

}  // namespace
}  // namespace strider::estimation::test
