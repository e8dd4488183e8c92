// Chamber-pressure plausibility (daemon/supervisor/sensor_plausibility.h): the stuck-sensor
// repeat count derived from the transducer's noise and step, checked against a Monte Carlo of
// the plant's own sensor model (noise, clamp, quantisation); the repeat counter on frozen,
// noisy, stale and clamped readings; the range check against supply / return pressures.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/robot/load_robot_config.h"
#include "daemon/supervisor/sensor_plausibility.h"
#include "tests/support/test_paths.h"

namespace strider::daemon {
namespace {

robot::RobotConfig robot_config() { return robot::load_robot_config(test::source_path("config/robot/strider.yaml")); }

// The closed form against sampling: a constant pressure at a random offset within a step,
// Gaussian noise, rounded to the step (sim_plant/plant/sensor_suite.cc's model).
TEST(SensorPlausibility, EqualReadingProbabilityMatchesSampling) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> offset(0.0, 1.0);
  for (const double sigma_lsb : {0.5, 1.0, 3.28, 6.0}) {
    int same = 0;
    const int n = 400000;
    for (int i = 0; i < n; ++i) {
      const double x = offset(rng);
      same += std::round(x + sigma_lsb * noise(rng)) == std::round(x + sigma_lsb * noise(rng));
    }
    const double p = static_cast<double>(same) / n;
    // Binomial standard error at p ~ 0.1, n = 4e5: 5e-4; 4 sigma.
    EXPECT_NEAR(equal_reading_probability(sigma_lsb, 1.0), p, 2e-3) << "sigma = " << sigma_lsb << " LSB";
  }
}

TEST(SensorPlausibility, StuckCountForTheRobotYamlIsSixSamples) {
  const robot::PressureSensorSpec& p = robot_config().sensors.pressure;
  // 20 kPa noise on 6.1 kPa steps: p(equal) = 0.0855, both chambers 0.0073; 8 joints at 1 kHz
  // for 1000 h = 2.9e10 samples: (0.0073)^(N-1) < 3.5e-11 needs N - 1 = 5.
  EXPECT_NEAR(equal_reading_probability(p.noise_std_Pa, p.resolution_Pa), 0.0855, 0.001);
  EXPECT_EQ(stuck_sample_count(p.noise_std_Pa, p.resolution_Pa, p.rate_Hz, 8, 1000.0), 6);
  EXPECT_EQ(stuck_sample_count(0.0, p.resolution_Pa, p.rate_Hz, 8, 1000.0), 0) << "no noise: check off";
  EXPECT_GT(stuck_sample_count(p.noise_std_Pa, p.resolution_Pa, p.rate_Hz, 8, 1e6), 6);
}

struct Fixture {
  robot::RobotConfig robot = robot_config();
  PressurePlausibility check{robot, PressureCheckSettings{2.0e6, 1000.0, 500.0}};
  controller::SensorFrame s;
  std::array<bool, 8> fresh{};
  Fixture() {
    fresh.fill(true);
    s.p_A_Pa.setConstant(8.0e6);
    s.p_B_Pa.setConstant(6.0e6);
  }
};

TEST(SensorPlausibility, FrozenReadingsAreStuckAfterNSamplesNoisyOnesNever) {
  Fixture f;
  const int n = f.check.stuck_samples();
  ASSERT_EQ(n, 6);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 2.0e4);
  const double step = f.robot.sensors.pressure.resolution_Pa;
  // Noisy readings of a constant pressure (the sensor model): never stuck in 20000 ticks.
  for (int k = 0; k < 20000; ++k) {
    for (int j = 0; j < 8; ++j) {
      f.s.p_A_Pa[j] = std::round((8.0e6 + noise(rng)) / step) * step;
      f.s.p_B_Pa[j] = std::round((6.0e6 + noise(rng)) / step) * step;
    }
    ASSERT_EQ(f.check.update(f.s, f.fresh).stuck_joint, -1) << "tick " << k;
  }
  // Joint 3 frozen: the N-th identical sample is the fault.
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j < 8; ++j) {
      if (j == 3) continue;
      f.s.p_A_Pa[j] = std::round((8.0e6 + noise(rng)) / step) * step;
      f.s.p_B_Pa[j] = std::round((6.0e6 + noise(rng)) / step) * step;
    }
    const int stuck = f.check.update(f.s, f.fresh).stuck_joint;
    // Sample 1 is the last noisy one repeated: identical samples = k + 1 from here.
    if (k + 1 < n) EXPECT_EQ(stuck, -1) << k;
    else EXPECT_EQ(stuck, 3) << k;
  }
}

TEST(SensorPlausibility, StaleAndClampedSamplesDoNotCount) {
  Fixture f;
  // A node that did not answer keeps its values: not fresh, not counted.
  f.fresh[2] = false;
  for (int k = 0; k < 50; ++k) {
    for (int j = 0; j < 8; ++j)
      if (j != 2) f.s.p_A_Pa[j] += 7e3 * ((k % 2) ? 1 : -1);
    EXPECT_EQ(f.check.update(f.s, f.fresh).stuck_joint, -1);
  }
  // A chamber at the transducer's range limit (clamped at 0: cavitation) repeats legitimately.
  f.fresh.fill(true);
  f.s.p_A_Pa.setConstant(8.0e6);
  f.s.p_A_Pa[5] = 0.0;
  for (int k = 0; k < 50; ++k) {
    for (int j = 0; j < 8; ++j)
      if (j != 5) f.s.p_A_Pa[j] += 7e3 * ((k % 2) ? 1 : -1);
    EXPECT_EQ(f.check.update(f.s, f.fresh).stuck_joint, -1);
  }
}

TEST(SensorPlausibility, PressureBeyondSupplyOrBelowTheTransducerRangeIsOutOfRange) {
  Fixture f;
  EXPECT_EQ(f.check.update(f.s, f.fresh).out_of_range_joint, -1);
  f.s.p_A_Pa[4] = 21.0e6 + 2.0e6 - 1.0;  // supply + margin: still plausible
  EXPECT_EQ(f.check.update(f.s, f.fresh).out_of_range_joint, -1);
  f.s.p_A_Pa[4] = 23.1e6;
  EXPECT_EQ(f.check.update(f.s, f.fresh).out_of_range_joint, 4);
  EXPECT_DOUBLE_EQ(f.check.update(f.s, f.fresh).out_of_range_Pa, 23.1e6);
  f.s.p_A_Pa[4] = 8.0e6;
  f.s.p_B_Pa[1] = 0.0;  // cavitation reads 0: plausible
  EXPECT_EQ(f.check.update(f.s, f.fresh).out_of_range_joint, -1);
  f.s.p_B_Pa[1] = -1.0e5;  // below the transducer's range (the wire's lowest value): a broken sensor
  EXPECT_EQ(f.check.update(f.s, f.fresh).out_of_range_joint, 1);
  f.s.p_B_Pa[1] = std::nan("");
  EXPECT_EQ(f.check.update(f.s, f.fresh).out_of_range_joint, 1);
}

}  // namespace
}  // namespace strider::daemon
