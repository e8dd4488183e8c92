#pragma once
// Hardware-in-the-loop run of a scenario: strider-plant and striderd as separate processes
// on a fresh CAN bus (a userspace virtual bus unless a SocketCAN base URI is given), the
// scenario's command profile played to the daemon over DDS strider/command, disturbances
// applied by the plant. Metrics from the plant's ground truth (truth.csv), the controller
// columns of log.csv from the daemon's own log (striderd.csv), timing from its timing.json.
// A child that dies or stops making progress ends the run with a clear message; the report
// is still written by the caller.
#include <functional>
#include <string>
#include <vector>

#include "tools/scenario/scenario.h"
#include "tools/scenario/sil_run.h"

namespace strider::scenario {

struct HilOptions {
  std::string robot_yaml;             ///< config/robot/strider.yaml
  std::string daemon_config;          ///< config/striderd.yaml
  std::string controller_yaml;        ///< passed to striderd --controller ("" = the config's)
  std::string bin_dir;                ///< directory of strider-plant and striderd
  std::string out_dir;                ///< run directory (children's logs, truth.csv, daemon/)
  bool realtime = false;              ///< both processes on CLOCK_MONOTONIC (else lockstep)
  std::string bus_uri;                ///< base CAN URI; "" = a fresh virtual bus for this run
  int dds_domain = -1;                ///< DDS domain for this run; -1 = derived from the pid
  double stall_timeout_s = 30.0;      ///< no simulated progress for this long (wall) ends the run
  double start_timeout_s = 60.0;      ///< wall s for the plant to be ready and the daemon to subscribe
  std::vector<std::string> plant_args;   ///< extra strider-plant arguments (fault tests)
  std::vector<std::string> daemon_args;  ///< extra striderd arguments
  double estop_at_s = -1.0;           ///< >= 0: the operator's commands from this time on are estop
  std::function<void(double t_s, double duration_s)> progress;
};

struct HilResult {
  SilResult run;                  ///< metrics, log rows, solve times, wall time, completed
  std::string transport;          ///< the buses the daemon used
  std::string daemon_timing_json; ///< the daemon's timing.json members, "" if it wrote none
  std::string error;              ///< why the run ended early ("" if it did not)
};

/// Run the scenario in HIL. Throws std::runtime_error on configuration errors (before any
/// process starts); a run-time failure is reported in HilResult::error.
HilResult run_hil(const Scenario& scenario, const HilOptions& options);

/// Ground truth rows of a strider-plant --truth CSV (throws naming the file and line).
std::vector<TruthSample> read_truth_csv(const std::string& path, std::vector<LogRow>* rows = nullptr);

}  // namespace strider::scenario
