#pragma once
// Turbulent orifice flow through one servo-valve metering edge and the four-way
// valve's chamber flows. Pure functions, real-time safe.
#include <algorithm>
#include <cmath>

namespace strider::hydraulics {

/// Flow through one edge, m^3/s: Q = K x sign(dp) sqrt(|dp|) for |dp| >= dp_lam, linear
/// (K x dp / sqrt(dp_lam)) below, so dQ/ddp stays bounded at dp = 0. x <= 0 is a closed edge.
inline double orifice_flow(double K, double opening, double dp_Pa, double laminar_Pa) {
  if (opening <= 0.0) return 0.0;
  const double a = std::abs(dp_Pa);
  const double root = a >= laminar_Pa ? std::sqrt(a) : a / std::sqrt(laminar_Pa);
  return std::copysign(K * opening * root, dp_Pa);
}

/// d orifice_flow / d dp, m^3/s/Pa (>= 0).
inline double orifice_flow_slope(double K, double opening, double dp_Pa, double laminar_Pa) {
  if (opening <= 0.0) return 0.0;
  const double a = std::abs(dp_Pa);
  return a >= laminar_Pa ? K * opening / (2.0 * std::sqrt(a)) : K * opening / std::sqrt(laminar_Pa);
}

/// Edge openings of a four-way spool at normalised position x in [-1, 1] with underlap u:
/// P->A and B->T open for x > -u, P->B and A->T for x < u.
struct EdgeOpenings {
  double PA, AT, PB, BT;
};
inline EdgeOpenings edge_openings(double spool, double underlap) {
  return {std::max(0.0, underlap + spool), std::max(0.0, underlap - spool), std::max(0.0, underlap - spool),
          std::max(0.0, underlap + spool)};
}

/// Net valve flow into a chamber fed by edge `in` from supply and drained by edge `out` to return, m^3/s.
inline double chamber_valve_flow(double K, double in, double out, double p_Pa, double supply_Pa, double return_Pa,
                                 double laminar_Pa) {
  return orifice_flow(K, in, supply_Pa - p_Pa, laminar_Pa) - orifice_flow(K, out, p_Pa - return_Pa, laminar_Pa);
}

/// d chamber_valve_flow / dp, m^3/s/Pa (<= 0).
inline double chamber_valve_flow_slope(double K, double in, double out, double p_Pa, double supply_Pa,
                                       double return_Pa, double laminar_Pa) {
  return -orifice_flow_slope(K, in, supply_Pa - p_Pa, laminar_Pa) -
         orifice_flow_slope(K, out, p_Pa - return_Pa, laminar_Pa);
}

}  // namespace strider::hydraulics
