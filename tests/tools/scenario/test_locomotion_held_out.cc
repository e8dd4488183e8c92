// Issue 16 on held-out sensor seeds (never used in tuning; docs/controller.md "Suites"): the
// shipped defaults under plant variations and pushes from every side, SIL lockstep, hydraulic,
// Kalman filter, judged on the plant's ground truth. Each bound is what the defaults reached
// in tools/scenario/locomotion_suite.py's runs on the same seed (docs/results.md "Beyond the
// paper"), with its margin; a regression of the controller or of the plant variations fails it.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "tests/support/test_paths.h"
#include "tools/scenario/sil_run.h"

namespace strider::scenario {
namespace {

constexpr unsigned kHeldOutSeed = 101;

SilOptions options() {
  SilOptions o;
  o.robot_yaml = test::source_path("config/robot/strider.yaml");
  return o;
}

// config/scenarios/paper_case_b.yaml with a plant variation (extra `plant:` lines) and a seed.
Scenario case_b_with(const std::string& plant_lines) {
  Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_b.yaml"));
  std::ostringstream text;
  text << "name: case_b_varied\nduration_s: 12.0\nheight_m: 0.75\ncontroller: mpc_thoc\ncommand:\n"
          "  - {t: 0.0, vx: 0.0}\n  - {t: 2.5, vx: 1.0, shape: quintic}\n  - {t: 12.0, vx: 1.0}\n"
          "disturbances:\n";
  for (const Disturbance& d : sc.disturbances)
    text << "  - {t0: " << d.t0_s << ", t1: " << d.t1_s << ", force_N: [" << d.force_W_N.x() << ", "
         << d.force_W_N.y() << ", " << d.force_W_N.z() << "]}\n";
  text << "plant:\n  actuator: hydraulic\n  seed: " << kHeldOutSeed << "\n" << plant_lines;
  return parse_scenario(text.str(), "case_b_varied");
}

void expect_case_b_thresholds(const SilResult& r) {
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  ASSERT_EQ(r.metrics.disturbances.size(), 3u);
  for (const DisturbanceOutcome& d : r.metrics.disturbances) {
    EXPECT_TRUE(d.survived) << d.disturbance.impulse_Ns() << " N s";
    ASSERT_TRUE(d.recovery_s.has_value()) << d.disturbance.impulse_Ns() << " N s: speed not regained";
    EXPECT_LE(*d.recovery_s, 3.0) << d.disturbance.impulse_Ns() << " N s";
  }
}

// Paper case B's pushes on a robot 15 % heavier than the controller's model.
TEST(HeldOut, CaseBWithBaseMassPlus15Percent) {
  const Scenario sc = case_b_with("  base_mass_scale: 1.15\n");
  ASSERT_DOUBLE_EQ(sc.plant.variation.base_mass_scale, 1.15);
  expect_case_b_thresholds(run_sil(sc, options()));
}

// ... and with the IMU mounted 0.5 degrees off in roll and pitch.
TEST(HeldOut, CaseBWithImuRollPitchBiasHalfADegree) {
  const Scenario sc = case_b_with("  imu_roll_bias_deg: 0.5\n  imu_pitch_bias_deg: 0.5\n");
  ASSERT_NEAR(sc.plant.variation.imu_roll_bias_rad, 0.5 * std::numbers::pi / 180.0, 1e-12);
  expect_case_b_thresholds(run_sil(sc, options()));
}

// A velocity command profile COMMAND (scenario `command:` lines) walked for DURATION s on the
// held-out seed, with optional `disturbances:` lines.
SilResult walk_run(const std::string& command, double duration_s, const std::string& disturbances = "") {
  std::ostringstream text;
  text << "name: walk\nduration_s: " << duration_s << "\nheight_m: 0.75\ncontroller: mpc_thoc\ncommand:\n"
       << command << (disturbances.empty() ? "" : "disturbances:\n") << disturbances
       << "plant:\n  actuator: hydraulic\n  seed: " << kHeldOutSeed << "\n";
  return run_sil(parse_scenario(text.str(), "walk"), options());
}

// Walking at 1 m/s, a push of IMPULSE N s over DURATION s in world direction DEG (0 = +x,
// forward), from 5 s.
SilResult push_run(double deg, double impulse_Ns, double duration_s) {
  const double a = deg * std::numbers::pi / 180.0, f = impulse_Ns / duration_s;
  std::ostringstream push;
  push << "  - {t0: 5.0, t1: " << 5.0 + duration_s << ", force_N: [" << f * std::cos(a) << ", " << f * std::sin(a)
       << ", 0]}\n";
  return walk_run("  - {t: 0.0, vx: 0.0}\n  - {t: 2.5, vx: 1.0, shape: quintic}\n  - {t: 9.0, vx: 1.0}\n", 9.0,
                  push.str());
}

// 45 N s (the floor for every direction) at 1 m/s, as 0.5 s and as 0.1 s pushes, in all
// 8 directions. Measured on seed 101 (push from 5.0 s; docs/results.md "Beyond the paper"): the
// smallest survived impulse is 67.5 N s (0.5 s, forward) and 46.4 N s (0.1 s, right);
// before foot_placement.max_speed_deficit_mps backward fell at 33.8 / 26.3 N s. Session 18's
// defaults: 82.3 N s (0.5 s, left and right) and 47.8 N s (0.1 s, left) at the worst of four phases.
TEST(HeldOut, FortyFiveNewtonSecondPushesFromEverySideAtOneMetrePerSecond) {
  for (const double duration_s : {0.5, 0.1})
    for (int k = 0; k < 8; ++k) {
      const double deg = 45.0 * k;
      const SilResult r = push_run(deg, 45.0, duration_s);
      ASSERT_EQ(r.metrics.disturbances.size(), 1u);
      EXPECT_TRUE(r.metrics.disturbances[0].survived) << "45 N s over " << duration_s << " s toward " << deg << " deg";
      EXPECT_FALSE(r.metrics.fell) << duration_s << " s, " << deg << " deg: fell at " << r.metrics.fall_time_s.value_or(-1.0);
    }
}

// The issue's -z push for 0.1 s, 112 N s (1120 N on top of the 441 N weight, mostly on one stance
// leg), at 1 m/s from 5.0 s. Survived on seed 101 with the normal-force bound from the knee's
// effort (fz_max_N 1320 N; 125 N s falls); with the searched 1149 N it fell at 5.47 s
// (docs/controller.md "Normal-force bound"). At later push phases it fell; with session 18's
// defaults (fz_max_N 1400 N, the height-error bound) 211.2 N s survives at every phase.
TEST(HeldOut, DownwardPushOf112NewtonSecondsOverATenthOfASecondAtOneMetrePerSecond) {
  const SilResult r = walk_run("  - {t: 0.0, vx: 0.0}\n  - {t: 2.5, vx: 1.0, shape: quintic}\n  - {t: 9.0, vx: 1.0}\n",
                               9.0, "  - {t0: 5.0, t1: 5.1, force_N: [0, 0, -1120]}\n");
  ASSERT_EQ(r.metrics.disturbances.size(), 1u);
  EXPECT_TRUE(r.metrics.disturbances[0].survived);
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
}

// Backward walking at 0.5 m/s (quintic ramp over 2.5 s), the mean over the last 2 s (10-12 s)
// within 0.05 m/s of the command: measured -0.484 / -0.483 / -0.482 m/s on seeds 101-103
// (session 18's defaults: -0.498 on all three).
TEST(HeldOut, WalksBackwardAtHalfAMetrePerSecond) {
  const SilResult r = walk_run("  - {t: 0.0, vx: 0.0}\n  - {t: 2.5, vx: -0.5, shape: quintic}\n  - {t: 12.0, vx: -0.5}\n",
                               12.0);
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_NEAR(r.metrics.vx_mean_last2s_mps, -0.5, 0.05);
}

// Sideways at 0.5 m/s: the issue asks for the command within 0.05 m/s. The lateral speed is
// what the estimator reads: with the ankle taken to be at rest in stance (rolling_foot_odometry
// off) it read 10 % low (0.497 against the true 0.550 m/s, seed 101), the foot rolling on its
// toe and heel spheres as the leg tilts; the rolling model reads 0.497 against the true 0.505.
TEST(HeldOut, WalksSidewaysAtHalfAMetrePerSecondAndReadsItsSpeed) {
  const SilResult r = walk_run("  - {t: 0.0, vy: 0.0}\n  - {t: 2.5, vy: 0.5, shape: quintic}\n  - {t: 12.0, vy: 0.5}\n",
                               12.0);
  ASSERT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  double vy_true = 0.0, vy_est = 0.0;
  int n = 0;
  for (const LogRow& row : r.log) {
    if (row.truth.t_s < 10.0) continue;
    vy_true += row.truth.v_WB_W.y();
    vy_est += row.v_est_W.y();
    ++n;
  }
  ASSERT_GT(n, 100);
  vy_true /= n;
  vy_est /= n;
  EXPECT_NEAR(vy_true, 0.5, 0.03) << "true lateral speed over 10-12 s";
  EXPECT_NEAR(vy_est, vy_true, 0.015) << "estimated lateral speed against the truth over 10-12 s";
}

// Turning at 0.8 rad/s while walking at 1.5 m/s (the yaw-rate command a quintic 0 -> 0.8 over
// 6-7 s). Before session 10 every seed fell 0.6-1.2 s into the full rate (the strip-foot cone
// in W, the hip yaw's flow compensation oscillating on a light load: docs/results.md); in
// session 10 it walked at 1.22-1.24 m/s along its heading, drifting 0.18 m/s to the inside (the
// velocity-error integral in W, eq. 17's centripetal term: docs/controller.md "Turning").
// Measured on seed 101 (session 11): 0.80 rad/s, 1.508 m/s along the heading, no fall; session
// 18's defaults: 1.502 m/s along (102 / 103: 1.504 / 1.505).
TEST(HeldOut, TurnsAtPointEightRadiansPerSecondWalkingAtOnePointFiveMetresPerSecond) {
  const SilResult r = walk_run(
      "  - {t: 0.0, vx: 0.0}\n  - {t: 4.0, vx: 1.5, shape: quintic}\n  - {t: 6.0, vx: 1.5}\n"
      "  - {t: 7.0, vx: 1.5, wz: 0.8, shape: quintic}\n  - {t: 12.0, vx: 1.5, wz: 0.8}\n",
      12.0);
  ASSERT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  double yaw_9 = 0.0, yaw = 0.0, t_9 = 0.0, t = 0.0, prev = 0.0;
  double forward = 0.0, lateral = 0.0;  // truth base velocity in the heading frame, summed
  int n = 0;
  bool started = false;
  for (const LogRow& row : r.log) {
    if (row.truth.t_s < 9.0) continue;
    const double y = row.truth.rpy_rad.z();
    if (!started) {
      yaw_9 = yaw = prev = y;
      t_9 = row.truth.t_s;
      started = true;
    }
    yaw += std::remainder(y - prev, 2.0 * std::numbers::pi);  // unwrapped
    prev = y;
    t = row.truth.t_s;
    const Eigen::Vector3d& v = row.truth.v_WB_W;
    forward += std::cos(y) * v.x() + std::sin(y) * v.y();
    lateral += -std::sin(y) * v.x() + std::cos(y) * v.y();
    ++n;
  }
  ASSERT_GT(t - t_9, 2.5);
  EXPECT_NEAR((yaw - yaw_9) / (t - t_9), 0.8, 0.05) << "true yaw rate over 9-12 s";
  EXPECT_NEAR(forward / n, 1.5, 0.05) << "true speed along the heading over 9-12 s";
  EXPECT_NEAR(lateral / n, 0.0, 0.05) << "true speed across the heading over 9-12 s";
}

// Mean truth base velocity (x-y, W) over [t0, t1).
Eigen::Vector2d mean_velocity(const SilResult& r, double t0, double t1) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const LogRow& row : r.log)
    if (row.truth.t_s >= t0 && row.truth.t_s < t1) {
      sum += row.truth.v_WB_W.head<2>();
      ++n;
    }
  return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Constant(std::nan(""));
}

// A stop from 2.5 m/s commanded over 1.5 s (10 -> 11.5 s), then |v| < 0.05 m/s within 2 s (the
// mean over 13.25-13.75 s). Session 18's defaults: 0.026 m/s (102 / 103: 0.025 / 0.025).
// Before (session 11): 0.008 m/s on seed 101, 0.008-0.045 on seeds 101-111
// (session 10, feet under the hips: 0.038, and 0.053-0.066 on 5 of 16 seeds; docs/controller.md
// "Step width").
// A walk ramped to 2.5 m/s by 8 s (quintic), then the command lines STOP (from 10 s) to END_S.
SilResult stop_run(const std::string& stop, double end_s) {
  SilResult r = walk_run("  - {t: 0.0, vx: 0.0}\n  - {t: 8.0, vx: 2.5, shape: quintic}\n" + stop, end_s);
  if (!r.metrics.fell) {
    EXPECT_NEAR(mean_velocity(r, 9.0, 10.0).x(), 2.5, 0.15) << "speed before the stop";  // 2.413
  }
  return r;
}

TEST(HeldOut, StopsFromTwoAndAHalfMetresPerSecondWithinTwoSeconds) {
  const SilResult r =
      stop_run("  - {t: 10.0, vx: 2.5}\n  - {t: 11.5, vx: 0.0, shape: quintic}\n  - {t: 14.0, vx: 0.0}\n", 14.0);
  ASSERT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  // The bound is 0.05 m/s; this one holds the margin the defaults reached.
  EXPECT_LT(mean_velocity(r, 13.25, 13.75).norm(), 0.04) << "speed 2 s after the stop";
}

// The same stop as a step (at 10 s), as striderd's supervisor gives it on a stand or a deadman
// from walking: the planner tracks the command at no more than mu g (command_accel_share,
// docs/controller.md "Command steps"). Session 18's defaults on seed 101: no fall, 0.014 m/s 4 s
// after the step (the mean over 13.75-14.25 s), back to -0.11 m/s on the way. Session 17's
// defaults: 0.054 m/s, back to -0.32 m/s (seeds 1-10, 101-108: no
// fall, 0.054-0.089 m/s, -0.31 to -0.42 m/s); with the step tracked as given it fell at 11.93 s
// (16 of those 18 seeds fell, 11.7-12.0 s), walking backward out of the stop.
TEST(HeldOut, StopsFromASteppedCommandAtTwoAndAHalfMetresPerSecond) {
  const SilResult r = stop_run("  - {t: 10.0, vx: 0.0, shape: step}\n  - {t: 14.5, vx: 0.0}\n", 14.5);
  ASSERT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  double vx_min = 0.0;
  for (const LogRow& row : r.log)
    if (row.truth.t_s >= 10.0) vx_min = std::min(vx_min, row.truth.v_WB_W.x());
  EXPECT_GT(vx_min, -0.5) << "walked backward out of the stop";
  EXPECT_LT(mean_velocity(r, 13.75, 14.25).norm(), 0.1) << "speed 4 s after the step";
}

// The 3 m/s: a quintic ramp 0 -> 3 m/s over 18 s, held 5 s (locomotion_suite.py agility's
// ramp). The bound: the last-2 s mean within 0.1 m/s. Session 19's defaults (the
// foothold's velocity-error integral clamped at 0.12 m): no fall, 2.975 m/s over the last 2 s
// (seeds 102 / 103: 2.977 / 2.977; training seeds 1-5: 2.972-2.978). At session 18's 0.1 m clamp
// every seed held 2.89-2.90 m/s (docs/controller.md "Velocity integral clamp (session 19)"); the
// defaults before fell at 14.6 s.
TEST(HeldOut, HoldsThreeMetresPerSecond) {
  const SilResult r =
      walk_run("  - {t: 0.0, vx: 0.0}\n  - {t: 18.0, vx: 3.0, shape: quintic}\n  - {t: 23.0, vx: 3.0}\n", 23.0);
  ASSERT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_GE(r.metrics.vx_mean_last2s_mps, 2.9) << "mean forward speed over the last 2 s";
  EXPECT_LT(r.metrics.vx_mean_last2s_mps, 3.1);
}

// Paper case A's ramp to 2.5 m/s: the yaw over 16-20 s. Session 18's defaults: +-0.086 rad
// (102 / 103: 0.086 / 0.088). Before, measured on seed 101: +-0.107 rad (the
// issue asks +-0.1; 0.082-0.107 on seeds 101-111); with the feet under the hips +-0.151
// (0.148-0.256 over 16 seeds). The bound holds the gain (docs/controller.md "Step width").
TEST(HeldOut, CaseAYawSwingAtTwoAndAHalfMetresPerSecond) {
  Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_a.yaml"));
  sc.plant.seed = kHeldOutSeed;
  const SilResult r = run_sil(sc, options());
  ASSERT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  double yaw_max = 0.0;
  for (const LogRow& row : r.log)
    if (row.truth.t_s >= 16.0) yaw_max = std::max(yaw_max, std::abs(row.truth.rpy_rad.z()));
  EXPECT_LT(yaw_max, 0.125) << "|yaw| over 16-20 s";
}

// Paper case A on a pump 15 % below the robot config's supply pressure: the servo's supply
// pressure estimate (docs/controller.md "Supply pressure estimate") takes over within ~1 s.
// Measured on seed 101: no fall, 2.444 m/s over the last 2 s (session 18's defaults: 2.509);
// on the configured pressure the
// flow compensation fell short with the joint speed and the robot fell at 10.98 s (seeds
// 101-103: 10.98-11.20 s).
TEST(HeldOut, CaseAWithTheSupplyPressureFifteenPercentLow) {
  Scenario sc = load_scenario(test::source_path("config/scenarios/paper_case_a.yaml"));
  sc.plant.seed = kHeldOutSeed;
  sc.plant.variation.supply_pressure_scale = 0.85;
  const SilResult r = run_sil(sc, options());
  ASSERT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_GT(r.metrics.vx_mean_last2s_mps, 2.35);
}

// A forward command step (no ramp) from standing to 0.5 m/s at 2 s: no fall, and the mean over
// 6-8 s within 0.05 m/s of the command: measured 0.508 / 0.512 / 0.512 m/s on seeds 101-103
// (session 18's defaults: 0.501 / 0.502 / 0.503).
TEST(HeldOut, FollowsAForwardCommandStepOfHalfAMetrePerSecond) {
  const SilResult r = walk_run("  - {t: 0.0, vx: 0.0}\n  - {t: 2.0, vx: 0.5, shape: step}\n  - {t: 8.0, vx: 0.5}\n", 8.0);
  EXPECT_FALSE(r.metrics.fell) << "fell at " << r.metrics.fall_time_s.value_or(-1.0);
  EXPECT_NEAR(r.metrics.vx_mean_last2s_mps, 0.5, 0.05);
}

}  // namespace
}  // namespace strider::scenario
