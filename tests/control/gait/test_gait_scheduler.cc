// Gait scheduler state machine: nominal alternation timing, early touchdown, late touchdown
// (extension, then forced), standing, hysteresis, the predicted contact schedule.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/gait/gait_scheduler.h"
#include "tests/support/alloc_counter.h"

namespace strider::gait {
namespace {

constexpr double kDt = 0.002;  // 500 Hz, the THOC rate
constexpr double kLoad = 220.0, kAir = 0.0;

// A leg's estimated normal force: loaded in stance; in swing, 0 until the ground is met
// `ground_after_s` after lift-off (in air forever if negative).
struct Ground {
  double ground_after_s = 0.25;
  std::array<double, kNumFeet> force(const GaitState& st) const {
    std::array<double, kNumFeet> f{kLoad, kLoad};
    for (int i = 0; i < kNumFeet; ++i) {
      if (st.legs[i].phase != LegPhase::kSwing) continue;
      const double t_next = st.legs[i].time_in_phase_s + kDt;  // force seen at the next update
      f[i] = (ground_after_s >= 0 && t_next >= ground_after_s - 1e-12) ? kLoad : kAir;
    }
    return f;
  }
};

struct Event {
  double t;
  int leg;
  std::uint8_t bits;
};

std::vector<Event> run(GaitScheduler& g, const Ground& ground, double duration_s) {
  std::vector<Event> ev;
  for (int k = 1; k * kDt <= duration_s + 1e-12; ++k) {
    const GaitState& st = g.update(kDt, ground.force(g.state()));
    for (int i = 0; i < kNumFeet; ++i)
      if (st.events[i]) ev.push_back({k * kDt, i, st.events[i]});
  }
  return ev;
}

TEST(GaitScheduler, NominalAlternationEveryQuarterSecond) {
  GaitScheduler g(GaitSettings{});
  g.set_mode(GaitMode::kWalk);
  const std::vector<Event> ev = run(g, Ground{}, 1.0);
  // Lift-offs alternate L, R, L, R at 0.25 s intervals; every touchdown is nominal and the
  // other leg lifts off in the same tick (pure single support, stance = swing = 0.25 s).
  std::vector<Event> lifts, downs;
  for (const Event& e : ev) {
    if (e.bits & kEventLiftoff) lifts.push_back(e);
    if (e.bits & (kEventTouchdown | kEventTouchdownEarly | kEventTouchdownLate | kEventTouchdownForced)) downs.push_back(e);
  }
  ASSERT_GE(lifts.size(), 4u);
  for (size_t k = 0; k < lifts.size(); ++k) {
    EXPECT_EQ(lifts[k].leg, int(k % 2));
    EXPECT_NEAR(lifts[k].t, kDt + 0.25 * k, 1e-9) << k;  // first lift-off at the first tick
  }
  for (const Event& d : downs) EXPECT_EQ(d.bits & ~kEventLiftoff, kEventTouchdown) << d.t;
  for (size_t k = 0; k < downs.size(); ++k) EXPECT_NEAR(downs[k].t, lifts[k + 1].t, 1e-12);
}

TEST(GaitScheduler, EarlyTouchdownSwitchesToStanceAtContact) {
  GaitScheduler g(GaitSettings{});
  g.set_mode(GaitMode::kWalk);
  Ground ground;
  ground.ground_after_s = 0.20;  // m = 0.8 >= early_touchdown_phase 0.5
  const std::vector<Event> ev = run(g, ground, 0.21);
  ASSERT_GE(ev.size(), 2u);
  EXPECT_EQ(ev[1].leg, kLeft);
  EXPECT_TRUE(ev[1].bits & kEventTouchdownEarly);
  EXPECT_NEAR(ev[1].t, kDt + 0.20, 1e-9);
  EXPECT_EQ(g.state().swing_leg, kRight);  // handed over at once
}

TEST(GaitScheduler, ContactBeforeTheEarlyPhaseIsAScuffAndIgnored) {
  GaitScheduler g(GaitSettings{});
  g.set_mode(GaitMode::kWalk);
  Ground ground;
  ground.ground_after_s = 0.05;  // m = 0.2 < 0.5: ignored until m reaches 0.5
  const std::vector<Event> ev = run(g, ground, 0.2);
  ASSERT_GE(ev.size(), 2u);
  EXPECT_TRUE(ev[1].bits & kEventTouchdownEarly);
  EXPECT_NEAR(ev[1].t - ev[0].t, 0.5 * 0.25, kDt + 1e-9);
}

TEST(GaitScheduler, KinematicGroundEvidenceCountsAsContactFromTheEarlyPhase) {
  // No force on the swing foot at all (a light heel landing the estimate misses), but the
  // kinematics say the foot is down from 0.15 s after lift-off: touchdown at m = 0.6.
  GaitScheduler g(GaitSettings{});
  g.set_mode(GaitMode::kWalk);
  g.update(kDt, {kLoad, kLoad});  // left lifts off
  ASSERT_EQ(g.state().swing_leg, kLeft);
  double t_down = -1.0;  // time after lift-off of the touchdown
  for (int k = 1; k * kDt <= 0.25 && t_down < 0; ++k) {
    const bool down = k * kDt >= 0.15 - 1e-12;
    const GaitState& st = g.update(kDt, {kAir, kLoad}, {down, false});
    if (st.events[kLeft] & kEventTouchdownEarly) t_down = k * kDt;
  }
  EXPECT_NEAR(t_down, 0.15, 1e-9);
  EXPECT_EQ(g.state().swing_leg, kRight);  // handed over at once
  // Evidence before the early phase is a scuff, as a force reading would be.
  GaitScheduler g2(GaitSettings{});
  g2.set_mode(GaitMode::kWalk);
  g2.update(kDt, {kLoad, kLoad});
  for (int k = 0; k < 50; ++k) g2.update(kDt, {kAir, kLoad}, {true, false});  // 0.1 s, m = 0.4
  EXPECT_EQ(g2.state().swing_leg, kLeft);
  g2.update(kDt, {kAir, kLoad}, {false, false});
  EXPECT_EQ(g2.state().swing_leg, kLeft);
}

// Landing (landing_max_s > 0): a kinematic touchdown without force contact is a stance of the
// timing marked landing, ended by force contact or after landing_max_s; with
// landing_holds_liftoff the other leg stays down meanwhile. A force touchdown is no landing.
TEST(GaitScheduler, KinematicTouchdownWithoutForceIsALandingUntilForceContact) {
  GaitSettings s;
  s.landing_max_s = 0.03;
  s.landing_holds_liftoff = true;
  GaitScheduler g(s);
  g.set_mode(GaitMode::kWalk);
  g.update(kDt, {kLoad, kLoad});  // left lifts off
  ASSERT_EQ(g.state().swing_leg, kLeft);
  int k = 1;
  for (; k * kDt <= 0.25; ++k) {  // kinematic evidence from 0.15 s (m = 0.6), no force
    const GaitState& st = g.update(kDt, {kAir, kLoad}, {k * kDt >= 0.15 - 1e-12, false});
    if (st.events[kLeft] & kEventTouchdownEarly) break;
  }
  EXPECT_NEAR(k * kDt, 0.15, 1e-9);
  const LegState& left = g.state().legs[kLeft];
  EXPECT_EQ(left.phase, LegPhase::kStance);
  EXPECT_TRUE(left.landing);
  EXPECT_TRUE(g.landing(kLeft));
  EXPECT_EQ(g.state().swing_leg, -1);  // the right leg waits for the confirmation
  // 10 ms of air, then the force estimate crosses contact_on_N: confirmed, the right leg lifts off.
  for (int j = 0; j < 5; ++j) {
    g.update(kDt, {kAir, kLoad});
    ASSERT_TRUE(g.landing(kLeft)) << j;
    ASSERT_EQ(g.state().legs[kRight].phase, LegPhase::kStance) << j;
  }
  const GaitState& st = g.update(kDt, {kLoad, kLoad});
  EXPECT_TRUE(st.events[kLeft] & kEventLandingConfirmed);
  EXPECT_FALSE(g.landing(kLeft));
  EXPECT_EQ(g.state().swing_leg, kRight);
  EXPECT_TRUE(st.events[kRight] & kEventLiftoff);
}

TEST(GaitScheduler, LandingEndsAfterItsLimitAndDoesNotHoldTheOtherLegByDefault) {
  GaitSettings s;
  s.landing_max_s = 0.02;  // landing_holds_liftoff false: the right leg lifts off at once
  GaitScheduler g(s);
  g.set_mode(GaitMode::kWalk);
  g.update(kDt, {kLoad, kLoad});
  for (int k = 1; k * kDt <= 0.25 && g.state().swing_leg == kLeft; ++k)
    g.update(kDt, {kAir, kLoad}, {k * kDt >= 0.15 - 1e-12, false});
  ASSERT_TRUE(g.landing(kLeft));
  EXPECT_EQ(g.state().swing_leg, kRight);
  int ticks = 0;
  while (g.landing(kLeft) && ticks < 100) {
    g.update(kDt, {kAir, kAir});
    ++ticks;
  }
  EXPECT_EQ(ticks, 10);  // 0.02 s of 2 ms ticks, no force contact
  // A touchdown on force is no landing; nor is anything with the landing off (the default).
  GaitSettings off;
  GaitScheduler g2(off);
  g2.set_mode(GaitMode::kWalk);
  g2.update(kDt, {kLoad, kLoad});
  for (int k = 1; k * kDt <= 0.25 && g2.state().swing_leg == kLeft; ++k)
    g2.update(kDt, {kAir, kLoad}, {k * kDt >= 0.15 - 1e-12, false});
  EXPECT_EQ(g2.state().legs[kLeft].phase, LegPhase::kStance);
  EXPECT_FALSE(g2.landing(kLeft));
  GaitScheduler g3(s);
  g3.set_mode(GaitMode::kWalk);
  Ground ground;
  ground.ground_after_s = 0.20;
  run(g3, ground, 0.21);
  EXPECT_EQ(g3.state().legs[kLeft].phase, LegPhase::kStance);
  EXPECT_FALSE(g3.landing(kLeft));
}

TEST(GaitScheduler, LateTouchdownExtendsThenAcceptsLateContact) {
  GaitSettings s;
  GaitScheduler g(s);
  g.set_mode(GaitMode::kWalk);
  Ground ground;
  ground.ground_after_s = 0.29;  // 40 ms late, within late_touchdown_max_s = 80 ms
  run(g, ground, 0.28);
  const LegState& l = g.state().legs[kLeft];
  EXPECT_EQ(l.phase, LegPhase::kSwing);
  EXPECT_DOUBLE_EQ(l.swing_phase, 1.0);
  EXPECT_NEAR(l.late_s, 0.28 - kDt - 0.25, 1e-9);  // extending below the planned foothold
  const std::vector<Event> ev = run(g, ground, 0.02);
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev[0].leg, kLeft);
  EXPECT_TRUE(ev[0].bits & kEventTouchdownLate);
}

TEST(GaitScheduler, NoContactForcesStanceAfterTheLimit) {
  GaitSettings s;
  GaitScheduler g(s);
  g.set_mode(GaitMode::kWalk);
  Ground ground;
  ground.ground_after_s = -1.0;  // the ground never comes
  const std::vector<Event> ev = run(g, ground, 0.4);
  ASSERT_GE(ev.size(), 2u);
  EXPECT_TRUE(ev[1].bits & kEventTouchdownForced);
  EXPECT_NEAR(ev[1].t - ev[0].t, s.swing_duration_s + s.late_touchdown_max_s, kDt + 1e-9);
  EXPECT_EQ(g.state().legs[kLeft].phase, LegPhase::kStance);
}

TEST(GaitScheduler, StandingKeepsBothFeetDownAndStopsAfterTheCurrentSwing) {
  GaitScheduler g(GaitSettings{});
  EXPECT_TRUE(run(g, Ground{}, 0.5).empty());  // standing from the start: no events
  EXPECT_EQ(g.state().swing_leg, -1);
  g.set_mode(GaitMode::kWalk);
  run(g, Ground{}, 0.1);  // left in swing
  ASSERT_EQ(g.state().swing_leg, kLeft);
  g.set_mode(GaitMode::kStand);
  const std::vector<Event> ev = run(g, Ground{}, 0.5);
  ASSERT_EQ(ev.size(), 1u);  // the left touchdown only, no further lift-off
  EXPECT_TRUE(ev[0].bits & kEventTouchdown);
  EXPECT_EQ(g.state().swing_leg, -1);
  ContactSchedule c;
  g.predict_contacts(0.01, 10, c);
  for (int j = 0; j < 10; ++j) EXPECT_TRUE(c.stance[j][0] && c.stance[j][1]);
}

TEST(GaitScheduler, ContactDetectionHasHysteresis) {
  GaitSettings s;
  GaitScheduler g(s);
  const double mid = 0.5 * (s.contact_on_N + s.contact_off_N);
  g.update(kDt, {mid, mid});  // starts in contact: stays in contact between the thresholds
  EXPECT_TRUE(g.state().legs[0].contact);
  g.update(kDt, {s.contact_off_N - 1, mid});
  EXPECT_FALSE(g.state().legs[0].contact);
  g.update(kDt, {mid, mid});  // released: needs more than contact_on_N again
  EXPECT_FALSE(g.state().legs[0].contact);
  g.update(kDt, {s.contact_on_N + 1, mid});
  EXPECT_TRUE(g.state().legs[0].contact);
}

TEST(GaitScheduler, PredictedScheduleFollowsTheNominalTiming) {
  GaitSettings s;
  s.stance_duration_s = 0.35;  // 50 ms double support after each touchdown
  GaitScheduler g(s);
  g.set_mode(GaitMode::kWalk);
  Ground ground;
  run(g, ground, 0.20);  // from standing the first lift-off waits one double support (0.05 s)
  ASSERT_EQ(g.state().swing_leg, kLeft);
  ASSERT_NEAR(g.state().legs[kLeft].time_in_phase_s, 0.15, 1e-9);
  ContactSchedule c;
  test::AllocationGuard guard;
  g.predict_contacts(0.01, 30, c);
  EXPECT_EQ(guard.count(), 0u);
  ASSERT_EQ(c.steps, 30);
  // Left swings until 0.10 s from now, double support to 0.15 s, then right swings to 0.40 s.
  for (int j = 0; j < 30; ++j) {
    const double t = j * 0.01;
    const bool left_swing = t < 0.10 - 1e-9;
    const bool right_swing = t >= 0.15 - 1e-9 && t < 0.40 - 1e-9;
    EXPECT_EQ(c.stance[j][kLeft], !left_swing) << j;
    EXPECT_EQ(c.stance[j][kRight], !right_swing) << j;
  }
}

TEST(GaitScheduler, ExpectedTouchdownPhaseShortensThePlannedSwingsOnly) {
  GaitSettings s;
  s.stance_duration_s = 0.35;       // 50 ms double support after each touchdown
  s.expected_touchdown_phase = 0.6;  // swings planned to last 0.15 s of the nominal 0.25 s
  GaitScheduler g(s);
  EXPECT_NEAR(g.expected_swing_duration_s(), 0.15, 1e-12);
  g.set_mode(GaitMode::kWalk);
  Ground ground;  // contact at the nominal end: the swing itself still lasts 0.25 s
  run(g, ground, 0.15);
  ASSERT_EQ(g.state().swing_leg, kLeft);
  ASSERT_NEAR(g.state().legs[kLeft].time_in_phase_s, 0.10, 1e-9);
  EXPECT_NEAR(g.state().legs[kLeft].swing_phase, 0.10 / 0.25, 1e-9);  // eq. 18's phase unchanged
  // Right lifts off after the rest of the expected swing (0.05 s) and one double support.
  EXPECT_NEAR(g.time_to_liftoff_s(kRight), 0.05 + 0.05, 1e-9);
  ContactSchedule c;
  g.predict_contacts(0.01, 30, c);
  // Left lands in 0.05 s, double support to 0.10 s, then right swings for 0.15 s to 0.25 s.
  for (int j = 0; j < 30; ++j) {
    const double t = j * 0.01;
    EXPECT_EQ(c.stance[j][kLeft], !(t < 0.05 - 1e-9)) << j;
    EXPECT_EQ(c.stance[j][kRight], !(t >= 0.10 - 1e-9 && t < 0.25 - 1e-9)) << j;
  }
  // Past the expected touchdown the swing is expected to end now; the nominal end still holds.
  run(g, ground, 0.10);
  ASSERT_EQ(g.state().swing_leg, kLeft);
  EXPECT_NEAR(g.time_to_liftoff_s(kRight), 0.05, 1e-9);
  const std::vector<Event> ev = run(g, ground, 0.06);
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev[0].leg, kLeft);
  EXPECT_NEAR(ev[0].t, 0.05, kDt + 1e-9);  // touchdown at the nominal 0.25 s: 0.05 s into this run
}

TEST(GaitScheduler, InvalidSettingsNameTheField) {
  GaitSettings s;
  s.swing_duration_s = 0.3;  // paper: at most 0.25 s
  try {
    GaitScheduler g(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("swing_duration_s"), std::string::npos);
  }
  s = GaitSettings{};
  s.expected_touchdown_phase = 0.0;  // in (0, 1]
  EXPECT_THROW(GaitScheduler{s}, std::invalid_argument);
  s = GaitSettings{};
  s.landing_max_s = -0.01;  // >= 0
  try {
    GaitScheduler g(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("landing_max_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace strider::gait
