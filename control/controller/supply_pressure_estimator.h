#pragma once
// Online estimate of the hydraulic supply pressure (Pa), one for every joint (one power unit
// feeds them all). The robot config's supply_pressure_Pa is a nominal figure: a pump running
// 15 % low leaves the servo's flow compensation (control/hydraulics/servo_law.h) opening the
// valves for the flow the nominal pressure drop would pass, short by the square root of the drop
// ratio (about 20 % at mid-stroke pressures), and that error grows with the joint speed
// (docs/controller.md "Supply pressure estimate").
//
// Each servo period every joint's chamber pressures over the period just ended are predicted
// again (chamber_pressure_prediction.h) from the previous sample, the valve command that was in
// effect over it and the joint's mean velocity over it (from its two angle samples), at
// the present estimate p_s and at p_s + dp; the residual against the measured pressures,
// projected on that sensitivity, corrects the estimate (normalised LMS over all joints):
//   p_s += gain * sum_j s_j . r_j / (sum_j |s_j|^2 + eps)
// The valve's spool follows the command through the robot config's spool dynamics (valve
// bandwidth_Hz, damping_ratio, order), run here on the commands; the prediction takes the
// spool's mean over the period. A joint whose supply edges are shut carries no information
// (s_j = 0) and adds nothing. A mis-modelled valve flow gain or spool lag reads as a supply pressure error
// of the same effect on the flow, which is what the flow compensation needs corrected.
// Real-time safe after construction.
#include <array>

#include "control/controller/stage_types.h"
#include "control/robot/robot_config.h"

namespace strider::controller {

struct SupplyPressureEstimatorSettings {
  double gain = 0.0;       ///< NLMS step per servo period, 0..1; 0: off (the robot config's supply pressure)
  double min_ratio = 0.5;  ///< the estimate is kept within [min_ratio, max_ratio] x the configured pressure
  double max_ratio = 1.1;
  /// The estimate replaces the configured pressure (supply_pressure_Pa()) once it differs from it
  /// by more than this share, and until it is back within half of it; within, the two agree to
  /// the estimate's own accuracy (SIL: +0.3 % on a nominal pump) and the configured figure stays.
  /// 0: the estimate always.
  double deadband_ratio = 0.0;
};

class SupplyPressureEstimator {
 public:
  /// `actuators`: the robot's hydraulic actuators (their supply pressures must agree; throws
  /// std::invalid_argument otherwise, naming the joint, and for settings out of range).
  SupplyPressureEstimator(const std::array<robot::HydraulicActuatorParams, kNumJoints>& actuators,
                          const SupplyPressureEstimatorSettings& settings);

  /// Back to the configured pressure, no previous sample. Real-time safe.
  void reset();

  /// One servo period: `s` the new sample, `spool_in_effect` the valve commands that drove the
  /// valves since the previous sample, dt_s the period. Non-finite readings skip that joint; a
  /// sample not dt_s after the previous one (s.t_s) corrects nothing; one period moves the
  /// estimate by at most gain x the configured pressure. Returns supply_pressure_Pa(). Real-time safe.
  double update(const SensorFrame& s, const JointVector& spool_in_effect, double dt_s);

  /// The supply pressure to use: the estimate, or the configured one while the estimate is
  /// within settings.deadband_ratio of it.
  double supply_pressure_Pa() const { return engaged_ ? p_s_Pa_ : nominal_Pa_; }
  double estimate_Pa() const { return p_s_Pa_; }  ///< the raw estimate
  double configured_supply_pressure_Pa() const { return nominal_Pa_; }

 private:
  std::array<robot::HydraulicActuatorParams, kNumJoints> actuators_;
  SupplyPressureEstimatorSettings settings_;
  double nominal_Pa_ = 0.0;
  double p_s_Pa_ = 0.0;
  bool engaged_ = false;  ///< estimate outside the deadband (supply_pressure_Pa() is the estimate)
  bool have_prev_ = false;
  double t_prev_s_ = 0.0;
  JointVector q_prev_rad_ = JointVector::Zero();
  JointVector p_A_prev_Pa_ = JointVector::Zero(), p_B_prev_Pa_ = JointVector::Zero();
  JointVector spool_ = JointVector::Zero(), spool_rate_1_s_ = JointVector::Zero();  ///< valve model state
};

}  // namespace strider::controller
