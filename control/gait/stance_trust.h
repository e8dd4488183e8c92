#pragma once
// How far the state estimator may trust a foot to be at rest, from the gait timing.
// A foot is not at rest for the first tens of ms after touchdown (impact, bounce,
// settling on the sole) nor just before lift-off (it unloads and rolls onto the toe):
// measured in SIL, the leg-kinematics base velocity of a stance foot is off by
// 0.6-1.1 m/s rms in the first 25 ms of stance against 0.004 m/s in mid-stance.
// The trust ramps linearly from 0 at touchdown to 1 after ramp_in_s and back to 0 at
// the nominal lift-off over ramp_out_s (the trust-weighted stance measurement of
// Bledt et al., Cheetah 3, 2018). The base Kalman filter divides its foot-velocity
// variance by the trust and treats a foot as in stance from trust 0.5.
#include <array>

#include "control/gait/contact_schedule.h"
#include "control/gait/gait_scheduler.h"

namespace strider::gait {

struct StanceTrustSettings {
  double ramp_in_s = 0.05;   ///< s, trust 0 -> 1 after touchdown, >= 0 (0: full trust at touchdown)
  double ramp_out_s = 0.05;  ///< s, trust 1 -> 0 before the nominal lift-off, >= 0
};

/// Throws std::invalid_argument naming the field and the expected range.
void validate(const StanceTrustSettings& s);

/// Trust in [0, 1] per foot (left, right): 0 in swing. Real-time safe.
std::array<double, kNumFeet> stance_trust(const GaitScheduler& gait, const StanceTrustSettings& s);

}  // namespace strider::gait
