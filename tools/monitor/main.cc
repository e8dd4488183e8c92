// strider-monitor: watch striderd over DDS and drive it (docs/telemetry.md).
#include <csignal>
#include <cstdio>
#include <ctime>
#include <exception>
#include <stdexcept>
#include <string>

#include "tools/monitor/subcommands.h"

namespace strider::monitor {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

constexpr const char* kHelp = R"(usage: strider-monitor [SUBCOMMAND] [options]

Watches striderd over DDS (strider/state, /controller, /timing, /faults) and drives
it (strider/command). Every subcommand takes --dds-domain N and --dds-config FILE,
and --help.

  (none)          live terminal view, ~5 Hz, 80x24: mode, commanded vs estimated
                  velocity, height, attitude, foot forces, thread timing, faults
                  --once --json: one sample of each topic as JSON, then exit
  record FILE     write every topic to FILE (JSON lines) until SIGINT
  plot FILE --out DIR   paper-style plots of a recording (velocity, height,
                  attitude, contact forces) and the plotted numbers as CSV
  cmd             operator remote: --vx --vy --wz, --mode walk|stand|damp,
                  --estop; repeats the command so the deadman stays alive
  latency         publish-to-receipt latency of strider/state (p50 / p99)

`strider-monitor SUBCOMMAND --help` describes each.
)";

}  // namespace

void install_stop_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a signal ends a sleep
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop != 0; }

double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void sleep_s(double s) {
  if (!(s > 0.0)) return;
  const timespec ts{static_cast<time_t>(s), static_cast<long>((s - static_cast<double>(static_cast<time_t>(s))) * 1e9)};
  nanosleep(&ts, nullptr);
}

}  // namespace strider::monitor

int main(int argc, char** argv) {
  using namespace strider::monitor;
  Args args(argv + 1, argv + argc);
  std::string sub;
  if (!args.empty() && args[0].rfind("--", 0) != 0) {
    sub = args[0];
    args.erase(args.begin());
  }
  if (sub.empty() && args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  install_stop_handler();
  try {
    if (sub.empty()) return run_live(args);
    if (sub == "record") return run_record(args);
    if (sub == "plot") return run_plot(args);
    if (sub == "cmd") return run_cmd(args);
    if (sub == "latency") return run_latency(args);
    std::fprintf(stderr, "strider-monitor: unknown subcommand '%s' (see --help)\n", sub.c_str());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "strider-monitor%s%s: %s\n", sub.empty() ? "" : " ", sub.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-monitor%s%s: %s\n", sub.empty() ? "" : " ", sub.c_str(), e.what());
    return 1;
  }
}
