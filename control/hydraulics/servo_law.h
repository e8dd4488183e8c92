#pragma once
// Hydraulic torque servo law for one joint (1 kHz, striderd's servo thread):
// desired joint torque -> desired piston force (F = tau / r(q)) -> normalised
// force error from the measured chamber pressures (F = p_A A_A - p_B A_B) through
// a PI gain (the set-point carries the modelled seal friction at the piston velocity,
// friction_compensation), plus piston-velocity flow compensation (the spool opening that feeds
// Q = A xdot at the present edge pressure drops, xdot from ServoInput::qd_flow_rad_s), saturated
// to the valve range.
// Real-time safe: no allocation, no throw; bad input is a status.
#include <limits>

#include "control/robot/robot_config.h"

namespace strider::hydraulics {

enum class ServoStatus {
  kOk,
  kSaturated,     ///< spool command clipped at spool_limit (integrator frozen in that direction)
  kBadInput,      ///< NaN/inf input or a moment arm too small: spool 0 (valve to null), integrator kept
};

/// Measurements and set-point for one servo period.
struct ServoInput {
  double tau_des_Nm = 0.0;   ///< desired joint torque
  double q_rad = 0.0;        ///< measured joint angle
  double qd_rad_s = 0.0;     ///< measured joint velocity
  double p_A_Pa = 0.0;       ///< measured cap-side chamber pressure
  double p_B_Pa = 0.0;       ///< measured rod-side chamber pressure
  /// Joint velocity whose piston flow the flow compensation passes (rad/s): qd_rad_s, or a swing
  /// leg's reference velocity (ServoStage). No default: left NaN, update() reports kBadInput.
  double qd_flow_rad_s = std::numeric_limits<double>::quiet_NaN();
};

/// One servo period's result.
struct ServoOutput {
  double spool = 0.0;           ///< valve command, normalised -1..1 (x spool_mA = rated current)
  double force_des_N = 0.0;     ///< desired piston force
  double force_meas_N = 0.0;    ///< measured piston force from pressures
  double spool_feedforward = 0.0;  ///< flow-compensation part of spool
  ServoStatus status = ServoStatus::kOk;
};

/// PI force loop with flow compensation. Construct with the joint's actuator and the gains (setup, not RT).
class HydraulicServoLaw {
 public:
  HydraulicServoLaw(const robot::HydraulicActuatorParams& actuator, const robot::ServoLawParams& gains);

  /// Clears the integrator (e.g. on activate). Real-time safe.
  void reset() { integral_ = 0.0; }

  /// One period of length dt_s. Real-time safe.
  ServoOutput update(const ServoInput& in, double dt_s);

  /// Fraction of the modelled seal friction added to the force set-point from now on (the
  /// constructor's gains.friction_compensation until called), clamped to [0, 1]. Real-time safe.
  void set_friction_compensation(double fraction);

  /// Supply pressure the flow compensation inverts the orifice equation at from now on (the
  /// constructor's actuator.supply_pressure_Pa until called; an estimate of the pump's pressure,
  /// control/controller/supply_pressure_estimator.h). Non-finite or not above the return
  /// pressure: ignored. The force-error normaliser stays at the configured pressure. Real-time safe.
  void set_supply_pressure(double supply_pressure_Pa);
  double supply_pressure_Pa() const { return supply_Pa_; }

  /// Piston force at full opening against a blocked load (p_s A_A - p_r A_B), N: the error normaliser.
  double stall_force_N() const { return stall_force_N_; }

 private:
  robot::HydraulicActuatorParams act_;
  robot::ServoLawParams gains_;
  double area_A_m2_, area_B_m2_, K_, stall_force_N_;
  double supply_Pa_;  ///< used by the flow compensation
  double integral_ = 0.0;
};

}  // namespace strider::hydraulics
