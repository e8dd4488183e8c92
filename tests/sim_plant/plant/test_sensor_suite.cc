// Sensor models: noise std, bias, quantisation, rate and latency against the YAML specs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/robot/load_robot_config.h"
#include "sim_plant/plant/sensor_suite.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_paths.h"

namespace strider::plant {
namespace {

const robot::SensorSpecs& specs() {
  static const auto cfg = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  return cfg.sensors;
}

TrueSignals still() {
  TrueSignals s;
  for (int i = 0; i < kNumHydraulic; ++i) {
    s.q_rad[i] = 0.1234567 * (i + 1);
    s.p_A_Pa[i] = 8.0e6 + 1e5 * i;
    s.p_B_Pa[i] = 3.0e6;
  }
  s.ankle_q_rad = {0.3, -0.2};
  s.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  s.w_WB_B = Eigen::Vector3d(0.1, -0.2, 0.3);
  s.f_B = Eigen::Vector3d(0.5, 0.0, 9.81);
  return s;
}

struct Stats {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), std = Eigen::Vector3d::Zero();
};

// N = 20000 samples at 1 kHz (20 s). Relative standard error of a sample std is
// 1/sqrt(2N) = 0.5 %, so a 3 % band is 6 sigma; the mean's standard error is std/sqrt(N).
constexpr int kN = 20000;

TEST(SensorSuite, ImuNoiseStdAndBiasMatchSpec) {
  SensorSuite s(specs(), 42, true);
  const auto sig = still();
  s.reset(sig, 0.0);
  Eigen::Vector3d sg = Eigen::Vector3d::Zero(), sg2 = Eigen::Vector3d::Zero(), sa = sg, sa2 = sg;
  for (int k = 1; k <= kN; ++k) {
    s.update(sig, k * 1e-3);
    const Eigen::Vector3d g = s.readings().gyro_B_radps - sig.w_WB_B, a = s.readings().f_B_mps2 - sig.f_B;
    sg += g, sg2 += g.cwiseProduct(g), sa += a, sa2 += a.cwiseProduct(a);
  }
  const double gstd = specs().imu.gyro.noise_density * std::sqrt(specs().imu.gyro.rate_Hz);
  const double astd = specs().imu.accel.noise_density * std::sqrt(specs().imu.accel.rate_Hz);
  for (int k = 0; k < 3; ++k) {
    const double gm = sg[k] / kN, am = sa[k] / kN;
    EXPECT_NEAR(std::sqrt(sg2[k] / kN - gm * gm), gstd, 0.03 * gstd);
    EXPECT_NEAR(std::sqrt(sa2[k] / kN - am * am), astd, 0.03 * astd);
    EXPECT_NEAR(gm, s.gyro_bias()[k], 5 * gstd / std::sqrt(kN));  // 5 standard errors
    EXPECT_NEAR(am, s.accel_bias()[k], 5 * astd / std::sqrt(kN));
  }
  // The drawn biases are non-zero and of the specified size (|b| < 5 bias_std).
  EXPECT_GT(s.gyro_bias().norm(), 0.0);
  EXPECT_LT(s.gyro_bias().cwiseAbs().maxCoeff(), 5 * specs().imu.gyro.bias_std);
}

TEST(SensorSuite, EncoderQuantisedToCountsAndVelocityByDifference) {
  SensorSuite s(specs(), 1, true);
  auto sig = still();
  s.reset(sig, 0.0);
  const double lsb = 2 * std::numbers::pi / specs().joint_encoder.counts_per_rev;
  for (int k = 1; k <= 50; ++k) {
    for (int i = 0; i < kNumHydraulic; ++i) sig.q_rad[i] += 2.0e-3;  // 2 rad/s
    s.update(sig, k * 1e-3);
    for (int i = 0; i < kNumHydraulic; ++i) {
      const double q = s.readings().q_rad[i];
      EXPECT_NEAR(std::remainder(q, lsb), 0.0, 1e-9 * lsb) << "multiple of one count";
      EXPECT_LE(std::abs(q - sig.q_rad[i]), 0.5 * lsb + 1e-15);
      // Difference of two quantised samples: error <= 1 count / period.
      EXPECT_NEAR(s.readings().qd_rad_s[i], 2.0, lsb / 1e-3 + 1e-9);
    }
  }
}

TEST(SensorSuite, PressureResolutionRangeAndNoise) {
  SensorSuite s(specs(), 7, true);
  auto sig = still();
  s.reset(sig, 0.0);
  const auto& p = specs().pressure;
  double sum = 0, sum2 = 0;
  for (int k = 1; k <= kN; ++k) {
    s.update(sig, k * 1e-3);
    const double v = s.readings().p_A_Pa[0];
    EXPECT_NEAR(std::remainder(v, p.resolution_Pa), 0.0, 1e-6);
    sum += v - sig.p_A_Pa[0], sum2 += (v - sig.p_A_Pa[0]) * (v - sig.p_A_Pa[0]);
  }
  // Quantisation adds res^2/12 to the noise variance.
  const double expect = std::sqrt(p.noise_std_Pa * p.noise_std_Pa + p.resolution_Pa * p.resolution_Pa / 12);
  const double mean = sum / kN;
  EXPECT_NEAR(std::sqrt(sum2 / kN - mean * mean), expect, 0.03 * expect);
  EXPECT_NEAR(mean, 0.0, 5 * expect / std::sqrt(kN));
  // Out of range: clipped to the transducer's span.
  sig.p_A_Pa[0] = 40e6;
  s.update(sig, (kN + 1) * 1e-3);
  EXPECT_LE(s.readings().p_A_Pa[0], p.max_Pa + p.resolution_Pa);
}

TEST(SensorSuite, RatesAndLatencies) {
  SensorSuite s(specs(), 3, false);
  auto sig = still();
  s.reset(sig, 0.0);
  // Physics at 0.5 ms; a step in the rate at t = 10 ms shows after the gyro latency.
  double seen_s = -1;
  double last_orient_stamp = 0;
  int orient_updates = 0;
  for (int k = 1; k <= 80; ++k) {
    const double t = k * 0.5e-3;
    if (t >= 0.010 - 1e-12) sig.w_WB_B = Eigen::Vector3d(1, 0, 0);
    s.update(sig, t);
    if (seen_s < 0 && s.readings().gyro_B_radps.x() > 0.5) seen_s = t;
    if (s.readings().orientation_stamp_s != last_orient_stamp) {
      ++orient_updates;
      last_orient_stamp = s.readings().orientation_stamp_s;
    }
  }
  EXPECT_NEAR(seen_s, 0.010 + specs().imu.gyro.latency_s, 1e-9);
  // 40 ms at 500 Hz: 20 samples (the last released 2 ms after its stamp).
  EXPECT_NEAR(orient_updates, 40e-3 * specs().imu.orientation.rate_Hz, 1.0);
  // Noise off: orientation exact apart from nothing (drift is noise-gated too).
  EXPECT_LT(s.readings().quat_WB.angularDistance(sig.quat_WB), 1e-12);
}

TEST(SensorSuite, UpdateDoesNotAllocate) {
  SensorSuite s(specs(), 5, true);
  const auto sig = still();
  s.reset(sig, 0.0);
  test::AllocationGuard guard;
  for (int k = 1; k <= 100; ++k) s.update(sig, k * 0.5e-3);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace strider::plant
