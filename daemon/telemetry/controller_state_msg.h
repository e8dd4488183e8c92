#pragma once
// ControllerStateMsg: the cascade's internals as carried on DDS "strider/controller" (IDL
// strider_msgs::ControllerState; frames and units there). Plain fixed-size data, no DDS types.
#include <cstdint>

namespace strider::dds {

/// One controller sample (100 Hz). Wrenches per foot [tau_yaw N m, f_x, f_y, f_z N], left then right, W.
struct ControllerStateMsg {
  std::int64_t tick = 0;
  double t_s = 0.0;                    ///< daemon time, s
  std::int64_t t_publish_unix_ns = 0;  ///< CLOCK_REALTIME at publish, ns
  double f_mpc_W[8] = {};              ///< MPC wrench (eq. 16d)
  double delta_f_c_W[8] = {};          ///< THOC relaxation delta f_c (eq. 31)
  double task_error[6] = {};           ///< THOC residual per level 1..6
  double foothold_W_m[6] = {};         ///< desired contact points (eq. 17), left xyz, right xyz
  bool stance[2] = {};
  double mpc_solve_us = 0.0;
  double thoc_solve_us = 0.0;
  std::uint8_t mpc_status = 0;         ///< 0 = ok
  std::uint8_t thoc_status = 0;        ///< 0 = ok
  double plan_age_ms = 0.0;
  double supply_pressure_Pa = 0.0;     ///< the servo's supply pressure in use (estimate or configured)
};

}  // namespace strider::dds
