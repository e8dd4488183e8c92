#include "daemon/striderd/telemetry_loop.h"

#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "daemon/rt/monotonic_clock.h"
#include "daemon/striderd/daemon.h"
#include "daemon/striderd/servo_loop.h"
#include "daemon/telemetry/bounded_string.h"

namespace strider::daemon {
namespace {

constexpr std::int64_t kTimingPeriodNs = 1'000'000'000;  // strider/timing at 1 Hz, wall clock

// Wall clock for publish-to-receipt latency probes (comparable across processes and hosts
// with synchronised clocks).
std::int64_t unix_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

TelemetryLoop::TelemetryLoop(Daemon& d) : d_(d) {
  const DaemonConfig& c = d.config();
  limits_.max_vx_mps = c.max_vx_mps;
  limits_.max_vy_mps = c.max_vy_mps;
  limits_.max_wz_radps = c.max_wz_radps;
  if (c.dds_enabled && d.options_.dds) {
    dds::DdsSettings s;
    s.domain_id = c.dds_domain_id;
    s.config_file = c.dds_config_xml;
    domain_ = std::make_unique<dds::DdsDomain>(s);
    reader_ = std::make_unique<dds::CommandReader>(*domain_);
    fault_writer_ = std::make_unique<dds::FaultWriter>(*domain_);
    state_writer_ = std::make_unique<dds::StateWriter>(*domain_);
    controller_writer_ = std::make_unique<dds::ControllerWriter>(*domain_);
    timing_writer_ = std::make_unique<dds::TimingWriter>(*domain_);
  }
  last_timing_ns_ = monotonic_ns();
  const std::string& dir = d.options_.log_dir.empty() ? c.log_dir : d.options_.log_dir;
  if (!dir.empty()) {
    // log.dir and --log-dir are created when missing (docs/daemon.md).
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir + ": cannot create the log directory: " + ec.message());
    const std::string csv = dir + "/striderd.csv", faults = dir + "/faults.log";
    csv_ = std::fopen(csv.c_str(), "w");
    if (!csv_) throw std::runtime_error(csv + ": cannot write: " + std::strerror(errno));
    fault_log_ = std::fopen(faults.c_str(), "w");
    if (!fault_log_) throw std::runtime_error(faults + ": cannot write: " + std::strerror(errno));
    std::fputs("tick,t_s,state,active_faults,vx_cmd_mps,vy_cmd_mps,wz_cmd_radps,vx_est_mps,vy_est_mps,vz_est_mps,"
               "z_est_m,roll_est_rad,pitch_est_rad,yaw_est_rad,"
               "mpc_tz_l,mpc_fx_l,mpc_fy_l,mpc_fz_l,mpc_tz_r,mpc_fx_r,mpc_fy_r,mpc_fz_r,"
               "tot_tz_l,tot_fx_l,tot_fy_l,tot_fz_l,tot_tz_r,tot_fx_r,tot_fy_r,tot_fz_r,"
               "tau_0,tau_1,tau_2,tau_3,tau_4,tau_5,tau_6,tau_7,taum_0,taum_1,taum_2,taum_3,taum_4,taum_5,taum_6,taum_7,"
               "spool_0,spool_1,spool_2,spool_3,spool_4,spool_5,spool_6,spool_7,stance_l,stance_r,fz_est_l_N,fz_est_r_N,"
               "ankle_x_l,ankle_y_l,ankle_z_l,ankle_x_r,ankle_y_r,ankle_z_r,hold_x_l,hold_y_l,hold_z_l,hold_x_r,hold_y_r,"
               "hold_z_r,res_l1,res_l2,res_l3,res_l4,res_l5,res_l6,plan_age_ms,thoc_solve_us,mpc_solve_us,supply_pressure_Pa,"
               "res_yaw\n",
               csv_);
  }
}

TelemetryLoop::~TelemetryLoop() {
  if (csv_) std::fclose(csv_);
  if (fault_log_) std::fclose(fault_log_);
}

void TelemetryLoop::run() {
  const std::int64_t period_ns = std::llround(d_.config().telemetry_period_s * 1e9);
  std::int64_t next = monotonic_ns();
  std::int64_t last_flush = next;
  while (!d_.stop_requested()) {
    next += period_ns;
    sleep_until_ns(next);
    step();
    if (monotonic_ns() - last_flush > 1'000'000'000) {
      if (csv_) std::fflush(csv_);
      if (fault_log_) std::fflush(fault_log_);
      last_flush = monotonic_ns();
    }
  }
}

void TelemetryLoop::step() {
  // Operator commands: DDS -> validation -> queue -> servo thread's ring (no loss: a full
  // ring keeps them here).
  if (reader_) {
    dds::OperatorCommandMsg in[64];
    for (;;) {
      const int n = reader_->take(in, 64);
      if (n <= 0) break;
      for (int i = 0; i < n; ++i) {
        received_.fetch_add(1, std::memory_order_relaxed);
        OperatorCommand c;
        char why[160];
        const std::string& only = d_.options_.accept_sender;
        if (!only.empty() && only != std::string(dds::bounded_view(in[i].sender_id))) {
          ++ignored_;  // another runner's stream on the same DDS domain: not ours, not a fault
          continue;
        }
        if (validate_command(in[i], limits_, c, why, sizeof why)) {
          pending_.push_back(c);
        } else {
          report_rejected(why);
        }
      }
      if (n < 64) break;
    }
    flush_reject_window(monotonic_ns());
  }
  while (!pending_.empty() && d_.commands_.push(pending_.front())) pending_.pop_front();

  FaultEvent e;
  while (d_.faults_.pop(e)) report_fault(e, "supervisor");

  // strider/state: every queued snapshot (best effort: a slow reader loses samples, the
  // write does not wait for it).
  ServoSnapshot snap;
  while (d_.state_samples_.pop(snap)) {
    if (!state_writer_) continue;
    dds::RobotStateMsg m = state_message(snap);
    m.t_publish_unix_ns = unix_ns();
    state_writer_->write(m);
  }
  LogRecord r;
  while (d_.log_.pop(r)) {
    write_log_row(r);
    if (!controller_writer_) continue;
    dds::ControllerStateMsg m = controller_message(r);
    m.t_publish_unix_ns = unix_ns();
    controller_writer_->write(m);
  }
  if (timing_writer_ && monotonic_ns() - last_timing_ns_ >= kTimingPeriodNs) publish_timing();
}

void TelemetryLoop::publish_timing() {
  const std::int64_t now = monotonic_ns();
  dds::DaemonTimingMsg m;
  m.t_s = static_cast<double>(d_.servo_stats_.cycles.load()) * d_.config_.servo_period_s;
  m.window_s = 1e-9 * static_cast<double>(now - last_timing_ns_);
  last_timing_ns_ = now;
  m.servo = thread_timing_message(d_.servo_stats_, servo_windows_);
  m.thoc = thread_timing_message(d_.thoc_stats_, thoc_windows_);
  m.mpc = thread_timing_message(d_.mpc_stats_, mpc_windows_);
  m.state_samples_dropped = d_.servo_->state_samples_lost();
  m.log_records_dropped = d_.servo_->log_records_lost();
  m.t_publish_unix_ns = unix_ns();
  timing_writer_->write(m);
}

// One rejected command: counted always, reported one by one up to kRejectReportsPerS a second.
void TelemetryLoop::report_rejected(const char* why) {
  rejected_.fetch_add(1, std::memory_order_relaxed);
  flush_reject_window(monotonic_ns());
  if (++rejects_in_window_ > kRejectReportsPerS) {
    rejects_unreported_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  FaultEvent e;
  e.t_s = static_cast<double>(d_.servo_stats_.cycles.load()) * d_.config_.servo_period_s;
  e.code = FaultCode::kCommandRejected;
  std::snprintf(e.text, sizeof e.text, "%.127s", why);
  report_fault(e, "command");
}

// At the end of a one-second window: one summary event for the rejects not reported in it.
void TelemetryLoop::flush_reject_window(std::int64_t now_ns) {
  if (now_ns - reject_window_ns_ < 1'000'000'000) return;
  if (rejects_in_window_ > kRejectReportsPerS) {
    FaultEvent e;
    e.t_s = static_cast<double>(d_.servo_stats_.cycles.load()) * d_.config_.servo_period_s;
    e.code = FaultCode::kCommandRejected;
    std::snprintf(e.text, sizeof e.text, "%d more commands rejected in the last second (reported %d)",
                  rejects_in_window_ - kRejectReportsPerS, kRejectReportsPerS);
    report_fault(e, "command");
  }
  reject_window_ns_ = now_ns;
  rejects_in_window_ = 0;
}

void TelemetryLoop::report_fault(const FaultEvent& e, const char* source) {
  if (e.code == FaultCode::kStateChange)
    std::fprintf(stderr, "striderd: t=%.3f s state %s\n", e.t_s, e.text);
  else
    std::fprintf(stderr, "striderd: t=%.3f s fault %s %s (source %d): %s\n", e.t_s, to_string(e.code),
                 e.active ? "raised" : "cleared", e.source, e.text);
  if (fault_log_) {
    std::fprintf(fault_log_, "%.4f,%s,%u,%d,%d,%s\n", e.t_s, source, static_cast<unsigned>(e.code), e.active ? 1 : 0,
                 e.source, e.text);
    std::fflush(fault_log_);  // events are rare: each reaches the kernel at once (a SIGKILL loses none)
  }
  if (fault_writer_ && e.code != FaultCode::kStateChange) {  // strider/faults carries faults only
    dds::FaultEventMsg m;
    m.t_s = e.t_s;
    std::snprintf(m.source, sizeof m.source, "%s", source);
    m.code = static_cast<std::uint32_t>(e.code);
    m.active = e.active;
    std::snprintf(m.text, sizeof m.text, "%.24s: %.100s", to_string(e.code), e.text);
    fault_writer_->write(m);
  }
}

void TelemetryLoop::write_log_row(const LogRecord& r) {
  if (!csv_) return;
  std::FILE* f = csv_;
  std::fprintf(f, "%lld,%.4f,%u,%u", static_cast<long long>(r.tick), r.t_s, r.state, r.active_faults);
  const auto put = [&](const double* v, int n) {
    for (int i = 0; i < n; ++i) std::fprintf(f, ",%.6g", v[i]);
  };
  put(r.cmd.data(), 3);
  put(r.v_est_W.data(), 3);
  put(&r.z_est_m, 1);
  put(r.rpy_est_rad.data(), 3);
  put(r.f_mpc.data(), 8);
  put(r.f_total.data(), 8);
  put(r.tau_Nm.data(), 8);
  put(r.tau_meas_Nm.data(), 8);
  put(r.spool.data(), 8);
  std::fprintf(f, ",%u,%u", r.stance[0], r.stance[1]);
  put(r.fz_est_N.data(), 2);
  put(r.p_WA.data(), 6);
  put(r.foothold_W.data(), 6);
  put(r.thoc_level_residual.data(), 6);
  put(&r.plan_age_ms, 1);
  put(&r.thoc_solve_us, 1);
  put(&r.mpc_solve_us, 1);
  put(&r.supply_pressure_Pa, 1);
  put(&r.thoc_yaw_residual, 1);
  std::fputc('\n', f);
}

}  // namespace strider::daemon
