#include "daemon/check/host_probes.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "daemon/rt/thread_scheduling.h"

namespace strider::daemon::check {
namespace {

// Whole file, or "" with exists = false.
std::string read_file(const std::string& path, bool* exists = nullptr) {
  std::ifstream in(path);
  if (exists) *exists = static_cast<bool>(in);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && (s[b] == ' ' || s[b] == '\t')) ++b;
  return s.substr(b);
}

std::string limit_text(rlim_t v) { return v == RLIM_INFINITY ? "unlimited" : std::to_string(v); }

// Capability bit `cap` in CapEff of root/proc/self/status.
bool has_capability(const std::string& root, int cap) {
  std::istringstream in(read_file(root + "/proc/self/status"));
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("CapEff:", 0) == 0) return (std::stoull(trim(line.substr(7)), nullptr, 16) >> cap) & 1ULL;
  return false;
}
constexpr int kCapSysNice = 23;

std::string cpu_list_text(const std::vector<int>& v) {
  std::string s;
  for (int c : v) {
    if (!s.empty()) s += ',';
    s += std::to_string(c);
  }
  return s.empty() ? "none" : s;
}

bool contains(const std::vector<int>& v, int c) {
  for (int x : v)
    if (x == c) return true;
  return false;
}

}  // namespace

std::vector<int> parse_cpu_list(const std::string& text) {
  std::vector<int> cpus;
  const std::string t = trim(text);
  std::size_t i = 0;
  const auto number = [&] {
    std::size_t n = 0;
    while (i + n < t.size() && t[i + n] >= '0' && t[i + n] <= '9') ++n;
    if (n == 0) throw std::invalid_argument("not a cpu list (expected e.g. 1-3,5): '" + t + "'");
    const int v = std::stoi(t.substr(i, n));
    i += n;
    return v;
  };
  while (i < t.size()) {
    const int a = number();
    int b = a;
    if (i < t.size() && t[i] == '-') {
      ++i;
      b = number();
    }
    for (int c = a; c <= b; ++c) cpus.push_back(c);
    if (i < t.size() && t[i] != ',') throw std::invalid_argument("not a cpu list (expected e.g. 1-3,5): '" + t + "'");
    if (i < t.size()) ++i;
  }
  return cpus;
}

CheckItem probe_kernel(const std::string& root, const std::string& uname_version) {
  CheckItem it{"kernel", Status::kFail, true, "", ""};
  bool has_flag = false;
  const std::string realtime = trim(read_file(root + "/sys/kernel/realtime", &has_flag));
  const bool rt = realtime == "1" || uname_version.find("PREEMPT_RT") != std::string::npos;
  std::string model = rt ? "PREEMPT_RT"
                     : uname_version.find("PREEMPT_DYNAMIC") != std::string::npos ? "PREEMPT_DYNAMIC"
                     : uname_version.find("PREEMPT") != std::string::npos         ? "PREEMPT"
                                                                                   : "none";
  it.detail = "\"model\": " + json_string(model) + ", \"uname_v\": " + json_string(uname_version) +
              ", \"sys_kernel_realtime\": " + json_string(has_flag ? realtime : "absent");
  if (rt) {
    it.status = Status::kPass;
    it.reason = "PREEMPT_RT kernel (uname -v: " + uname_version + ")";
  } else {
    it.reason = "preemption model " + model + ", not PREEMPT_RT (uname -v: " + uname_version +
                (has_flag ? "" : "; no /sys/kernel/realtime") +
                "): interrupts and softirqs are not preemptible, expect ms wakeup latencies; "
                "install Debian's linux-image-rt-amd64";
  }
  return it;
}

FifoTrial try_sched_fifo(int priority) {
  FifoTrial t{priority, 0};
  if (priority <= 0) return t;
  std::thread th([&t] {
    sched_param p{};
    p.sched_priority = t.priority;
    t.error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  });
  th.join();
  return t;
}

CheckItem probe_sched_fifo(const std::string& root, const FifoTrial& trial) {
  CheckItem it{"sched_fifo", Status::kPass, true, "", ""};
  rlimit rl{};
  getrlimit(RLIMIT_RTPRIO, &rl);
  const bool cap = has_capability(root, kCapSysNice);
  const std::string who = "RLIMIT_RTPRIO " + limit_text(rl.rlim_cur) + ", CAP_SYS_NICE " + (cap ? "yes" : "no");
  it.detail = "\"priority\": " + std::to_string(trial.priority) + ", \"errno\": " + std::to_string(trial.error) +
              ", \"rlimit_rtprio\": " + json_string(limit_text(rl.rlim_cur)) + ", \"cap_sys_nice\": " +
              (cap ? "true" : "false");
  if (trial.priority <= 0) {
    it.status = Status::kWarn;
    it.required = false;
    it.reason = "threads.servo.priority is 0: the config asks for normal scheduling (" + who + ")";
  } else if (trial.error == 0) {
    it.reason = "SCHED_FIFO " + std::to_string(trial.priority) + " permitted (" + who + ")";
  } else {
    it.status = Status::kFail;
    it.reason = "SCHED_FIFO " + std::to_string(trial.priority) + ": " + std::strerror(trial.error) + " (" + who +
                "): grant LimitRTPRIO=" + std::to_string(trial.priority) +
                " (systemd/striderd.service) or CAP_SYS_NICE; as root see rt_group_sched";
  }
  return it;
}

CheckItem probe_mlockall(bool wanted) {
  CheckItem it{"mlockall", Status::kPass, true, "", ""};
  rlimit rl{};
  getrlimit(RLIMIT_MEMLOCK, &rl);
  const std::string err = lock_process_memory();
  it.detail = "\"errno_text\": " + json_string(err) + ", \"rlimit_memlock\": " + json_string(limit_text(rl.rlim_cur));
  const std::string lim = "RLIMIT_MEMLOCK " + limit_text(rl.rlim_cur);
  if (err.empty()) {
    it.reason = "mlockall(MCL_CURRENT | MCL_FUTURE) permitted (" + lim + ")";
  } else {
    it.status = Status::kFail;
    it.reason = err + " (" + lim + "): grant LimitMEMLOCK=infinity (systemd/striderd.service) or CAP_IPC_LOCK";
  }
  if (!wanted) {
    it.status = Status::kWarn;
    it.required = false;
    it.reason += "; realtime.lock_memory is false: the daemon will not lock its memory";
  }
  return it;
}

CheckItem probe_rt_group_sched(const std::string& root, const std::string& uname_release, const FifoTrial& trial) {
  CheckItem it{"rt_group_sched", Status::kPass, true, "", ""};
  // Kernel option (Debian's own config file; "unknown" if there is none).
  const std::string kconfig = read_file(root + "/boot/config-" + uname_release);
  std::string option = "unknown";
  if (kconfig.find("CONFIG_RT_GROUP_SCHED=y") != std::string::npos) option = "y";
  else if (!kconfig.empty()) option = "n";
  // Global RT throttling.
  bool has_rt = false;
  const std::string runtime = trim(read_file(root + "/proc/sys/kernel/sched_rt_runtime_us", &has_rt));
  const std::string period = trim(read_file(root + "/proc/sys/kernel/sched_rt_period_us"));
  // This process's cpu cgroup and its RT budget (cgroup v1: "N:cpu,cpuacct:/path"; v2 "0::/path").
  std::string cg_path, cg_runtime;
  std::istringstream cg(read_file(root + "/proc/self/cgroup"));
  std::string line;
  while (std::getline(cg, line)) {
    const std::size_t a = line.find(':'), b = line.find(':', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string ctrl = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
    std::istringstream cs(ctrl);
    std::string c;
    bool cpu = false;
    while (std::getline(cs, c, ','))
      if (c == "cpu") cpu = true;
    std::vector<std::string> dirs;
    if (cpu) dirs = {"/sys/fs/cgroup/" + ctrl, "/sys/fs/cgroup/cpu,cpuacct", "/sys/fs/cgroup/cpu"};
    else if (ctrl.empty()) dirs = {"/sys/fs/cgroup"};
    for (const std::string& d : dirs) {
      bool ok = false;
      const std::string v = trim(read_file(root + d + (path == "/" ? "" : path) + "/cpu.rt_runtime_us", &ok));
      if (ok && (cg_path.empty() || cpu)) {
        cg_path = d + (path == "/" ? "" : path);
        cg_runtime = v;
        break;
      }
    }
  }
  it.detail = "\"config_rt_group_sched\": " + json_string(option) + ", \"sched_rt_runtime_us\": " +
              json_string(has_rt ? runtime : "absent") + ", \"sched_rt_period_us\": " + json_string(period) +
              ", \"cgroup\": " + json_string(cg_path) + ", \"cgroup_rt_runtime_us\": " + json_string(cg_runtime);
  const bool root_user = geteuid() == 0;
  const std::string where = cg_path.empty() ? "" : " (" + cg_path + "/cpu.rt_runtime_us = " + cg_runtime + ")";
  if (!cg_runtime.empty() && cg_runtime == "0") {
    it.status = Status::kFail;
    it.reason = "RT group scheduling is on and this cgroup has no real-time budget" + where +
                ": SCHED_FIFO fails with EPERM even as root; give the cgroup a budget (echo 950000 > ...) "
                "or run striderd in the root cpu cgroup (docs/deployment.md)";
  } else if (has_rt && runtime == "0") {
    it.status = Status::kFail;
    it.reason = "kernel.sched_rt_runtime_us = 0: no CPU time for real-time threads at all; set it to -1 or 950000";
  } else if (trial.error == EPERM && root_user) {
    it.status = Status::kFail;
    it.reason = "SCHED_FIFO gave EPERM to root: the RT group scheduling trap" + where +
                " (or a container without CAP_SYS_NICE); docs/deployment.md";
  } else {
    const bool grouped = !cg_runtime.empty();
    it.reason = std::string(grouped ? "RT group scheduling present, this cgroup has a budget" + where
                                    : "no per-cgroup RT budget (CONFIG_RT_GROUP_SCHED " + option + ")") +
                "; kernel.sched_rt_runtime_us = " + (has_rt ? runtime : "absent") + " of " + period +
                (runtime == "-1" ? " (no throttling)" : " (RT throttling: the RT threads may use that share)");
  }
  return it;
}

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> v;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return v;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) v.push_back(c);
  return v;
}

CheckItem probe_cpu_isolation(const std::string& root, const RtCpus& cpus, const std::vector<int>& allowed) {
  CheckItem it{"cpu_isolation", Status::kPass, false, "", ""};
  const std::vector<int> isolated = parse_cpu_list(read_file(root + "/sys/devices/system/cpu/isolated"));
  const std::vector<int> nohz = parse_cpu_list(read_file(root + "/sys/devices/system/cpu/nohz_full"));
  it.detail = "\"isolated\": " + json_string(cpu_list_text(isolated)) + ", \"nohz_full\": " +
              json_string(cpu_list_text(nohz)) + ", \"allowed\": " + json_string(cpu_list_text(allowed)) +
              ", \"servo_cpu\": " + std::to_string(cpus.servo) + ", \"thoc_cpu\": " + std::to_string(cpus.thoc) +
              ", \"mpc_cpu\": " + std::to_string(cpus.mpc);
  const std::string seen = "isolated " + cpu_list_text(isolated) + ", nohz_full " + cpu_list_text(nohz) +
                           ", this process may use " + cpu_list_text(allowed);
  std::string bad, unisolated, unpinned;
  const std::pair<const char*, int> threads[3] = {{"servo", cpus.servo}, {"thoc", cpus.thoc}, {"mpc", cpus.mpc}};
  for (const auto& [name, cpu] : threads) {
    if (cpu < 0) unpinned += std::string(unpinned.empty() ? "" : ", ") + name;
    else if (!contains(allowed, cpu)) bad += std::string(bad.empty() ? "" : ", ") + name + " " + std::to_string(cpu);
    else if (!contains(isolated, cpu)) unisolated += std::string(unisolated.empty() ? "" : ", ") + name + " " + std::to_string(cpu);
  }
  if (!bad.empty()) {
    it.status = Status::kFail;
    it.required = true;
    it.reason = "threads pinned to CPUs this process may not use (" + bad + "; " + seen +
                "): fix threads.*.cpu or the unit's CPUAffinity";
  } else if (!unpinned.empty() || !unisolated.empty()) {
    it.status = Status::kWarn;
    it.reason = (unpinned.empty() ? "" : "real-time threads not pinned (threads.*.cpu = -1: " + unpinned + ")") +
                std::string(!unpinned.empty() && !unisolated.empty() ? "; " : "") +
                (unisolated.empty() ? "" : "pinned to CPUs that are not isolated (" + unisolated + ")") + "; " + seen +
                ": isolate CPUs (isolcpus=, nohz_full=, rcu_nocbs=) and pin the threads to them (docs/deployment.md)";
  } else {
    it.reason = "servo, THOC and MPC pinned to isolated CPUs (" + seen + ")";
  }
  return it;
}

}  // namespace strider::daemon::check
