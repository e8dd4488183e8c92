#include "tools/monitor/live_view.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "daemon/telemetry/bounded_string.h"

namespace strider::monitor {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char b[256];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(b, sizeof b, f, ap);
  va_end(ap);
  return b;
}

std::string thread_line(const char* name, const dds::ThreadTimingMsg& t, double window_s) {
  const double hz = window_s > 0.0 ? static_cast<double>(t.latency_window_us.count) / window_s : 0.0;
  return fmt("  %-6s %6.0f  %6.0f %6.0f %7.0f   %6.0f %6.0f   %8llu", name, hz, t.latency_window_us.p50_us,
             t.latency_window_us.p99_us, t.latency_us.max_us, t.compute_window_us.p50_us, t.compute_window_us.p99_us,
             static_cast<unsigned long long>(t.overruns));
}

}  // namespace

void LiveView::update(const TelemetrySamples& s, double wall_s) {
  if (!s.state.empty()) {
    state_ = s.state.back();
    have_state_ = true;
  }
  if (!s.controller.empty()) {
    controller_ = s.controller.back();
    have_controller_ = true;
  }
  if (!s.timing.empty()) {
    timing_ = s.timing.back();
    have_timing_ = true;
  }
  for (const dds::FaultEventMsg& f : s.faults) {
    faults_.push_front(f);
    ++fault_count_;
  }
  while (faults_.size() > static_cast<std::size_t>(kFaultLines)) faults_.pop_back();
  state_n_ += static_cast<int>(s.state.size());
  controller_n_ += static_cast<int>(s.controller.size());
  if (rate_t0_s_ < 0.0) rate_t0_s_ = wall_s;
  if (wall_s - rate_t0_s_ >= 1.0) {
    state_hz_ = state_n_ / (wall_s - rate_t0_s_);
    controller_hz_ = controller_n_ / (wall_s - rate_t0_s_);
    state_n_ = controller_n_ = 0;
    rate_t0_s_ = wall_s;
  }
}

std::vector<std::string> LiveView::render(const std::string& title) const {
  std::vector<std::string> L;
  const dds::RobotStateMsg& s = state_;
  if (have_state_)
    L.push_back(fmt("%-30.30s t %9.3f s   mode %-10s faults %08x", title.c_str(), s.t_s, dds::to_string(s.mode),
                    static_cast<unsigned>(s.active_faults)));
  else
    L.push_back(fmt("%-30.30s waiting for strider/state ...", title.c_str()));
  L.push_back(std::string(kWidth - 1, '-'));
  // Velocity: commanded (heading frame) against estimated (W; heading = W at yaw ~ 0, shown
  // rotated into the heading frame so the columns compare).
  const double c = std::cos(s.rpy_WB_rad[2]), sn = std::sin(s.rpy_WB_rad[2]);
  const double vx_h = c * s.v_WB_W_mps[0] + sn * s.v_WB_W_mps[1];
  const double vy_h = -sn * s.v_WB_W_mps[0] + c * s.v_WB_W_mps[1];
  const double wz_W = s.w_WB_B_radps[2];  // ~ yaw rate for small roll / pitch
  L.push_back("velocity (heading frame)   commanded    estimated");
  L.push_back(fmt("  vx  m/s                  %8.3f     %8.3f", s.cmd_vx_mps, vx_h));
  L.push_back(fmt("  vy  m/s                  %8.3f     %8.3f", s.cmd_vy_mps, vy_h));
  L.push_back(fmt("  wz  rad/s                %8.3f     %8.3f", s.cmd_wz_radps, wz_W));
  L.push_back(fmt("height %6.3f m    roll %6.2f deg   pitch %6.2f deg   yaw %7.2f deg", s.p_WB_m[2],
                  s.rpy_WB_rad[0] * kDeg, s.rpy_WB_rad[1] * kDeg, s.rpy_WB_rad[2] * kDeg));
  L.push_back("foot     stance   fz est N   fz MPC N   fz MPC+THOC N   fx est N   fy est N");
  const char* feet[2] = {"left", "right"};
  for (int f = 0; f < 2; ++f) {
    const double fz_mpc = have_controller_ ? controller_.f_mpc_W[4 * f + 3] : 0.0;
    const double fz_tot = have_controller_ ? fz_mpc + controller_.delta_f_c_W[4 * f + 3] : 0.0;
    L.push_back(fmt("  %-6s %-6s  %9.1f  %9.1f  %14.1f  %9.1f  %9.1f", feet[f], s.stance[f] ? "stance" : "swing",
                    s.f_c_est_W[4 * f + 3], fz_mpc, fz_tot, s.f_c_est_W[4 * f + 1], s.f_c_est_W[4 * f + 2]));
  }
  L.push_back(fmt("solve  MPC %6.0f us  THOC %6.0f us   status %u/%u   plan age %5.1f ms   supply %5.2f MPa",
                  controller_.mpc_solve_us, controller_.thoc_solve_us, controller_.mpc_status, controller_.thoc_status,
                  controller_.plan_age_ms, 1e-6 * controller_.supply_pressure_Pa));
  L.push_back("thread    rate   latency p50/p99/max us   compute p50/p99   overruns");
  if (have_timing_) {
    L.push_back(thread_line("servo", timing_.servo, timing_.window_s));
    L.push_back(thread_line("thoc", timing_.thoc, timing_.window_s));
    L.push_back(thread_line("mpc", timing_.mpc, timing_.window_s));
  } else {
    L.push_back("  waiting for strider/timing (1 Hz) ...");
    L.push_back("");
    L.push_back("");
  }
  L.push_back(fmt("faults (%zu received, newest first)", fault_count_));
  for (int i = 0; i < kFaultLines; ++i) {
    if (i < static_cast<int>(faults_.size())) {
      const dds::FaultEventMsg& f = faults_[static_cast<std::size_t>(i)];
      L.push_back(fmt("  %9.3f s %-7s %-10.10s %s", f.t_s, f.active ? "raised" : "cleared",
                      std::string(dds::bounded_view(f.source)).c_str(), std::string(dds::bounded_view(f.text)).c_str()));
    } else {
      L.push_back("");
    }
  }
  L.push_back(fmt("rx state %5.0f Hz  controller %4.0f Hz            Ctrl-C quits", state_hz_, controller_hz_));
  while (static_cast<int>(L.size()) < kHeight) L.push_back("");
  L.resize(kHeight);
  for (std::string& l : L)
    if (static_cast<int>(l.size()) > kWidth - 1) l.resize(kWidth - 1);
  return L;
}

void draw(const std::vector<std::string>& lines) {
  std::string out = "\x1b[H";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    out += lines[i];
    out += "\x1b[K";
    if (i + 1 < lines.size()) out += "\r\n";
  }
  out += "\x1b[J";
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
}

}  // namespace strider::monitor
