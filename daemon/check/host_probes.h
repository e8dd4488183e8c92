#pragma once
// Probes of the host's real-time readiness for `striderd --check`: kernel preemption model,
// SCHED_FIFO, mlockall, the RT group scheduling EPERM trap, CPU isolation. Files are read
// below `root` ("" = this host; tests pass a fake tree with proc/, sys/, boot/). Set-up code.
#include <string>
#include <vector>

#include "daemon/check/check_report.h"

namespace strider::daemon::check {

/// CPU numbers of a kernel cpu list ("0-2,5" -> {0,1,2,5}; "" or "\n" -> {}).
/// Throws std::invalid_argument naming the text if it is not a cpu list.
std::vector<int> parse_cpu_list(const std::string& text);

/// PREEMPT_RT (pass) or the model named by `uname_version` (fail): /sys/kernel/realtime = 1
/// or "PREEMPT_RT" in uname -v.
CheckItem probe_kernel(const std::string& root, const std::string& uname_version);

/// What trying SCHED_FIFO at the servo's priority gave (for the item and the RT group probe).
struct FifoTrial {
  int priority = 0;  ///< tried priority; 0 = the config asks for normal scheduling (not tried)
  int error = 0;     ///< errno of pthread_setschedparam, 0 = permitted
};
/// Try SCHED_FIFO `priority` in a short-lived thread of this process.
FifoTrial try_sched_fifo(int priority);
/// The sched_fifo item: permitted or the errno with RLIMIT_RTPRIO and CAP_SYS_NICE.
CheckItem probe_sched_fifo(const std::string& root, const FifoTrial& trial);

/// mlockall(MCL_CURRENT | MCL_FUTURE) for real (memory stays locked for the latency probe);
/// `wanted` = realtime.lock_memory (false: warn, the config turns it off).
CheckItem probe_mlockall(bool wanted);

/// The RT group scheduling trap: with CONFIG_RT_GROUP_SCHED a cgroup whose cpu.rt_runtime_us
/// is 0 (the default for new v1 cpu cgroups, e.g. a systemd service's) makes SCHED_FIFO fail
/// with EPERM even for root. Reads boot/config-RELEASE, proc/sys/kernel/sched_rt_*,
/// proc/self/cgroup and the cgroup's cpu.rt_runtime_us; `trial` tells whether the trap bit.
CheckItem probe_rt_group_sched(const std::string& root, const std::string& uname_release, const FifoTrial& trial);

/// CPU isolation of the real-time threads' CPUs (threads.*.cpu, -1 = unpinned): isolated
/// (sys/devices/system/cpu/isolated), nohz_full, and allowed by this process's affinity
/// (`allowed`: CPUs of sched_getaffinity; the unit's CPUAffinity). Unpinned or not isolated:
/// warn; a CPU the process may not use: fail.
struct RtCpus {
  int servo = -1, thoc = -1, mpc = -1;
};
CheckItem probe_cpu_isolation(const std::string& root, const RtCpus& cpus, const std::vector<int>& allowed);
/// CPUs this process may run on (sched_getaffinity).
std::vector<int> allowed_cpus();

}  // namespace strider::daemon::check
