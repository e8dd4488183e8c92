#pragma once
// Hydraulic joint actuator model (plant side): servo-valve spool dynamics, four-way
// orifice flows from supply/return, chamber pressure dynamics
//   dp_A/dt = beta / V_A(x) (Q_A - A_A xdot - C_L (p_A - p_B))
//   dp_B/dt = beta / V_B(x) (Q_B + A_B xdot + C_L (p_A - p_B))
// with V = dead + line + chamber volume, piston friction, and the slider-crank
// linkage (xdot = r(q) qdot, tau = r(q) F). Pressures are integrated with
// linearly implicit Euler substeps and clamped to [0, p_supply] (cavitation
// floor; relief at supply). Pure C++, real-time safe after construction.
#include "control/robot/robot_config.h"

namespace strider::plant {

/// Internal state of one actuator (spool normalised -1..1, pressures gauge Pa).
struct HydraulicActuatorState {
  double spool = 0.0;            ///< spool position, normalised
  double spool_rate_1_s = 0.0;   ///< d spool / dt (2nd-order spool only)
  double p_A_Pa = 0.0;           ///< cap-side chamber
  double p_B_Pa = 0.0;           ///< rod-side chamber
  double force_N = 0.0;          ///< piston force after friction, extension positive (last step)
  double torque_Nm = 0.0;        ///< joint torque r(q) force_N (last step)
};

/// One joint's actuator. Model = params (constant), state inside.
class HydraulicActuator {
 public:
  /// max_substep_s bounds the internal integration step (default 25 us).
  explicit HydraulicActuator(const robot::HydraulicActuatorParams& params, double max_substep_s = 25e-6);

  /// Spool at rest at `spool`, pressures set; not RT-critical but allocation-free.
  void reset(double p_A_Pa, double p_B_Pa, double spool = 0.0);
  /// Pressures that give piston force `force_N` with p_A + p_B = p_s + p_r (hold at null).
  void reset_to_force(double force_N);

  /// Advance by dt_s with joint angle/velocity held (piston level: x, xdot from the linkage).
  /// Returns the joint torque, N m. Real-time safe.
  double step(double spool_cmd, double q_rad, double qd_rad_s, double dt_s);

  /// Piston-level step for tests and rigs: x in [0, stroke], xdot in m/s. Returns piston force, N.
  double step_piston(double spool_cmd, double x_m, double xdot_m_s, double dt_s);

  const HydraulicActuatorState& state() const { return state_; }
  const robot::HydraulicActuatorParams& params() const { return p_; }

  /// Hydraulic force p_A A_A - p_B A_B (before friction), N.
  double hydraulic_force_N() const { return state_.p_A_Pa * area_A_m2_ - state_.p_B_Pa * area_B_m2_; }

 private:
  void substep(double spool_cmd, double x_m, double xdot_m_s, double h);

  robot::HydraulicActuatorParams p_;
  double area_A_m2_, area_B_m2_, K_, omega_;
  double max_substep_s_;
  HydraulicActuatorState state_;
};

}  // namespace strider::plant
