// Hydraulic actuator model against analytic steady states of the orifice bridge,
// the no-load piston speed, the stall torque, the spool's 2nd-order response.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/robot/load_robot_config.h"
#include "sim_plant/hydraulics/hydraulic_actuator.h"
#include "sim_plant/hydraulics/torque_source.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/test_paths.h"

namespace strider::plant {
namespace {

robot::HydraulicActuatorParams knee() {
  static const robot::RobotConfig cfg = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  return cfg.actuators[3];  // l_knee
}

// Runs the blocked piston (x mid-stroke, xdot = 0) for `t_s` at constant spool.
HydraulicActuator blocked(const robot::HydraulicActuatorParams& p, double spool, double t_s) {
  HydraulicActuator a(p);
  for (int i = 0; i < static_cast<int>(t_s / 1e-3); ++i) a.step_piston(spool, 0.5 * p.cylinder.stroke_m, 0.0, 1e-3);
  return a;
}

// Inside the underlap both edges of a chamber are open; without leakage each chamber
// balances K(u+x) sqrt(ps - p) = K(u-x) sqrt(p - pr) independently.
TEST(HydraulicActuator, BlockedPistonInsideUnderlapSettlesToBridge) {
  auto p = knee();
  p.leakage_m3_s_Pa = 0.0;
  const double u = p.valve.underlap, x = 0.4 * u, ps = p.supply_pressure_Pa, pr = p.return_pressure_Pa;
  const double wi = (u + x) * (u + x), wo = (u - x) * (u - x);
  const double pA = (wi * ps + wo * pr) / (wi + wo);
  const double pB = (wo * ps + wi * pr) / (wi + wo);
  const auto a = blocked(p, x, 3.0);
  // Both edge drops are > 1 MPa, far above the 0.1 MPa laminar band, so the
  // regularisation is inactive; 1 kPa (5e-5 of supply) is the residue of the exponential
  // approach after 3 s (the null flow gain with a 0.2 % underlap is small).
  EXPECT_NEAR(a.state().p_A_Pa, pA, 1e3);
  EXPECT_NEAR(a.state().p_B_Pa, pB, 1e3);
}

TEST(HydraulicActuator, NullSpoolHoldsMidPressure) {
  const auto p = knee();
  HydraulicActuator a(p);
  a.reset(p.supply_pressure_Pa, p.return_pressure_Pa);  // start far from the bridge point
  for (int i = 0; i < 3000; ++i) a.step_piston(0.0, 0.02, 0.0, 1e-3);
  const double mid = 0.5 * (p.supply_pressure_Pa + p.return_pressure_Pa);
  EXPECT_NEAR(a.state().p_A_Pa, mid, 1e3);  // symmetric bridge; same 1 kPa residue as above
  EXPECT_NEAR(a.state().p_B_Pa, mid, 1e3);
}

// Spool beyond the underlap with internal leakage: K(u+x) sqrt(d) = C_L (ps - pr - 2d), d = ps - pA = pB - pr.
double leak_bridge_drop(const robot::HydraulicActuatorParams& p, double x) {
  const double K = p.valve.flow_coefficient() * (p.valve.underlap + x), CL = p.leakage_m3_s_Pa;
  const double s = (-K + std::sqrt(K * K + 8.0 * CL * CL * (p.supply_pressure_Pa - p.return_pressure_Pa))) / (4.0 * CL);
  return s * s;
}

TEST(HydraulicActuator, BlockedPistonWithLeakageSettlesToBridge) {
  auto p = knee();
  p.leakage_m3_s_Pa = 2e-12;  // 10x the YAML value so the leak drop (~ 0.2 MPa) is well resolved
  const double x = 0.3, d = leak_bridge_drop(p, x);
  ASSERT_GT(d, p.valve.laminar_pressure_Pa);  // analytic formula assumes the turbulent branch
  const auto a = blocked(p, x, 0.5);
  EXPECT_NEAR(a.state().p_A_Pa, p.supply_pressure_Pa - d, 0.01 * d);  // 1 % of the drop being tested
  EXPECT_NEAR(a.state().p_B_Pa, p.return_pressure_Pa + d, 0.01 * d);
}

TEST(HydraulicActuator, StallTorqueIsSupplyPressureTimesAreaTimesArm) {
  const auto p = knee();
  const double q = 1.0;
  for (const double spool : {1.0, -1.0}) {
    HydraulicActuator a(p);
    double tau = 0.0;
    for (int i = 0; i < 300; ++i) tau = a.step(spool, q, 0.0, 1e-3);
    const double d = leak_bridge_drop(p, 1.0);  // YAML leakage: d ~ 2 kPa, below the laminar band
    const double r = p.linkage.moment_arm_m(q);
    const double AA = p.cylinder.area_A_m2(), AB = p.cylinder.area_B_m2();
    const double ps = p.supply_pressure_Pa, pr = p.return_pressure_Pa;
    const double expect = spool > 0 ? (ps * AA - pr * AB) * r : -(ps * AB - pr * AA) * r;
    // The leak drop d (a few kPa, bounded by the turbulent formula from above) times A r
    // is < 0.1 N m; 0.5 N m = 0.15 % of stall covers it.
    EXPECT_NEAR(tau, expect, 0.5) << "spool " << spool << " leak drop " << d;
    EXPECT_GT(std::abs(tau), 250.0);
  }
}

// Free piston of mass m with no load or friction: steady speed from the orifice equations,
// Q_A = K(u+x) sqrt(ps - pA) = A_A v, Q_B = K(u+x) sqrt(pB - pr) = A_B v, pA A_A = pB A_B.
TEST(HydraulicActuator, NoLoadSpeedIsOrificeFlowOverArea) {
  auto p = knee();
  p.leakage_m3_s_Pa = 0.0;
  p.friction.viscous_N_s_m = 0.0;
  p.friction.coulomb_N = 0.0;
  const double AA = p.cylinder.area_A_m2(), AB = p.cylinder.area_B_m2(), al = AB / AA;
  const double ps = p.supply_pressure_Pa, pr = p.return_pressure_Pa;
  for (const double spool : {0.5, -0.5}) {
    HydraulicActuator a(p);
    const double m_kg = 5.0, dt = 1e-5;
    double x = 0.5 * p.cylinder.stroke_m, v = 0.0;
    for (int i = 0; i < 4000; ++i) {  // 40 ms; x moves < 25 mm
      const double F = a.step_piston(spool, x, v, dt);
      v += dt * F / m_kg;
      x += dt * v;
    }
    const double K = p.valve.flow_coefficient() * (p.valve.underlap + std::abs(spool));
    double v_expect;
    if (spool > 0) {
      const double pA = al * (al * al * ps + pr) / (1 + al * al * al);
      v_expect = K * std::sqrt(ps - pA) / AA;
    } else {  // retraction: roles of A and B swap, ratio 1/al
      const double be = AA / AB, pB = be * (be * be * ps + pr) / (1 + be * be * be);
      v_expect = -K * std::sqrt(ps - pB) / AB;
    }
    // The piston still accelerates slightly as volumes change; 1 % covers the
    // residual oscillation of the 5 kg / oil-spring system after 40 ms.
    EXPECT_NEAR(v, v_expect, 0.01 * std::abs(v_expect)) << "spool " << spool;
  }
}

TEST(HydraulicActuator, PressuresStayBetweenZeroAndSupply) {
  const auto p = knee();
  HydraulicActuator a(p);
  // Valve shut hard one way while the piston is driven fast the other way.
  for (int i = 0; i < 200; ++i) {
    a.step_piston(1.0, 0.05, -2.0, 1e-3);
    ASSERT_GE(a.state().p_A_Pa, 0.0);
    ASSERT_LE(a.state().p_A_Pa, p.supply_pressure_Pa);
    ASSERT_GE(a.state().p_B_Pa, 0.0);
    ASSERT_LE(a.state().p_B_Pa, p.supply_pressure_Pa);
  }
}

TEST(HydraulicActuator, SecondOrderSpoolFollowsAnalyticStepResponse) {
  const auto p = knee();
  HydraulicActuator a(p);
  const double w = 2 * std::numbers::pi * p.valve.bandwidth_Hz, z = p.valve.damping_ratio;
  const double wd = w * std::sqrt(1 - z * z);
  for (int i = 1; i <= 40; ++i) {
    a.step_piston(0.5, 0.05, 0.0, 1e-4);
    const double t = i * 1e-4;
    const double y = 0.5 * (1 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
    // Semi-implicit Euler at h = 25 us (w h = 0.03) has a phase error of order w h / 2; 0.01 = 2 % of the step.
    EXPECT_NEAR(a.state().spool, y, 0.01) << "t = " << t;
  }
}

TEST(HydraulicActuator, SubstepRefinementConverges) {
  // Same moving-piston run with 25 us and 2.5 us substeps: the default step is converged.
  const auto p = knee();
  HydraulicActuator coarse(p), fine(p, 2.5e-6);
  for (int i = 0; i < 100; ++i) {
    const double t = i * 1e-3, x = 0.05 + 0.02 * std::sin(10 * t), v = 0.2 * std::cos(10 * t);
    const double s = 0.3 * std::sin(30 * t);
    coarse.step_piston(s, x, v, 1e-3);
    fine.step_piston(s, x, v, 1e-3);
  }
  // Linearly implicit Euler is first order: 10x finer step -> error ~ 0.9 x the coarse
  // error; 0.1 MPa (0.5 % of supply) bounds it for the 25 us step.
  EXPECT_NEAR(coarse.state().p_A_Pa, fine.state().p_A_Pa, 1e5);
  EXPECT_NEAR(coarse.state().p_B_Pa, fine.state().p_B_Pa, 1e5);
}

TEST(HydraulicActuator, StepDoesNotAllocate) {
  HydraulicActuator a(knee());
  test::AllocationGuard guard;
  for (int i = 0; i < 100; ++i) a.step(0.2, 1.0, 0.5, 1e-3);
  EXPECT_EQ(guard.count(), 0u);
}

TEST(LaggedTorqueSource, FirstOrderLagAndLimits) {
  LaggedTorqueSource s(300.0, 0.005, 14.0);
  double tau = 0;
  for (int i = 0; i < 5; ++i) tau = s.step(100.0, 0.0, 1e-3);
  EXPECT_NEAR(tau, 100.0 * (1 - std::exp(-5e-3 / 0.005)), 1e-9);  // exact discretisation
  for (int i = 0; i < 200; ++i) tau = s.step(1000.0, 0.0, 1e-3);
  EXPECT_NEAR(tau, 300.0, 1e-6);                                  // effort limit
  for (int i = 0; i < 200; ++i) tau = s.step(200.0, 20.0, 1e-3);
  EXPECT_NEAR(tau, 0.0, 1e-6);                                     // over speed: no torque along motion
}

}  // namespace
}  // namespace strider::plant
