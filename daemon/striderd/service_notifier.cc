#include "daemon/striderd/service_notifier.h"

#include <systemd/sd-daemon.h>

#include <cstdio>
#include <cstdlib>

namespace strider::daemon {

ServiceNotifier::ServiceNotifier() {
  const char* s = std::getenv("NOTIFY_SOCKET");
  active_ = s && *s;
  std::uint64_t usec = 0;
  if (active_ && sd_watchdog_enabled(0, &usec) > 0) watchdog_s_ = 1e-6 * static_cast<double>(usec);
}

void ServiceNotifier::poll(double now_s, const RealtimeHeartbeat& hb) {
  if (!active_) return;
  // READY once the nodes are up (the supervisor has left init / wait_nodes); STATUS on every change.
  if (!have_state_ || hb.state != last_state_) {
    const bool nodes_up = hb.state != SupervisorState::kInit && hb.state != SupervisorState::kWaitNodes;
    const std::string status = std::string("STATUS=supervisor ") + to_string(hb.state);
    if (nodes_up && !ready_sent_) {
      sd_notify(0, ("READY=1\n" + status).c_str());
      ready_sent_ = true;
    } else {
      sd_notify(0, status.c_str());
    }
    last_state_ = hb.state;
    have_state_ = true;
  }
  // Watchdog: judge liveness over each third of the interval; feed only if alive.
  if (watchdog_s_ <= 0.0 || now_s < next_check_s_) return;
  const bool first = next_check_s_ < 0.0;
  next_check_s_ = now_s + watchdog_s_ / 3.0;
  const std::string why = liveness_.update(hb);
  if (first) return;  // a baseline sample, nothing to compare yet
  if (why.empty()) {
    sd_notify(0, "WATCHDOG=1");
    ++watchdogs_sent_;
    if (stalled_) {
      std::fprintf(stderr, "striderd: watchdog: every real-time thread alive again, feeding\n");
      have_state_ = false;  // STATUS= back to the supervisor state at the next poll
    }
    stalled_ = false;
  } else if (!stalled_) {
    std::fprintf(stderr, "striderd: watchdog: not fed, real-time thread stalled (%s)\n", why.c_str());
    sd_notify(0, ("STATUS=real-time thread stalled: " + why).c_str());
    stalled_ = true;
  }
}

void ServiceNotifier::stopping() {
  if (active_) sd_notify(0, "STOPPING=1\nSTATUS=stopping: valves damped, logs flushed");
}

}  // namespace strider::daemon
