// striderd: the strider controller daemon (docs/daemon.md).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "daemon/check/readiness_check.h"
#include "daemon/config/daemon_config.h"
#include "daemon/rt/monotonic_clock.h"
#include "daemon/striderd/daemon.h"
#include "daemon/striderd/service_notifier.h"

namespace {

using namespace strider;

constexpr const char* kHelp = R"(usage: striderd --config FILE [options]

The strider controller daemon: the cascade controller of the paper (MPC 100 Hz,
THOC 500 Hz, hydraulic servo 1 kHz) in fixed-priority threads, talking CANopen to
the robot's valve nodes, foot motors and IMU (or to strider-plant), taking
operator commands on DDS strider/command.

  --config FILE        daemon configuration (config/striderd.yaml)
  --bus URI            base CAN URI, overriding the config's `bus`:
                       socketcan (the CAN map's can0/can1/can2), socketcan:IF0,IF1,IF2
                       (one interface per bus, e.g. vcan0,vcan1,vcan2), or virtual:NAME
                       (userspace virtual buses NAME-<bus>, this host only)
  --clock MODE         realtime (CLOCK_MONOTONIC, absolute sleeps) or lockstep
                       (each servo tick as soon as the plant answered the last)
  --timed-commands     lockstep only: commands carry t_apply_s and the servo does
                       not run past the command stream (deterministic test runs)
  --log-dir DIR        write striderd.csv, faults.log and timing.json there
  --controller FILE    controller settings YAML, overriding the config's `controller`
  --dds-domain N       DDS domain id, overriding the config's dds.domain_id
  --accept-sender ID   take operator commands only from this sender_id (test runs
                       sharing a DDS domain); default: any sender
  --no-dds             no DDS (no operator commands; with --auto-stand the robot
                       stands, without it it stays damped)
  --start-damped       the default: once the nodes are up, damp; only an operator
                       stand (DDS strider/command) stands the robot up, so a daemon
                       started again mid-walk never resumes walking (the systemd unit)
  --auto-stand         once the nodes are up, stand up at once from the robot's
                       current pose, without an operator stand: only for a robot
                       known to be at its start pose, e.g. a fresh strider-plant
                       (strider-scenario --mode hil passes it)
  --duration S         stop after S seconds of daemon time (default: until signalled)
  --check              real-time readiness check of this host for this config and
                       exit (1 if a required item fails): kernel preemption model,
                       SCHED_FIFO, mlockall, RT group scheduling, CPU isolation,
                       the CAN interfaces, the servo's wakeup latency
  --json               with --check: one JSON object instead of text
  --check-duration S   with --check: latency measurement length (default 10 s,
                       0 = skip)
  --help               this text

SIGINT / SIGTERM: the valves are damped, logs flushed, exit status 0.
Under systemd (Type=notify): READY=1 once the CAN nodes are up, WATCHDOG=1 while
every real-time thread is alive (docs/deployment.md).
)";

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  daemon::DaemonOptions opt;
  opt.start_damped = true;  // a daemon started by hand or again after a crash must not move the robot
  double duration_s = 0.0;
  bool check = false, json = false;
  daemon::check::ReadinessOptions check_opt;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string k = argv[i];
      if (k == "--help" || k == "-h") {
        std::fputs(kHelp, stdout);
        return 0;
      }
      if (k == "--timed-commands") {
        opt.timed_commands = true;
        continue;
      }
      if (k == "--check" || k == "--json") {
        (k == "--check" ? check : json) = true;
        continue;
      }
      if (k == "--start-damped" || k == "--auto-stand") {
        opt.start_damped = k == "--start-damped";
        continue;
      }
      if (k == "--no-dds") {
        opt.dds = false;
        continue;
      }
      if (i + 1 >= argc) throw std::invalid_argument(k + ": missing value (see --help)");
      const std::string v = argv[++i];
      if (k == "--config") config_path = v;
      else if (k == "--bus") opt.bus_uri = v;
      else if (k == "--clock") opt.clock = v;
      else if (k == "--log-dir") opt.log_dir = v;
      else if (k == "--controller") opt.controller_yaml = v;
      else if (k == "--accept-sender") opt.accept_sender = v;
      else if (k == "--dds-domain") {
        char* end = nullptr;
        const long d = std::strtol(v.c_str(), &end, 10);
        if (!end || *end || d < 0 || d > 230) throw std::invalid_argument("--dds-domain: expected 0..230, got " + v);
        opt.dds_domain = static_cast<int>(d);
      }
      else if (k == "--check-duration") {
        char* end = nullptr;
        check_opt.latency_duration_s = std::strtod(v.c_str(), &end);
        if (!end || *end || !(check_opt.latency_duration_s >= 0.0) || check_opt.latency_duration_s > 3600.0)
          throw std::invalid_argument("--check-duration: expected seconds 0..3600, got " + v);
      }
      else if (k == "--duration") {
        char* end = nullptr;
        duration_s = std::strtod(v.c_str(), &end);
        if (!end || *end || !(duration_s > 0.0)) throw std::invalid_argument("--duration: expected seconds > 0, got " + v);
      } else {
        throw std::invalid_argument("unknown option " + k + " (see --help)");
      }
    }
    if (config_path.empty()) throw std::invalid_argument("--config FILE is required (see --help)");
    if (json && !check) throw std::invalid_argument("--json goes with --check");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "striderd: %s\n", e.what());
    return 2;
  }

  if (check) {
    try {
      check_opt.bus_uri = opt.bus_uri;
      const daemon::DaemonConfig cfg = daemon::load_daemon_config(config_path);
      const daemon::check::CheckReport r = daemon::check::run_readiness_check(cfg, check_opt);
      std::fputs((json ? daemon::check::format_json(r) : daemon::check::format_text(r)).c_str(), stdout);
      if (!json) std::printf("\neffective configuration (%s):\n%s", config_path.c_str(), daemon::describe(cfg).c_str());
      return r.ok() ? 0 : 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "striderd --check: %s\n", e.what());
      return 1;  // a configuration that does not load is not ready (as the daemon: exit 1)
    }
  }

  try {
    const daemon::DaemonConfig cfg = daemon::load_daemon_config(config_path);
    daemon::Daemon d(cfg, opt);
    daemon::ServiceNotifier notifier;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::fprintf(stderr, "striderd: %s clock, buses %s\n", d.config().clock.c_str(), d.transport().c_str());
    d.start();
    const double period = cfg.servo_period_s;
    while (!g_stop && !d.stop_requested()) {
      const timespec ts{0, 10'000'000};
      nanosleep(&ts, nullptr);
      notifier.poll(1e-9 * static_cast<double>(daemon::monotonic_ns()), d.heartbeat());
      if (duration_s > 0.0 && static_cast<double>(d.bus().counters().cycles) * period >= duration_s) break;
    }
    notifier.stopping();
    d.join();
    const daemon::DaemonTiming t = d.timing();
    std::fprintf(stderr,
                 "striderd: stopped after %llu servo cycles; servo latency p99 %.0f us, compute p99 %.0f us, "
                 "overruns servo %llu thoc %llu mpc %llu\n",
                 static_cast<unsigned long long>(d.bus().counters().cycles), t.servo_latency.p99_us,
                 t.servo_compute.p99_us, static_cast<unsigned long long>(t.servo_overruns),
                 static_cast<unsigned long long>(t.thoc_overruns), static_cast<unsigned long long>(t.mpc_overruns));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "striderd: %s\n", e.what());
    return 1;
  }
}
