#pragma once
// A weight in [0, 1] per foot from the gait timing: 0 in swing, rising linearly from 0 at
// touchdown to 1 after ramp_in_s, falling back to 0 at the nominal lift-off over ramp_out_s;
// 1 for the stance held since reset. Used as the stance trust (controller_settings.h):
// how far the state estimator may take a stance foot to be at rest. A foot
// is not at rest in the first tens of ms after touchdown (impact, bounce, settling) nor
// just before lift-off (unloading, toe roll): measured in SIL, the leg-kinematics base
// velocity of a stance foot is off by 0.6-1.1 m/s rms in its first 25 ms against
// 0.004 m/s mid-stance. The base Kalman filter divides its foot-velocity variance by the
// weight and treats a foot as in stance from 0.5 (trust-weighted stance measurements as
// in Bledt et al., Cheetah 3, 2018).
#include <array>

#include "control/gait/contact_schedule.h"
#include "control/gait/gait_scheduler.h"

namespace strider::gait {

struct StanceRampSettings {
  double ramp_in_s = 0.05;   ///< s, weight 0 -> 1 after touchdown, >= 0 (0: 1 at touchdown)
  double ramp_out_s = 0.05;  ///< s, weight 1 -> 0 before the nominal lift-off, >= 0 (0: no ramp)
};

/// Throws std::invalid_argument naming the field and the expected range.
void validate(const StanceRampSettings& s);

/// Weight in [0, 1] per foot (left, right): 0 in swing. Real-time safe.
std::array<double, kNumFeet> stance_ramp(const GaitScheduler& gait, const StanceRampSettings& s);

}  // namespace strider::gait
