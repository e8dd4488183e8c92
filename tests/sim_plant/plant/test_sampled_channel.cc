// SampledChannel's sample timing over long runs: a 1 kHz channel offered every 0.5 ms physics
// step samples on every second step for 80 s, whether the physics time is k * dt or the running
// sum MuJoCo's mj_step keeps (whose rounding reaches ~1e-11 s by 20 s: with the old accumulated
// next-sample time and a 1e-12 s tolerance the samples slipped to the odd steps at 6.06 s and
// 19.52 s, 0.5 ms more latency on every 1 kHz sensor). Latency release is checked too.
#include "sim_plant/plant/sampled_channel.h"

#include <gtest/gtest.h>

namespace strider::plant {
namespace {

constexpr double kDt = 0.5e-3;
constexpr long kSteps = 160000;  // 80 s

template <class TimeOf>
void expect_locked(double rate_Hz, int steps_per_sample, TimeOf time_of) {
  SampledChannel<double> ch("test", rate_Hz, 0.0);
  ch.reset(0.0);
  long first_bad = -1, samples = 0;
  for (long k = 0; k <= kSteps; ++k) {
    const double t = time_of(k);
    const bool due = ch.due(t);
    if (due) {
      ch.push(t, static_cast<double>(k));
      ++samples;
    }
    if (due != (k % steps_per_sample == 0) && first_bad < 0) first_bad = k;
  }
  EXPECT_EQ(first_bad, -1) << "sample phase slipped at t = " << first_bad * kDt << " s";
  EXPECT_EQ(samples, kSteps / steps_per_sample + 1);
}

TEST(SampledChannel, StaysOnItsStepsForMinutesWithExactTime) {
  expect_locked(1000.0, 2, [](long k) { return static_cast<double>(k) * kDt; });
  expect_locked(500.0, 4, [](long k) { return static_cast<double>(k) * kDt; });
}

TEST(SampledChannel, StaysOnItsStepsWithAnAccumulatedClock) {
  for (const auto& [rate, steps] : {std::pair{1000.0, 2}, std::pair{500.0, 4}}) {
    double t = 0.0;
    long last_k = -1;
    expect_locked(rate, steps, [&](long k) {
      for (; last_k < k; ++last_k) if (last_k >= 0) t += kDt;  // t(k) = sum of k steps, as mj_step
      return t;
    });
  }
}

TEST(SampledChannel, ReleasesAfterTheLatency) {
  SampledChannel<double> ch("test", 1000.0, 0.002);
  ch.reset(0.0);
  for (long k = 0; k <= 20; ++k) {
    const double t = static_cast<double>(k) * kDt;
    if (ch.due(t)) ch.push(t, t);
    ch.release(t);
    if (k >= 4) {
      ASSERT_TRUE(ch.has_output());
      EXPECT_NEAR(ch.value(), 2.0 * kDt * ((k - 4) / 2), 1e-12) << k;  // newest sample 2 ms old
    }
  }
}

}  // namespace
}  // namespace strider::plant
