#include "control/hydraulics/servo_law.h"

#include <algorithm>
#include <cmath>

namespace strider::hydraulics {

HydraulicServoLaw::HydraulicServoLaw(const robot::HydraulicActuatorParams& actuator,
                                     const robot::ServoLawParams& gains)
    : act_(actuator),
      gains_(gains),
      area_A_m2_(actuator.cylinder.area_A_m2()),
      area_B_m2_(actuator.cylinder.area_B_m2()),
      K_(actuator.valve.flow_coefficient()),
      stall_force_N_(actuator.supply_pressure_Pa * area_A_m2_ - actuator.return_pressure_Pa * area_B_m2_),
      supply_Pa_(actuator.supply_pressure_Pa) {}

ServoOutput HydraulicServoLaw::update(const ServoInput& in, double dt_s) {
  ServoOutput out;
  const double r_m = act_.linkage.moment_arm_m(in.q_rad);
  if (!std::isfinite(in.tau_des_Nm) || !std::isfinite(in.q_rad) || !std::isfinite(in.qd_rad_s) ||
      !std::isfinite(in.qd_flow_rad_s) || !std::isfinite(in.p_A_Pa) || !std::isfinite(in.p_B_Pa) ||
      !std::isfinite(dt_s) || dt_s <= 0.0 || std::abs(r_m) < 1e-4) {
    out.status = ServoStatus::kBadInput;
    return out;
  }

  // Force set-point and measured force: tau = r F; the hydraulic force must also carry the
  // seal friction at the present piston velocity (feed-forward of the friction model).
  const double v_m_s = r_m * in.qd_rad_s;
  out.force_des_N = in.tau_des_Nm / r_m + gains_.friction_compensation * act_.friction.force_N(v_m_s);
  out.force_meas_N = in.p_A_Pa * area_A_m2_ - in.p_B_Pa * area_B_m2_;
  const double e = (out.force_des_N - out.force_meas_N) / stall_force_N_;

  // Flow compensation: spool that passes Q_A = A_A xdot into A and Q_B = A_B xdot out of B
  // at the present edge drops (orifice equation inverted), averaged over both chambers; xdot is
  // the piston speed of qd_flow_rad_s (the measured motion, or a swing leg's reference).
  const double ps = supply_Pa_, pr = act_.return_pressure_Pa;
  const double lam = act_.valve.laminar_pressure_Pa;
  const double v_flow_m_s = r_m * in.qd_flow_rad_s;
  const double dpA = v_flow_m_s >= 0.0 ? ps - in.p_A_Pa : in.p_A_Pa - pr;
  const double dpB = v_flow_m_s >= 0.0 ? in.p_B_Pa - pr : ps - in.p_B_Pa;
  const double xA = area_A_m2_ * v_flow_m_s / (K_ * std::sqrt(std::max(dpA, lam)));
  const double xB = area_B_m2_ * v_flow_m_s / (K_ * std::sqrt(std::max(dpB, lam)));
  out.spool_feedforward = gains_.flow_compensation * 0.5 * (xA + xB);

  // PI on the normalised force error; the integrator is frozen while the output
  // saturates in the direction it would push (anti-windup).
  const double lim = gains_.spool_limit;
  const double unsat = gains_.kp * e + integral_ + out.spool_feedforward;
  const bool pushing_sat = (unsat > lim && e > 0.0) || (unsat < -lim && e < 0.0);
  if (!pushing_sat)
    integral_ = std::clamp(integral_ + gains_.ki_per_s * e * dt_s, -gains_.integrator_limit, gains_.integrator_limit);
  const double cmd = gains_.kp * e + integral_ + out.spool_feedforward;
  out.spool = std::clamp(cmd, -lim, lim);
  out.status = std::abs(cmd) > lim ? ServoStatus::kSaturated : ServoStatus::kOk;
  return out;
}

void HydraulicServoLaw::set_supply_pressure(double supply_pressure_Pa) {
  if (std::isfinite(supply_pressure_Pa) && supply_pressure_Pa > act_.return_pressure_Pa) supply_Pa_ = supply_pressure_Pa;
}

void HydraulicServoLaw::set_friction_compensation(double fraction) {
  gains_.friction_compensation = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
}

}  // namespace strider::hydraulics
