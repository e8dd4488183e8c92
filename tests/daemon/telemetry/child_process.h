#pragma once
// ChildProcess: runs a helper binary with its stdout on a pipe, with bounded waits only, and
// kills it (SIGKILL) if it is still running when the object goes away, so a test cannot hang.
#include <string>
#include <sys/types.h>
#include <vector>

namespace strider::dds::test {

class ChildProcess {
 public:
  /// posix_spawn of argv[0] with argv; throws std::runtime_error if that fails.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Next line the child wrote to stdout (without '\n'); false on timeout or EOF.
  bool read_line(std::string& line, double timeout_s);
  /// Exit status (0..255) once the child exits; -1 if it is still running after timeout_s
  /// (it is then killed) or died from a signal.
  int wait_exit(double timeout_s);
  /// Without waiting: kStillRunning while the child runs, else as wait_exit.
  static constexpr int kStillRunning = -2;
  int poll_exit();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffered_;
};

}  // namespace strider::dds::test
