#include "daemon/rt/thread_scheduling.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace strider::daemon {
namespace {

// Touch `bytes` of stack below the caller so later growth does not page-fault.
__attribute__((noinline)) void prefault_stack(std::size_t bytes) {
  constexpr std::size_t kChunk = 4096;
  volatile unsigned char buf[kChunk];
  buf[0] = 0;
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
  buf[kChunk - 1] = buf[0];
}

}  // namespace

std::string apply_thread_scheduling(const SchedulingRequest& req) {
  std::string problems;
  const auto add = [&](const std::string& what, int err) {
    problems += (problems.empty() ? "" : "; ") + what + ": " + std::strerror(err);
  };
  if (req.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(req.cpu, &set);
    if (const int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set); e != 0)
      add("CPU affinity " + std::to_string(req.cpu), e);
  }
  if (req.priority > 0) {
    sched_param p{};
    p.sched_priority = req.priority;
    if (const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); e != 0)
      add("SCHED_FIFO " + std::to_string(req.priority), e);
  }
  if (req.prefault_stack_bytes > 0) prefault_stack(req.prefault_stack_bytes);
  return problems;
}

std::string lock_process_memory() {
#ifdef STRIDER_SANITIZED
  // ASan / TSan reserve terabytes of shadow memory, which mlockall would try to fault in.
  return "mlockall: skipped in a sanitizer build (its shadow memory cannot be locked)";
#endif
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return "";
  return std::string("mlockall: ") + std::strerror(errno);
}

void set_thread_name(const char* name) {
  char buf[16];
  std::strncpy(buf, name, sizeof buf - 1);
  buf[sizeof buf - 1] = '\0';
  pthread_setname_np(pthread_self(), buf);
}

int current_tid() { return static_cast<int>(syscall(SYS_gettid)); }

}  // namespace strider::daemon
