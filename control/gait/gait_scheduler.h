#pragma once
// Walking gait scheduler: alternating single support (the paper's time-sharing control) with
// a contact state machine driven by the ESTIMATED normal force of each foot (numbers from the
// estimator, never plant truth). Handles early touchdown (contact in the late swing -> stance
// now), late touchdown (no contact at the nominal end -> stay in swing while the foot keeps
// extending, then force stance), standing (both feet in stance) and stepping in place (walking
// with zero velocity; the scheduler does not look at velocities).
// Lifecycle: construct (validates settings), then update() each THOC/MPC tick: real-time safe.
#include <array>
#include <cstdint>

#include "control/gait/contact_schedule.h"
#include "control/gait/gait_settings.h"

namespace strider::gait {

enum class GaitMode : std::uint8_t {
  kStand = 0,  ///< both feet in stance; a swing in progress is finished first
  kWalk,       ///< alternate single support
};

enum class LegPhase : std::uint8_t { kStance = 0, kSwing };

/// Event bits reported for the tick in which they happened (GaitState::events[leg]).
enum GaitEvent : std::uint8_t {
  kEventNone = 0,
  kEventLiftoff = 1 << 0,
  kEventTouchdown = 1 << 1,         ///< contact detected within half a tick of the nominal end
  kEventTouchdownEarly = 1 << 2,    ///< contact detected before the nominal end
  kEventTouchdownLate = 1 << 3,     ///< contact detected during the extension past the end
  kEventTouchdownForced = 1 << 4,   ///< no contact within late_touchdown_max_s: stance forced
  kEventLandingConfirmed = 1 << 5,  ///< a landing ended: force contact, or landing_max_s passed
};

struct LegState {
  LegPhase phase = LegPhase::kStance;
  double time_in_phase_s = 0.0;  ///< since the last lift-off / touchdown
  double swing_phase = 0.0;      ///< m = time / T_swing clamped to [0, 1] (eq. 18); 0 in stance
  double late_s = 0.0;           ///< time past the nominal swing end (extension), 0 otherwise
  bool contact = true;           ///< hysteresis-filtered contact detection from f_z estimate
  bool stance_from_reset = true; ///< in the stance it had at reset (no swing since): settled on the ground
  bool force_contact = true;     ///< hysteresis on the force estimate alone (no kinematic evidence)
  bool landing = false;          ///< stance after a kinematic touchdown, not yet confirmed by force (landing_max_s)
};

struct GaitState {
  GaitMode mode = GaitMode::kStand;
  std::array<LegState, kNumFeet> legs{};
  int swing_leg = -1;            ///< leg in swing, -1 in double support
  int next_swing_leg = 0;        ///< leg that lifts off next
  double double_support_s = 0.0; ///< time spent in the current double support
  std::array<std::uint8_t, kNumFeet> events{};  ///< GaitEvent bits of the last update
};

class GaitScheduler {
 public:
  /// Throws std::invalid_argument (naming the field) on invalid settings. Starts standing.
  explicit GaitScheduler(const GaitSettings& settings);

  /// Back to standing, both feet in stance and in contact. Real-time safe.
  void reset();
  /// Request walking (stepping) or standing; takes effect at the next update. Real-time safe.
  void set_mode(GaitMode mode) { requested_mode_ = mode; }

  /// Advance by dt_s with the estimated normal force of each foot (N, left/right) and, optionally,
  /// kinematic contact evidence (a foot that has reached the ground plane counts as in contact
  /// whatever its force estimate; with landing_max_s > 0 such a touchdown starts a landing).
  /// Real-time safe. Returns the new state (also state()).
  const GaitState& update(double dt_s, const std::array<double, kNumFeet>& fz_est_N,
                          const std::array<bool, kNumFeet>& at_ground = {false, false});

  /// Contact prediction from the current state over n_steps of dt_s (<= kMaxHorizonSteps):
  /// step 0 is the current state, later steps follow the nominal timing with
  /// swings of expected_swing_duration_s. Real-time safe.
  void predict_contacts(double dt_s, int n_steps, ContactSchedule& out) const;

  const GaitState& state() const { return state_; }
  const GaitSettings& settings() const { return settings_; }
  /// A leg is landing (LegState::landing): in stance for the timing, not yet loaded.
  bool landing(int leg) const { return state_.legs[leg].landing; }
  /// Double-support duration after each touchdown (s): (stance - swing) / 2.
  double double_support_duration_s() const;
  /// Expected swing duration (s): expected_touchdown_phase * swing_duration_s.
  double expected_swing_duration_s() const;
  /// Expected time until `leg` lifts off (s) on the current timing (swings of
  /// expected_swing_duration_s): 0 for a leg in swing,
  /// +infinity when standing. A late swing of the other leg counts as ending now. Real-time safe.
  double time_to_liftoff_s(int leg) const;

 private:
  void lift_off(int leg);
  void touch_down(int leg, std::uint8_t event);

  GaitSettings settings_;
  GaitState state_;
  GaitMode requested_mode_ = GaitMode::kStand;
};

}  // namespace strider::gait
