#pragma once
// Real-time set-up of the calling thread / process: SCHED_FIFO priority, CPU affinity,
// prefaulted stack, mlockall. Where the system does not permit them (no CAP_SYS_NICE, no
// RLIMIT_RTPRIO, RT group scheduling without a budget, a container), the call degrades to
// normal scheduling and reports what failed; the daemon prints one warning for all of them.
// Set-up calls, not real-time.
#include <cstddef>
#include <string>

namespace strider::daemon {

struct SchedulingRequest {
  int priority = 0;            ///< SCHED_FIFO 1..99; 0 = normal scheduling (SCHED_OTHER)
  int cpu = -1;                ///< pin to this CPU; -1 = no affinity
  std::size_t prefault_stack_bytes = 0;  ///< touch this much stack now (no page faults later)
};

/// Apply `req` to the calling thread; returns "" on success, else what failed and why
/// (e.g. "SCHED_FIFO 90: Operation not permitted"), having applied what it could.
std::string apply_thread_scheduling(const SchedulingRequest& req);

/// mlockall(MCL_CURRENT | MCL_FUTURE); "" on success, else the reason.
std::string lock_process_memory();

/// Name the calling thread (pthread_setname_np, 15 characters).
void set_thread_name(const char* name);

/// Kernel thread id of the caller (gettid()).
int current_tid();

}  // namespace strider::daemon
