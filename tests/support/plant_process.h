#pragma once
// strider-plant as a child process of a test (this build's bin/strider-plant, the source
// tree's robot), on base bus URI `bus` in lockstep unless `extra` says otherwise. SIGTERM and
// reaped when the object goes.
#include <sys/types.h>

#include <string>
#include <vector>

namespace strider::test {

class PlantProcess {
 public:
  PlantProcess() = default;
  /// Starts the plant (fork + exec); throws std::runtime_error if fork fails.
  PlantProcess(const std::string& bus, const std::vector<std::string>& extra = {});
  ~PlantProcess();
  PlantProcess(const PlantProcess&) = delete;
  PlantProcess& operator=(const PlantProcess&) = delete;
  PlantProcess& operator=(PlantProcess&& o) noexcept;

  pid_t pid() const { return pid_; }
  /// True while the child runs; once it has exited, false, and exit_status() says how.
  bool running();
  /// The exit status (or 128 + signal) of a child that has exited, -1 otherwise.
  int exit_status() const { return exit_status_; }
  /// SIGTERM and wait; the exit status (or 128 + signal), -1 if not started.
  int stop();

 private:
  pid_t pid_ = -1;
  int exit_status_ = -1;
};

}  // namespace strider::test
