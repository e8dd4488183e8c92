#pragma once
// Chamber pressures one servo period ahead, for the servo law on a bus that applies its
// command a period late (docs/can-protocol.md "Cycle": the nodes apply a leg command at the
// next SYNC). The servo at tick k reads the pressures at t_k, but its command acts over
// [t_(k+1), t_(k+2)], while the command of tick k - 1 drives the valve over [t_k, t_(k+1)].
// Integrating the chamber equations (docs/plant.md, "Hydraulic actuator") over that period
// with the command in effect gives the pressures at t_(k+1), where the new command starts:
// the servo law then closes its loop as if the command acted at once (a one-step state
// predictor for the known input delay). Pure function, real-time safe.
#include "control/robot/robot_config.h"

namespace strider::controller {

struct ChamberPressures {
  double p_A_Pa = 0.0;  ///< cap side, gauge
  double p_B_Pa = 0.0;  ///< rod side, gauge
};

/// Pressures after dt_s with the valve at `spool` (-1..1, the command the node applies now;
/// its spool lag is left out: the servo gains were set with it in the loop), the joint at
/// q_rad moving at qd_rad_s (piston xdot = r(q) qd): dp_A/dt = beta / V_A (Q_A - A_A xdot -
/// C_L (p_A - p_B)), dp_B/dt = beta / V_B (Q_B + A_B xdot + C_L (p_A - p_B)), four-edge valve
/// with underlap (control/hydraulics/orifice.h), linearly implicit Euler substeps of at most
/// max_substep_s, pressures kept in [0, p_s]. Non-finite input returns the measured pressures.
ChamberPressures predict_chamber_pressures(const robot::HydraulicActuatorParams& actuator, double p_A_Pa,
                                           double p_B_Pa, double spool, double q_rad, double qd_rad_s, double dt_s,
                                           double max_substep_s = 1e-4);

/// The same with the valve fed at supply_pressure_Pa instead of actuator.supply_pressure_Pa (an
/// estimate of the pump's pressure: supply_pressure_estimator.h); pressures kept in [0, that].
ChamberPressures predict_chamber_pressures_at_supply(const robot::HydraulicActuatorParams& actuator,
                                                     double supply_pressure_Pa, double p_A_Pa, double p_B_Pa,
                                                     double spool, double q_rad, double qd_rad_s, double dt_s,
                                                     double max_substep_s = 1e-4);

}  // namespace strider::controller
