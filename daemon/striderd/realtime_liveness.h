#pragma once
// Liveness of striderd's real-time threads, judged from their heartbeat counters by a
// non-real-time observer (the systemd watchdog feeder, service_notifier.h). Between two
// samples the servo thread must have completed a cycle; THOC and MPC run only when the servo
// releases them (a controlled state), so each must have completed a cycle or have no release
// outstanding that was already posted at the previous sample. Not real-time (the observer's).
#include <cstdint>
#include <string>

#include "daemon/supervisor/supervisor.h"

namespace strider::daemon {

/// One sample of the real-time threads' counters (Daemon::heartbeat()).
struct RealtimeHeartbeat {
  std::uint64_t servo_cycles = 0, thoc_cycles = 0, mpc_cycles = 0;  ///< completed cycles
  std::int64_t thoc_released = -1, thoc_done = -1;  ///< servo tick of the latest THOC release / completed job
  std::int64_t mpc_released = -1, mpc_done = -1;    ///< the same for MPC
  SupervisorState state = SupervisorState::kInit;   ///< supervisor state at the latest servo tick
};

class RealtimeLiveness {
 public:
  /// Compares `now` with the previous sample: "" if every real-time thread is alive, else
  /// which are stalled and why ("servo: no cycle since the last check; ..."). The first
  /// sample only records.
  std::string update(const RealtimeHeartbeat& now);

 private:
  bool have_prev_ = false;
  RealtimeHeartbeat prev_;
};

}  // namespace strider::daemon
