#pragma once
// A child process of the scenario runner (strider-plant, striderd): started with its
// stdout and stderr redirected to a log file, polled, signalled and reaped. Not real-time.
#include <sys/types.h>

#include <string>
#include <vector>

namespace strider::scenario {

class ChildProcess {
 public:
  ChildProcess() = default;
  /// Starts argv[0] (a path) with `argv`; output appended to log_path. Throws on failure.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();  ///< SIGKILL and reap if still running
  ChildProcess(ChildProcess&&) noexcept;
  ChildProcess& operator=(ChildProcess&&) noexcept;

  /// True while it runs (reaps it when it has exited).
  bool running();
  /// Exit status (0..255), 128 + signal, or -1 while running / never started.
  int status() const { return status_; }
  /// SIGTERM, wait up to timeout_s, then SIGKILL. Returns status().
  int terminate(double timeout_s);
  /// Wait for exit up to timeout_s; true if it exited.
  bool wait(double timeout_s);
  /// Sends `sig` (SIGINT, SIGSTOP, SIGKILL, ...) if it still runs; false otherwise.
  bool send_signal(int sig);
  pid_t pid() const { return pid_; }
  const std::string& name() const { return name_; }
  const std::string& log_path() const { return log_; }
  /// Last `n` lines of its log (for error messages).
  std::string log_tail(int n) const;

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::string name_, log_;
};

}  // namespace strider::scenario
