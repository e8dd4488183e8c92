#pragma once
// `striderd --check`: is this host ready to run striderd with this configuration? The
// configuration's files load (robot, URDF, controller, CAN map; else it throws), kernel
// preemption model, SCHED_FIFO, mlockall, the RT group scheduling trap, CPU isolation, the
// CAN map's interfaces, and the servo's wakeup latency (docs/deployment.md). Set-up code.
#include <string>

#include "daemon/check/check_report.h"
#include "daemon/config/daemon_config.h"

namespace strider::daemon::check {

struct ReadinessOptions {
  std::string bus_uri;        ///< "" = the config's bus (--bus overrides, as for the daemon)
  double latency_duration_s = 10.0;  ///< --check-duration; 0 = skip the latency measurement
};

/// Runs every probe (blocks for the latency measurement). Memory stays locked if mlockall
/// was permitted.
CheckReport run_readiness_check(const DaemonConfig& config, const ReadinessOptions& options);

}  // namespace strider::daemon::check
