#pragma once
// One row of striderd's controller log (100 Hz by default): what the controller estimated,
// planned and commanded at a servo tick. The servo thread fills it from the buffers it
// already holds and pushes it into a lock-free ring; the telemetry thread writes it as CSV
// (daemon_log.h). Fixed size.
#include <array>
#include <cstdint>

namespace strider::daemon {

struct LogRecord {
  std::int64_t tick = 0;
  double t_s = 0.0;
  std::uint8_t state = 0;                 ///< SupervisorState
  std::uint32_t active_faults = 0;
  std::array<double, 3> cmd{};            ///< vx, vy, wz as given to the controller
  std::array<double, 3> v_est_W{};        ///< estimated base velocity, W
  double z_est_m = 0.0;
  std::array<double, 3> rpy_est_rad{};
  std::array<double, 8> f_mpc{};          ///< [tau_yaw, fx, fy, fz] left, right (MPC plan used by THOC)
  std::array<double, 8> f_total{};        ///< MPC + THOC relaxation
  std::array<double, 8> tau_Nm{};         ///< THOC joint torques in use
  std::array<double, 8> tau_meas_Nm{};    ///< from the chamber pressures
  std::array<double, 8> spool{};          ///< valve commands sent
  std::array<std::uint8_t, 2> stance{};
  std::array<double, 2> fz_est_N{};
  std::array<double, 6> p_WA{};           ///< contact points, W (l xyz, r xyz)
  std::array<double, 6> foothold_W{};
  std::array<double, 6> thoc_level_residual{};
  double thoc_yaw_residual = 0.0;         ///< THOC's base yaw row (below the swing foot), rad/s^2
  double plan_age_ms = 0.0;
  double thoc_solve_us = 0.0, mpc_solve_us = 0.0;
  std::uint8_t mpc_status = 0;            ///< MpcStatus of the plan in use (0 = ok)
  std::uint8_t thoc_status = 0;           ///< THOC status (0 = ok)
  double supply_pressure_Pa = 0.0;        ///< the servo's supply pressure in use (its estimate, or the configured one)
};

}  // namespace strider::daemon
