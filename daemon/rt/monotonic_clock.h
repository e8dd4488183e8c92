#pragma once
// CLOCK_MONOTONIC helpers (real-time safe: clock_gettime / clock_nanosleep are vDSO or
// plain syscalls, no allocation).
#include <cstdint>

namespace strider::daemon {

/// CLOCK_MONOTONIC now, nanoseconds.
std::int64_t monotonic_ns();
/// Sleep until the absolute CLOCK_MONOTONIC time t_ns (TIMER_ABSTIME; restarts after signals).
void sleep_until_ns(std::int64_t t_ns);
/// CLOCK_REALTIME now, seconds (log time stamps only).
double wall_time_s();

}  // namespace strider::daemon
