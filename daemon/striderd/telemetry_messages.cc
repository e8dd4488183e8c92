#include "daemon/striderd/telemetry_messages.h"

namespace strider::daemon {
namespace {

template <class V>
void put3(double (&dst)[3], const V& v) {
  for (int i = 0; i < 3; ++i) dst[i] = v[i];
}

template <class V>
void put8(double (&dst)[8], const V& v) {
  for (int i = 0; i < 8; ++i) dst[i] = v[i];
}

dds::HistogramSummaryMsg histogram_message(const LatencySummary& s) {
  dds::HistogramSummaryMsg m;
  m.count = s.count;
  m.p50_us = s.p50_us;
  m.p99_us = s.p99_us;
  m.max_us = s.max_us;
  return m;
}

}  // namespace

dds::RobotStateMsg state_message(const ServoSnapshot& s) {
  static_assert(static_cast<int>(SupervisorState::kEstop) == static_cast<int>(dds::RobotMode::kEstop));
  dds::RobotStateMsg m;
  m.tick = s.tick;
  m.t_s = s.t_s;
  m.mode = static_cast<dds::RobotMode>(s.state);
  m.active_faults = s.active_faults;
  const estimation::BaseState& b = s.est.base;
  put3(m.p_WB_m, b.p_WB);
  put3(m.rpy_WB_rad, b.rpy_rad);
  put3(m.v_WB_W_mps, b.v_WB_W);
  put3(m.w_WB_B_radps, b.w_WB_B);
  put8(m.q_rad, s.sensors.q_rad);
  put8(m.qd_radps, s.sensors.qd_rad_s);
  put8(m.tau_meas_Nm, s.est.tau_meas_Nm);
  put8(m.p_A_Pa, s.sensors.p_A_Pa);
  put8(m.p_B_Pa, s.sensors.p_B_Pa);
  for (int f = 0; f < 2; ++f) {
    m.stance[f] = s.stance[f];
    for (int i = 0; i < 4; ++i) m.f_c_est_W[4 * f + i] = s.est.f_c_est[f][i];
  }
  m.cmd_vx_mps = s.cmd.vx_mps;
  m.cmd_vy_mps = s.cmd.vy_mps;
  m.cmd_wz_radps = s.cmd.wz_radps;
  return m;
}

dds::ControllerStateMsg controller_message(const LogRecord& r) {
  dds::ControllerStateMsg m;
  m.tick = r.tick;
  m.t_s = r.t_s;
  for (int i = 0; i < 8; ++i) {
    m.f_mpc_W[i] = r.f_mpc[i];
    m.delta_f_c_W[i] = r.f_total[i] - r.f_mpc[i];
  }
  for (int i = 0; i < 6; ++i) {
    m.task_error[i] = r.thoc_level_residual[i];
    m.foothold_W_m[i] = r.foothold_W[i];
  }
  m.stance[0] = r.stance[0] != 0;
  m.stance[1] = r.stance[1] != 0;
  m.mpc_solve_us = r.mpc_solve_us;
  m.thoc_solve_us = r.thoc_solve_us;
  m.mpc_status = r.mpc_status;
  m.thoc_status = r.thoc_status;
  m.plan_age_ms = r.plan_age_ms;
  m.supply_pressure_Pa = r.supply_pressure_Pa;
  return m;
}

dds::ThreadTimingMsg thread_timing_message(const ThreadStats& stats, ThreadTimingWindows& windows) {
  dds::ThreadTimingMsg m;
  m.cycles = stats.cycles.load(std::memory_order_relaxed);
  m.overruns = stats.overruns.load(std::memory_order_relaxed);
  m.latency_us = histogram_message(stats.latency_us.summary());
  m.compute_us = histogram_message(stats.compute_us.summary());
  m.latency_window_us = histogram_message(windows.latency.advance(stats.latency_us));
  m.compute_window_us = histogram_message(windows.compute.advance(stats.compute_us));
  return m;
}

}  // namespace strider::daemon
