#include <gtest/gtest.h>

#include <cmath>

#include "tools/scenario/gait_quality.h"

namespace strider::scenario {
namespace {

// Synthetic alternating gait at 1 kHz: each foot swings 0.2 s (sole on a half-sine of height
// `apex_m`, no force), then stands 0.2 s (400 N, sole at 0); the right foot half a cycle later.
// `graze_N` presses the swing toe on the floor at mid-swing for `graze_s` (a shuffle's scuff).
GaitQuality walk(double apex_m, double touchdown_peak_N, double graze_N = 0.0, double duration_s = 6.0,
                 double graze_s = 0.003) {
  GaitQualityMeter meter(2.0);
  for (int k = 0; k <= static_cast<int>(duration_s * 1000); ++k) {
    const double t = 1e-3 * k;
    std::array<double, 2> fz{}, z{};
    for (int f = 0; f < 2; ++f) {
      const double ph = std::fmod(t + 0.2 * f, 0.4);  // 0..0.2 swing, 0.2..0.4 stance
      if (ph < 0.2) {
        z[f] = apex_m * std::sin(M_PI * ph / 0.2);
        fz[f] = std::abs(ph - 0.1) < 0.5 * graze_s ? graze_N : 0.0;
      } else {
        fz[f] = ph < 0.203 ? touchdown_peak_N : 400.0;
      }
    }
    meter.add(t, fz, z);
  }
  return meter.result();
}

TEST(GaitQuality, MeasuresTheSwingApexAndTheTouchdownPeak) {
  const GaitQuality q = walk(0.04, 1800.0);
  // 4 s judged, one swing per foot per 0.4 s: 20 swings (the first touchdown after 2 s on).
  EXPECT_NEAR(q.swings, 20, 1);
  ASSERT_TRUE(q.apex_p50_m && q.apex_min_m);
  EXPECT_NEAR(*q.apex_p50_m, 0.04, 1e-4);
  EXPECT_NEAR(*q.apex_min_m, 0.04, 1e-4);
  EXPECT_DOUBLE_EQ(q.peak_fz_N, 1800.0);
}

TEST(GaitQuality, AToeGrazingMidSwingDoesNotSplitTheSwing) {
  // 60 N on the toe is no stance (150 N), and 600 N for 3 ms is shorter than the debounce: the
  // swings and their apex stay as they were.
  for (double graze_N : {60.0, 600.0}) {
    const GaitQuality q = walk(0.012, 900.0, graze_N);
    EXPECT_NEAR(q.swings, 20, 1) << graze_N;
    ASSERT_TRUE(q.apex_p50_m);
    EXPECT_NEAR(*q.apex_p50_m, 0.012, 1e-4) << graze_N;
  }
  // 600 N for 30 ms mid-swing is a stance: each swing splits into two of 85 ms.
  const GaitQuality split = walk(0.012, 900.0, 600.0, 6.0, 0.030);
  EXPECT_NEAR(split.swings, 40, 2);
}

TEST(GaitQuality, AStanceFootRockingMakesNoSwing) {
  // Standing, each foot's force dips to 50 N for 5 ms every 0.1 s (toe-heel rocking).
  GaitQualityMeter meter(0.0);
  for (int k = 0; k <= 3000; ++k) {
    const double t = 1e-3 * k;
    const double fz = std::fmod(t, 0.1) < 0.005 ? 50.0 : 300.0;
    meter.add(t, {fz, fz}, {0.0, 0.0});
  }
  EXPECT_EQ(meter.result().swings, 0);
}

TEST(GaitQuality, SamplesBeforeTheSettleTimeAreNotJudged) {
  const GaitQuality q = walk(0.04, 5000.0, 0.0, 1.9);  // every sample before 2 s
  EXPECT_EQ(q.swings, 0);
  EXPECT_FALSE(q.apex_p50_m.has_value());
  EXPECT_DOUBLE_EQ(q.peak_fz_N, 0.0);
}

}  // namespace
}  // namespace strider::scenario
