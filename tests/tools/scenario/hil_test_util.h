#pragma once
// Helpers of the HIL tests: options for run_hil with this build's binaries and the source
// tree's configuration, a fresh output directory per test, the daemon's fault log.
#include <string>
#include <vector>

#include "daemon/supervisor/fault.h"
#include "tests/support/file_text.h"
#include "tools/scenario/hil_run.h"

namespace strider::scenario::test_hil {

/// run_hil options: build/bin binaries, config/robot/strider.yaml, config/striderd.yaml, and a
/// fresh output directory named after the running test.
HilOptions options(const std::string& suffix = "");

inline constexpr double kServoPeriod_s = 0.001;  ///< config/striderd.yaml threads.servo.period_s
inline int code(daemon::FaultCode c) { return static_cast<int>(c); }

using ::strider::test::read_text;  // the whole file as text ("" if unreadable)

/// One line of DIR/daemon/faults.log: time, code name, raised or cleared, source, text.
struct FaultLine {
  double t_s = 0.0;
  int code = 0;
  bool active = false;
  int source = -1;
  std::string text;
};
std::vector<FaultLine> read_fault_log(const std::string& out_dir);

/// Time of the first line with this code (and active), or -1.
double first_time(const std::vector<FaultLine>& log, int code, const std::string& text_contains = "");
/// The first active line with this code, or nullptr.
const FaultLine* first_line(const std::vector<FaultLine>& log, int code);
/// Time the supervisor entered damping ("-> damp" state line), or -1.
double damp_time(const std::vector<FaultLine>& log);

/// Damping entered in the tick of t_fault and never left (only an operator stand leaves it;
/// the runner keeps sending walk).
void expect_damped_at(const std::vector<FaultLine>& log, double t_fault);

/// The fault tests' walk: walking in place from 0.05 s, 0.5 m/s from 1.0 s (quintic ramp), until
/// duration_s.
Scenario fault_walk(double duration_s = 2.2);
/// The run ended normally (the daemon exited 0 on SIGTERM at the end, the plant reached the
/// scenario's end) and the daemon's log goes on to within 0.1 s of it.
void expect_daemon_kept_running(const HilResult& r, double duration_s);

/// Writes a copy of o.daemon_config into o.out_dir with its relative paths made absolute,
/// `robot_yaml` (if not empty) as its robot file and `extra` appended (e.g. a test_hooks
/// section); o.daemon_config then names the copy.
void use_config_copy(HilOptions& o, const std::string& robot_yaml = "", const std::string& extra = "");

}  // namespace strider::scenario::test_hil
