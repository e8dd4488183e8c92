#pragma once
// strider-monitor's subcommands (main.cc dispatches); each parses its own arguments
// (MonitorArgs) and returns the process exit status: 0 ok, 1 failed (message on stderr),
// 2 bad usage.
#include <string>
#include <vector>

namespace strider::monitor {

using Args = std::vector<std::string>;

int run_live(const Args& args);     ///< live terminal view (default; --once --json: one sample as JSON)
int run_record(const Args& args);   ///< record FILE: every topic as JSON lines until SIGINT
int run_plot(const Args& args);     ///< plot FILE --out DIR: paper-style plots (plot_recording.py)
int run_cmd(const Args& args);      ///< cmd: the operator's remote on strider/command
int run_latency(const Args& args);  ///< latency: strider/state publish-to-receipt latency

/// SIGINT / SIGTERM set a flag (installed once); the subcommands poll it.
void install_stop_handler();
bool stop_requested();

/// Monotonic wall clock, s.
double now_s();
/// Sleeps `s` seconds (or until a signal).
void sleep_s(double s);

}  // namespace strider::monitor
