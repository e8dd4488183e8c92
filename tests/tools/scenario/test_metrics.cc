#include <gtest/gtest.h>

#include <cmath>

#include "tools/scenario/metrics.h"

namespace strider::scenario {
namespace {

Scenario ramp_scenario() {
  return parse_scenario(R"(
name: ramp
duration_s: 10
command:
  - {t: 0, vx: 0}
  - {t: 6, vx: 2.0, shape: quintic}
  - {t: 10, vx: 2.0}
disturbances:
  - {t0: 7.0, t1: 7.5, force_N: [60, 0, 0]}
)", "ramp.yaml");
}

// A base that follows the command exactly (plus an optional velocity error
// function), integrated at 200 Hz, at 0.75 m height.
template <typename ErrFn>
std::vector<TruthSample> follow(const Scenario& sc, ErrFn err) {
  std::vector<TruthSample> out;
  TruthSample s;
  s.p_WB = {0, 0, 0.75};
  for (int i = 0; i <= 2000; ++i) {
    s.t_s = i * 0.005;
    s.v_WB_W = {sc.command.at(s.t_s).vx_mps + err(s.t_s), 0.0, 0.0};
    if (i > 0) s.p_WB.x() += 0.005 * s.v_WB_W.x();
    out.push_back(s);
  }
  return out;
}

TEST(Metrics, PerfectTrackingReachesTheFinalCommand) {
  const Scenario sc = ramp_scenario();
  const Metrics m = compute_metrics(sc, follow(sc, [](double) { return 0.0; }));
  EXPECT_FALSE(m.fell);
  EXPECT_DOUBLE_EQ(m.max_tracked_speed_mps, 2.0);
  EXPECT_NEAR(m.vx_mean_last2s_mps, 2.0, 1e-9);
  EXPECT_NEAR(m.vx_rms_error_mps, 0.0, 1e-12);
  EXPECT_NEAR(m.height_mean_m, 0.75, 1e-12);
  // The path is followed, but the first step of integration lags one sample: < 1 cm.
  EXPECT_NEAR(m.lateral_drift_m, 0.0, 1e-9);
  ASSERT_EQ(m.disturbances.size(), 1u);
  EXPECT_TRUE(m.disturbances[0].survived);
  ASSERT_TRUE(m.disturbances[0].recovery_s.has_value());
  // Never perturbed: recovered as soon as the averaging window clears the push.
  EXPECT_NEAR(*m.disturbances[0].recovery_s, 0.5, 0.006);
}

TEST(Metrics, LosingTrackLimitsTheTrackedSpeed) {
  const Scenario sc = ramp_scenario();
  // The robot saturates at 1.2 m/s. The command keeps rising at ~0.6 m/s^2, so
  // the 1 s mean error reaches 0.15 m/s about sqrt(2*0.15/0.6) = 0.7 s after
  // saturation, when the command is ~1.2 + 0.6*0.7 = 1.62 m/s.
  const auto samples = follow(sc, [&](double t) {
    const double c = sc.command.at(t).vx_mps;
    return c > 1.2 ? 1.2 - c : 0.0;
  });
  const Metrics m = compute_metrics(sc, samples);
  EXPECT_GT(m.max_tracked_speed_mps, 1.2);
  EXPECT_LT(m.max_tracked_speed_mps, 1.7);
  EXPECT_NEAR(m.vx_mean_last2s_mps, 1.2, 1e-9);
}

TEST(Metrics, FallIsDetectedAndDisturbanceNotSurvived) {
  const Scenario sc = ramp_scenario();
  auto samples = follow(sc, [](double) { return 0.0; });
  for (auto& s : samples)
    if (s.t_s > 8.0) s.rpy_rad.x() = 1.0;  // rolled over
  const Metrics m = compute_metrics(sc, samples);
  EXPECT_TRUE(m.fell);
  ASSERT_TRUE(m.fall_time_s.has_value());
  EXPECT_NEAR(*m.fall_time_s, 8.0, 0.006);
  EXPECT_FALSE(m.disturbances[0].survived);
  EXPECT_GT(m.settled_samples, 0);
}

TEST(Metrics, RunEndingBeforeTwoSecondsHasNoSettledSamples) {
  const Scenario sc = ramp_scenario();
  auto samples = follow(sc, [](double) { return 0.0; });
  samples.resize(150);  // 0.745 s of data
  EXPECT_EQ(compute_metrics(sc, samples).settled_samples, 0);
}

TEST(Metrics, PushRecoveryTimeMeasured) {
  const Scenario sc = ramp_scenario();
  // Velocity error of 0.6 m/s decaying with a 0.4 s time constant after the push.
  const auto samples = follow(sc, [](double t) { return t > 7.5 ? 0.6 * std::exp(-(t - 7.5) / 0.4) : 0.0; });
  const Metrics m = compute_metrics(sc, samples);
  ASSERT_TRUE(m.disturbances[0].recovery_s.has_value());
  // Mean of 0.6 e^{-t/0.4} over [T-0.5, T] is 0.48 (e^{-(T-0.5)/0.4} - e^{-T/0.4}):
  // 0.162 at T = 0.80 s and 0.143 at T = 0.85 s, so it crosses 0.15 in between.
  EXPECT_GT(*m.disturbances[0].recovery_s, 0.7);
  EXPECT_LT(*m.disturbances[0].recovery_s, 1.0);
}

TEST(Metrics, LateralDriftIsSigned) {
  const Scenario sc = ramp_scenario();
  auto samples = follow(sc, [](double) { return 0.0; });
  samples.back().p_WB.y() = -0.25;
  EXPECT_NEAR(compute_metrics(sc, samples).lateral_drift_m, -0.25, 1e-12);
}

}  // namespace
}  // namespace strider::scenario
