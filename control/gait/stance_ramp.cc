#include "control/gait/stance_ramp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace strider::gait {

void validate(const StanceRampSettings& s) {
  if (!(std::isfinite(s.ramp_in_s) && s.ramp_in_s >= 0.0))
    throw std::invalid_argument("StanceRampSettings.ramp_in_s: expected a finite value >= 0 s");
  if (!(std::isfinite(s.ramp_out_s) && s.ramp_out_s >= 0.0))
    throw std::invalid_argument("StanceRampSettings.ramp_out_s: expected a finite value >= 0 s");
}

namespace {
// Linear ramp t / T clamped to [0, 1]; a zero ramp is a step at t = 0.
double ramp(double t_s, double T_s) { return T_s > 0.0 ? std::clamp(t_s / T_s, 0.0, 1.0) : (t_s >= 0.0 ? 1.0 : 0.0); }
}  // namespace

std::array<double, kNumFeet> stance_ramp(const GaitScheduler& gait, const StanceRampSettings& s) {
  std::array<double, kNumFeet> w{};
  for (int f = 0; f < kNumFeet; ++f) {
    const LegState& leg = gait.state().legs[f];
    if (leg.phase != LegPhase::kStance || leg.landing) continue;  // a landing foot is no reference yet
    // The stance held since reset is settled; any other began at a touchdown.
    const double in = leg.stance_from_reset ? 1.0 : ramp(leg.time_in_phase_s, s.ramp_in_s);
    const double to_liftoff = gait.time_to_liftoff_s(f);
    const double out = std::isinf(to_liftoff) || s.ramp_out_s <= 0.0 ? 1.0 : ramp(to_liftoff, s.ramp_out_s);
    w[f] = std::min(in, out);
  }
  return w;
}

}  // namespace strider::gait
