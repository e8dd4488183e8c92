#include "sim_plant/hydraulics/hydraulic_actuator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/hydraulics/orifice.h"

namespace strider::plant {

using hydraulics::chamber_valve_flow;
using hydraulics::chamber_valve_flow_slope;

HydraulicActuator::HydraulicActuator(const robot::HydraulicActuatorParams& params, double max_substep_s)
    : p_(params),
      area_A_m2_(params.cylinder.area_A_m2()),
      area_B_m2_(params.cylinder.area_B_m2()),
      K_(params.valve.flow_coefficient()),
      omega_(2.0 * std::numbers::pi * params.valve.bandwidth_Hz),
      max_substep_s_(max_substep_s) {
  reset_to_force(0.0);
}

void HydraulicActuator::reset(double p_A_Pa, double p_B_Pa, double spool) {
  state_ = HydraulicActuatorState{};
  state_.spool = std::clamp(spool, -1.0, 1.0);
  state_.p_A_Pa = std::clamp(p_A_Pa, 0.0, p_.supply_pressure_Pa);
  state_.p_B_Pa = std::clamp(p_B_Pa, 0.0, p_.supply_pressure_Pa);
  state_.force_N = hydraulic_force_N();
}

void HydraulicActuator::reset_to_force(double force_N) {
  // p_A A_A - p_B A_B = F and p_A + p_B = p_s + p_r.
  const double sum = p_.supply_pressure_Pa + p_.return_pressure_Pa;
  const double pA = (force_N + sum * area_B_m2_) / (area_A_m2_ + area_B_m2_);
  reset(pA, sum - pA);
}

double HydraulicActuator::step(double spool_cmd, double q_rad, double qd_rad_s, double dt_s) {
  const double r_m = p_.linkage.moment_arm_m(q_rad);
  const double force = step_piston(spool_cmd, p_.linkage.piston_position_m(q_rad), r_m * qd_rad_s, dt_s);
  state_.torque_Nm = r_m * force;
  return state_.torque_Nm;
}

double HydraulicActuator::step_piston(double spool_cmd, double x_m, double xdot_m_s, double dt_s) {
  const double cmd = std::isfinite(spool_cmd) ? std::clamp(spool_cmd, -1.0, 1.0) : 0.0;
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / max_substep_s_ - 1e-9)));
  const double h = dt_s / n;
  for (int i = 0; i < n; ++i) substep(cmd, x_m, xdot_m_s, h);
  // Seal friction (smoothed Coulomb + viscous) opposes the piston velocity.
  state_.force_N = hydraulic_force_N() - p_.friction.force_N(xdot_m_s);
  return state_.force_N;
}

void HydraulicActuator::substep(double cmd, double x_m, double xdot_m_s, double h) {
  // Spool: 1st order (implicit Euler) or 2nd order (semi-implicit Euler), stopped at +-1.
  auto& s = state_;
  if (p_.valve.order == 1) {
    s.spool = (s.spool + h * omega_ * cmd) / (1.0 + h * omega_);
    s.spool_rate_1_s = 0.0;
  } else {
    const double z = p_.valve.damping_ratio;
    s.spool_rate_1_s += h * (omega_ * omega_ * (cmd - s.spool) - 2.0 * z * omega_ * s.spool_rate_1_s);
    s.spool += h * s.spool_rate_1_s;
  }
  if (std::abs(s.spool) > 1.0) {
    s.spool = std::copysign(1.0, s.spool);
    s.spool_rate_1_s = 0.0;
  }

  // Chamber volumes from the piston position (held within the stroke).
  const double stroke = p_.cylinder.stroke_m;
  const double x = std::clamp(x_m, 0.0, stroke);
  const double v0 = p_.cylinder.dead_volume_m3 + p_.line_volume_m3;
  const double VA = v0 + area_A_m2_ * x;
  const double VB = v0 + area_B_m2_ * (stroke - x);

  // Flows and their self-derivatives for the linearly implicit pressure update.
  const auto e = hydraulics::edge_openings(s.spool, p_.valve.underlap);
  const double ps = p_.supply_pressure_Pa, pr = p_.return_pressure_Pa, lam = p_.valve.laminar_pressure_Pa;
  const double CL = p_.leakage_m3_s_Pa;
  const double leak = CL * (s.p_A_Pa - s.p_B_Pa);
  const double fA = chamber_valve_flow(K_, e.PA, e.AT, s.p_A_Pa, ps, pr, lam) - area_A_m2_ * xdot_m_s - leak;
  const double fB = chamber_valve_flow(K_, e.PB, e.BT, s.p_B_Pa, ps, pr, lam) + area_B_m2_ * xdot_m_s + leak;
  const double dfA = chamber_valve_flow_slope(K_, e.PA, e.AT, s.p_A_Pa, ps, pr, lam) - CL;
  const double dfB = chamber_valve_flow_slope(K_, e.PB, e.BT, s.p_B_Pa, ps, pr, lam) - CL;
  const double cA = p_.bulk_modulus_Pa / VA, cB = p_.bulk_modulus_Pa / VB;
  s.p_A_Pa = std::clamp(s.p_A_Pa + h * cA * fA / (1.0 - h * cA * dfA), 0.0, ps);
  s.p_B_Pa = std::clamp(s.p_B_Pa + h * cB * fB / (1.0 - h * cB * dfB), 0.0, ps);
}

}  // namespace strider::plant
