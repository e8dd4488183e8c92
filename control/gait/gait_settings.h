#pragma once
// Settings of the walking gait (alternating single support, the paper's time-sharing
// control; section 6: swing at most 0.25 s). Plain struct, SI units, documented defaults.

namespace strider::gait {

struct GaitSettings {
  /// Nominal swing duration T_sw (s), (0, 0.25]; also the planned swing time of the trajectory.
  double swing_duration_s = 0.25;
  /// Nominal stance duration of one leg (s), >= swing_duration_s. Double support after each
  /// touchdown lasts (stance - swing)/2; the default equals the swing time: pure alternating
  /// single support, the other leg lifts off at touchdown.
  double stance_duration_s = 0.25;
  /// Touchdown is accepted early from this swing phase on (m in [0, 1]); before it a contact
  /// reading is taken as a scuff and ignored.
  double early_touchdown_phase = 0.5;
  /// Swing phase at which the foot is expected to land, (0, 1] (planning only, not in the paper):
  /// the predicted contact schedule, time_to_liftoff_s and the foot placement's timing take a
  /// swing to last expected_touchdown_phase * swing_duration_s. Below 1 when touchdown is
  /// regularly detected early (kinematic contact); 1: the nominal timing.
  double expected_touchdown_phase = 1.0;
  /// Longest wait past the nominal swing end for contact (s); the leg keeps extending
  /// downward meanwhile, then stance is forced (late touchdown). >= 0.
  double late_touchdown_max_s = 0.08;
  /// Contact detection on the estimated normal force (N) with hysteresis: contact when
  /// f_z > contact_on_N, released when f_z < contact_off_N. contact_on_N > contact_off_N >= 0.
  double contact_on_N = 60.0;
  double contact_off_N = 25.0;
  /// Landing after a kinematic touchdown (s), >= 0; 0: off (a kinematic touchdown is a full
  /// stance at once, as before). On, a swing ended by kinematic evidence alone (at_ground while the
  /// force estimate is below contact_on_N) is a stance of the timing with LegState::landing set:
  /// the controller keeps the foot descending at a bounded speed instead of loading it until the
  /// landing is confirmed (force estimate above contact_on_N) or has lasted landing_max_s (with
  /// landing_holds_liftoff, the other leg does not lift off until then). Not in the paper.
  double landing_max_s = 0.0;
  /// With landing on: the other leg stays in stance (does not lift off) until the landing is
  /// confirmed; false: it lifts off at the kinematic touchdown, as without landing.
  bool landing_holds_liftoff = false;
  /// Leg that swings first when walking starts from standing: 0 left, 1 right.
  int first_swing_leg = 0;
};

/// Throws std::invalid_argument naming the field and the expected range.
void validate(const GaitSettings& s);

}  // namespace strider::gait
