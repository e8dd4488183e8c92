#pragma once
// striderd under systemd (systemd/striderd.service, Type=notify, WatchdogSec=): READY=1 once
// the supervisor has left wait_nodes (every CAN node booted and started), STATUS= with the
// supervisor state, WATCHDOG=1 only while every real-time thread is alive
// (realtime_liveness.h), STOPPING=1 at shutdown. libsystemd's sd_notify; without
// NOTIFY_SOCKET (not started by systemd) every call does nothing. Runs in the main thread,
// never in a real-time thread (sd_notify is a socket send).
#include <cstdint>
#include <string>

#include "daemon/striderd/realtime_liveness.h"

namespace strider::daemon {

class ServiceNotifier {
 public:
  /// Reads NOTIFY_SOCKET and the watchdog interval (WATCHDOG_USEC / WATCHDOG_PID).
  ServiceNotifier();

  /// True if a service manager listens (NOTIFY_SOCKET set).
  bool active() const { return active_; }
  /// Watchdog interval in seconds, 0 = no watchdog requested.
  double watchdog_s() const { return watchdog_s_; }

  /// Call every few ms from the main thread with the daemon's heartbeat at monotonic time
  /// now_s: sends READY=1 / STATUS= on state changes and WATCHDOG=1 every watchdog_s / 3
  /// when the real-time threads were alive over that interval (one stderr line when not).
  void poll(double now_s, const RealtimeHeartbeat& hb);
  /// STOPPING=1 (the valves are being damped and the logs flushed).
  void stopping();

  bool ready_sent() const { return ready_sent_; }
  std::uint64_t watchdogs_sent() const { return watchdogs_sent_; }

 private:
  bool active_ = false;
  double watchdog_s_ = 0.0;
  double next_check_s_ = -1.0;
  bool ready_sent_ = false;
  bool stalled_ = false;
  SupervisorState last_state_ = SupervisorState::kInit;
  bool have_state_ = false;
  std::uint64_t watchdogs_sent_ = 0;
  RealtimeLiveness liveness_;
};

}  // namespace strider::daemon
