// Stance ramp weight from the gait timing: 1 for the stance held since reset, 0 in swing, linear ramps
// after a touchdown and before the nominal lift-off, checked against the scheduler's own clock.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "control/gait/stance_ramp.h"

namespace strider::gait {
namespace {

constexpr double kDt = 0.002;

TEST(StanceRamp, StandingFromResetIsTrusted) {
  GaitScheduler g{GaitSettings{}};
  g.update(kDt, {400.0, 400.0});
  const auto trust = stance_ramp(g, StanceRampSettings{});
  EXPECT_DOUBLE_EQ(trust[0], 1.0);
  EXPECT_DOUBLE_EQ(trust[1], 1.0);
}

// A landing foot (kinematic touchdown, no force yet: GaitSettings::landing_max_s) is no
// velocity reference: weight 0 until the landing is confirmed, then the ramp-in.
TEST(StanceRamp, LandingFootIsNotTrusted) {
  GaitSettings gs;
  gs.landing_max_s = 0.05;
  GaitScheduler g(gs);
  g.set_mode(GaitMode::kWalk);
  g.update(kDt, {400.0, 400.0});  // left lifts off
  for (int k = 1; k * kDt <= 0.25 && g.state().swing_leg == kLeft; ++k)
    g.update(kDt, {0.0, 400.0}, {k * kDt >= 0.15 - 1e-12, false});
  ASSERT_TRUE(g.landing(kLeft));
  StanceRampSettings ts;
  ts.ramp_in_s = 0.0;  // a confirmed stance is trusted at once
  EXPECT_EQ(stance_ramp(g, ts)[kLeft], 0.0);
  g.update(kDt, {400.0, 400.0});  // force contact: confirmed
  ASSERT_FALSE(g.landing(kLeft));
  EXPECT_GT(stance_ramp(g, ts)[kLeft], 0.0);
}

TEST(StanceRamp, RampsAfterTouchdownAndBeforeLiftoff) {
  GaitSettings gs;  // T_sw = T_st = 0.25 s: no double support, lift-off at the other's touchdown
  GaitScheduler g(gs);
  StanceRampSettings ts;
  ts.ramp_in_s = 0.05;
  ts.ramp_out_s = 0.04;
  g.set_mode(GaitMode::kWalk);
  // Contact only when a leg has swung its nominal time: touchdowns land on the nominal schedule.
  bool checked_in = false, checked_out = false;
  for (int k = 0; k < 1000; ++k) {
    std::array<double, kNumFeet> fz{};
    for (int f = 0; f < kNumFeet; ++f) {
      const LegState& l = g.state().legs[f];
      fz[f] = (l.phase == LegPhase::kStance || l.time_in_phase_s + kDt >= gs.swing_duration_s) ? 400.0 : 0.0;
    }
    const GaitState& st = g.update(kDt, fz);
    const auto trust = stance_ramp(g, ts);
    for (int f = 0; f < kNumFeet; ++f) {
      const LegState& l = st.legs[f];
      if (l.phase == LegPhase::kSwing) {
        EXPECT_EQ(trust[f], 0.0);
        continue;
      }
      if (l.stance_from_reset) continue;
      const double to_liftoff = g.time_to_liftoff_s(f);
      const double expected =
          std::min({1.0, l.time_in_phase_s / ts.ramp_in_s, to_liftoff / ts.ramp_out_s});
      EXPECT_NEAR(trust[f], expected, 1e-12) << "k " << k << " leg " << f;
      // The other leg's swing ends at this leg's lift-off (no double support).
      if (st.swing_leg >= 0) {
        EXPECT_NEAR(to_liftoff, gs.swing_duration_s - st.legs[st.swing_leg].time_in_phase_s, 1e-12);
      }
      if (l.time_in_phase_s < 0.5 * ts.ramp_in_s) checked_in = checked_in || trust[f] < 0.5;
      if (to_liftoff < 0.5 * ts.ramp_out_s) checked_out = checked_out || trust[f] < 0.5;
    }
  }
  EXPECT_TRUE(checked_in);
  EXPECT_TRUE(checked_out);
}

TEST(StanceRamp, ZeroRampsAreSteps) {
  GaitScheduler g{GaitSettings{}};
  g.set_mode(GaitMode::kWalk);
  for (int k = 0; k < 300; ++k) g.update(kDt, {400.0, 400.0});
  // ramp_out 0 disables the lift-off ramp (a zero-length ramp would otherwise read 0 at lift-off).
  const auto trust = stance_ramp(g, StanceRampSettings{0.0, 0.0});
  for (int f = 0; f < kNumFeet; ++f)
    EXPECT_EQ(trust[f], g.state().legs[f].phase == LegPhase::kStance ? 1.0 : 0.0);
}

TEST(StanceRamp, SettingsValidationNamesTheField) {
  try {
    validate(StanceRampSettings{-0.01, 0.05});
    FAIL() << "negative ramp accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ramp_in_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate(StanceRampSettings{0.05, std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace strider::gait
