#pragma once
// Helpers of the HIL tests: options for run_hil with this build's binaries and the source
// tree's configuration, a fresh output directory per test, the daemon's fault log.
#include <string>
#include <vector>

#include "tools/scenario/hil_run.h"

namespace strider::scenario::test_hil {

/// run_hil options: build/bin binaries, config/robot/strider.yaml, config/striderd.yaml, and a
/// fresh output directory named after the running test.
HilOptions options(const std::string& suffix = "");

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

}  // namespace strider::scenario::test_hil
