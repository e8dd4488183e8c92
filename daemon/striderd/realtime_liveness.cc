#include "daemon/striderd/realtime_liveness.h"

namespace strider::daemon {
namespace {

// A released thread is stalled if it finished nothing since `prev` while a release that was
// already posted at `prev` is still not done.
bool released_stalled(std::uint64_t cycles, std::uint64_t prev_cycles, std::int64_t done, std::int64_t prev_released) {
  return cycles == prev_cycles && prev_released >= 0 && done < prev_released;
}

}  // namespace

std::string RealtimeLiveness::update(const RealtimeHeartbeat& now) {
  std::string why;
  if (have_prev_) {
    const auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
    if (now.servo_cycles == prev_.servo_cycles) add("servo: no cycle since the last check");
    if (released_stalled(now.thoc_cycles, prev_.thoc_cycles, now.thoc_done, prev_.thoc_released))
      add("thoc: release of tick " + std::to_string(prev_.thoc_released) + " not done (last done " +
          std::to_string(now.thoc_done) + ")");
    if (released_stalled(now.mpc_cycles, prev_.mpc_cycles, now.mpc_done, prev_.mpc_released))
      add("mpc: release of tick " + std::to_string(prev_.mpc_released) + " not done (last done " +
          std::to_string(now.mpc_done) + ")");
  }
  prev_ = now;
  have_prev_ = true;
  return why;
}

}  // namespace strider::daemon
