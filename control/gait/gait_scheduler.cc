#include "control/gait/gait_scheduler.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace strider::gait {

void validate(const GaitSettings& s) {
  auto fail = [](const std::string& field, const std::string& expected) {
    throw std::invalid_argument("GaitSettings." + field + ": expected " + expected);
  };
  if (!(s.swing_duration_s > 0.0 && s.swing_duration_s <= 0.25)) fail("swing_duration_s", "in (0, 0.25] s");
  if (!(s.stance_duration_s >= s.swing_duration_s)) fail("stance_duration_s", ">= swing_duration_s");
  if (!(s.early_touchdown_phase >= 0.0 && s.early_touchdown_phase <= 1.0))
    fail("early_touchdown_phase", "in [0, 1]");
  if (!(s.expected_touchdown_phase > 0.0 && s.expected_touchdown_phase <= 1.0))
    fail("expected_touchdown_phase", "in (0, 1]");
  if (!(s.late_touchdown_max_s >= 0.0)) fail("late_touchdown_max_s", ">= 0 s");
  if (!(s.contact_off_N >= 0.0)) fail("contact_off_N", ">= 0 N");
  if (!(s.contact_on_N > s.contact_off_N)) fail("contact_on_N", "> contact_off_N");
  if (!(s.landing_max_s >= 0.0)) fail("landing_max_s", ">= 0 s (0: off)");
  if (s.first_swing_leg != kLeft && s.first_swing_leg != kRight) fail("first_swing_leg", "0 (left) or 1 (right)");
}

GaitScheduler::GaitScheduler(const GaitSettings& settings) : settings_(settings) {
  validate(settings_);
  reset();
}

void GaitScheduler::reset() {
  state_ = GaitState{};  // both legs in stance, in (force) contact, not landing
  state_.next_swing_leg = settings_.first_swing_leg;
  requested_mode_ = GaitMode::kStand;
}

double GaitScheduler::double_support_duration_s() const {
  return 0.5 * (settings_.stance_duration_s - settings_.swing_duration_s);
}

double GaitScheduler::expected_swing_duration_s() const {
  return settings_.expected_touchdown_phase * settings_.swing_duration_s;
}

void GaitScheduler::lift_off(int leg) {
  LegState& l = state_.legs[leg];
  l.phase = LegPhase::kSwing;
  l.stance_from_reset = false;
  l.time_in_phase_s = 0.0;
  l.swing_phase = 0.0;
  l.late_s = 0.0;
  l.landing = false;
  state_.swing_leg = leg;
  state_.events[leg] |= kEventLiftoff;
}

void GaitScheduler::touch_down(int leg, std::uint8_t event) {
  LegState& l = state_.legs[leg];
  l.phase = LegPhase::kStance;
  l.time_in_phase_s = 0.0;
  l.swing_phase = 0.0;
  l.late_s = 0.0;
  // Down by kinematic evidence alone (no force contact, not forced): a landing, when enabled.
  l.landing = settings_.landing_max_s > 0.0 && event != kEventTouchdownForced && !l.force_contact;
  state_.swing_leg = -1;
  state_.next_swing_leg = 1 - leg;
  state_.double_support_s = 0.0;
  state_.events[leg] |= event;
}

const GaitState& GaitScheduler::update(double dt_s, const std::array<double, kNumFeet>& fz_est_N,
                                       const std::array<bool, kNumFeet>& at_ground) {
  state_.events = {};
  state_.mode = requested_mode_;
  const double T_sw = settings_.swing_duration_s;

  // 1. Contact detection with hysteresis on the estimated normal force, or from kinematics.
  for (int i = 0; i < kNumFeet; ++i) {
    LegState& l = state_.legs[i];
    l.contact = l.contact ? fz_est_N[i] > settings_.contact_off_N : fz_est_N[i] > settings_.contact_on_N;
    l.contact = l.contact || at_ground[i];
    l.force_contact = l.force_contact ? fz_est_N[i] > settings_.contact_off_N : fz_est_N[i] > settings_.contact_on_N;
    l.time_in_phase_s += dt_s;
    // A landing ends when the force estimate confirms the contact, or after landing_max_s.
    if (l.landing && (l.force_contact || l.time_in_phase_s >= settings_.landing_max_s - 1e-9)) {
      l.landing = false;
      state_.events[i] |= kEventLandingConfirmed;
    }
  }

  // 2. Swing leg: touchdown early / nominal / late, or forced after the extension limit.
  if (state_.swing_leg >= 0) {
    const int s = state_.swing_leg;
    LegState& l = state_.legs[s];
    l.swing_phase = std::min(l.time_in_phase_s / T_sw, 1.0);
    l.late_s = std::max(l.time_in_phase_s - T_sw, 0.0);
    const double half_tick = 0.5 * dt_s;
    if (l.contact && l.swing_phase >= settings_.early_touchdown_phase) {
      std::uint8_t ev = kEventTouchdown;
      if (l.time_in_phase_s < T_sw - half_tick) ev = kEventTouchdownEarly;
      if (l.time_in_phase_s > T_sw + half_tick) ev = kEventTouchdownLate;
      touch_down(s, ev);
    } else if (l.late_s >= settings_.late_touchdown_max_s) {
      touch_down(s, kEventTouchdownForced);
    }
  } else {
    state_.double_support_s += dt_s;
  }

  // 3. Double support: the next leg lifts off after the double-support time (walking only).
  //    A touchdown in this tick with zero double support hands over in the same tick; a landing
  //    leg holds the hand-over until it is confirmed (landing_holds_liftoff).
  const bool landing_any = settings_.landing_holds_liftoff && (state_.legs[kLeft].landing || state_.legs[kRight].landing);
  if (state_.swing_leg < 0 && state_.mode == GaitMode::kWalk && !landing_any &&
      state_.double_support_s >= double_support_duration_s() - 1e-9) {
    lift_off(state_.next_swing_leg);
  }
  return state_;
}

double GaitScheduler::time_to_liftoff_s(int leg) const {
  if (state_.legs[leg].phase == LegPhase::kSwing) return 0.0;
  if (state_.mode != GaitMode::kWalk) return std::numeric_limits<double>::infinity();
  const double T_ds = double_support_duration_s();
  if (state_.swing_leg >= 0)  // the other leg swings: its touchdown, then double support
    return std::max(expected_swing_duration_s() - state_.legs[state_.swing_leg].time_in_phase_s, 0.0) + T_ds;
  const double ds_left = std::max(T_ds - state_.double_support_s, 0.0);
  if (state_.next_swing_leg == leg) return ds_left;
  return ds_left + expected_swing_duration_s() + T_ds;  // after the other leg's whole swing
}

void GaitScheduler::predict_contacts(double dt_s, int n_steps, ContactSchedule& out) const {
  n_steps = std::clamp(n_steps, 0, kMaxHorizonSteps);
  out.steps = n_steps;
  const double T_sw = expected_swing_duration_s();
  const double T_ds = double_support_duration_s();
  const bool walking = state_.mode == GaitMode::kWalk;
  constexpr double kEps = 1e-9;

  // Current segment: a swing of `leg` (or double support when leg < 0) ending at seg_end (s
  // from now); the segments then alternate ds -> swing(other) -> ds -> ...
  int leg = state_.swing_leg;
  double seg_end = 0.0;
  int next = state_.next_swing_leg;
  if (leg >= 0) {
    seg_end = std::max(T_sw - state_.legs[leg].time_in_phase_s, 0.0);
    next = 1 - leg;
  } else {
    seg_end = walking ? std::max(T_ds - state_.double_support_s, 0.0) : 1e300;
  }
  for (int j = 0; j < n_steps; ++j) {
    const double t = j * dt_s;
    // Step 0 is the current state; later steps advance through the nominal segments.
    while (j > 0 && t >= seg_end - kEps) {
      if (leg >= 0) {  // swing ends -> double support (or stand forever)
        leg = -1;
        seg_end = walking ? seg_end + T_ds : 1e300;
      } else {         // double support ends -> next leg swings
        leg = next;
        next = 1 - next;
        seg_end += T_sw;
      }
    }
    out.stance[j] = {leg != kLeft, leg != kRight};
  }
}

}  // namespace strider::gait
