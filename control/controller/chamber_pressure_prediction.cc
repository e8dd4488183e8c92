#include "control/controller/chamber_pressure_prediction.h"

#include <algorithm>
#include <cmath>

#include "control/hydraulics/orifice.h"

namespace strider::controller {

ChamberPressures predict_chamber_pressures(const robot::HydraulicActuatorParams& a, double p_A_Pa, double p_B_Pa,
                                           double spool, double q_rad, double qd_rad_s, double dt_s,
                                           double max_substep_s) {
  return predict_chamber_pressures_at_supply(a, a.supply_pressure_Pa, p_A_Pa, p_B_Pa, spool, q_rad, qd_rad_s, dt_s,
                                             max_substep_s);
}

ChamberPressures predict_chamber_pressures_at_supply(const robot::HydraulicActuatorParams& a,
                                                     double supply_pressure_Pa, double p_A_Pa, double p_B_Pa,
                                                     double spool, double q_rad, double qd_rad_s, double dt_s,
                                                     double max_substep_s) {
  ChamberPressures p{p_A_Pa, p_B_Pa};
  if (!std::isfinite(p_A_Pa) || !std::isfinite(p_B_Pa) || !std::isfinite(spool) || !std::isfinite(q_rad) ||
      !std::isfinite(qd_rad_s) || !(dt_s > 0.0) || !(max_substep_s > 0.0) || !(supply_pressure_Pa > 0.0) ||
      !std::isfinite(supply_pressure_Pa))
    return p;
  const double A_A = a.cylinder.area_A_m2(), A_B = a.cylinder.area_B_m2();
  const double K = a.valve.flow_coefficient(), lam = a.valve.laminar_pressure_Pa;
  const double ps = supply_pressure_Pa, pr = a.return_pressure_Pa, beta = a.bulk_modulus_Pa;
  const double C_L = a.leakage_m3_s_Pa;
  // Chamber volumes at the present piston position; the joint moves little in one period.
  const double x_m = std::clamp(a.linkage.piston_position_m(q_rad), 0.0, a.cylinder.stroke_m);
  const double xdot_m_s = a.linkage.moment_arm_m(q_rad) * qd_rad_s;
  const double V_A = a.cylinder.dead_volume_m3 + a.line_volume_m3 + A_A * x_m;
  const double V_B = a.cylinder.dead_volume_m3 + a.line_volume_m3 + A_B * (a.cylinder.stroke_m - x_m);
  const hydraulics::EdgeOpenings e = hydraulics::edge_openings(std::clamp(spool, -1.0, 1.0), a.valve.underlap);

  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / max_substep_s - 1e-9)));
  const double h = dt_s / n;
  for (int i = 0; i < n; ++i) {
    // Each chamber's own flow derivative implicit (the laminar edge near dp = 0 is stiff).
    const double leak = C_L * (p.p_A_Pa - p.p_B_Pa);
    const double f_A = beta / V_A *
                       (hydraulics::chamber_valve_flow(K, e.PA, e.AT, p.p_A_Pa, ps, pr, lam) - A_A * xdot_m_s - leak);
    const double f_B = beta / V_B *
                       (hydraulics::chamber_valve_flow(K, e.PB, e.BT, p.p_B_Pa, ps, pr, lam) + A_B * xdot_m_s + leak);
    const double j_A = beta / V_A * (hydraulics::chamber_valve_flow_slope(K, e.PA, e.AT, p.p_A_Pa, ps, pr, lam) - C_L);
    const double j_B = beta / V_B * (hydraulics::chamber_valve_flow_slope(K, e.PB, e.BT, p.p_B_Pa, ps, pr, lam) - C_L);
    p.p_A_Pa = std::clamp(p.p_A_Pa + h * f_A / (1.0 - h * j_A), 0.0, ps);
    p.p_B_Pa = std::clamp(p.p_B_Pa + h * f_B / (1.0 - h * j_B), 0.0, ps);
  }
  return p;
}

}  // namespace strider::controller
