#include "tests/support/plant_process.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "tests/support/test_paths.h"

namespace strider::test {

PlantProcess::PlantProcess(const std::string& bus, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {binary_path("bin/strider-plant"), "--robot", source_path("config/robot/strider.yaml"),
                                   "--bus", bus, "--clock", "lockstep"};
  args.insert(args.end(), extra.begin(), extra.end());  // a later --clock wins
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
}

PlantProcess& PlantProcess::operator=(PlantProcess&& o) noexcept {
  std::swap(pid_, o.pid_);
  std::swap(exit_status_, o.exit_status_);
  return *this;
}

namespace {
int decode_status(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st); }
}  // namespace

bool PlantProcess::running() {
  if (pid_ <= 0) return false;
  int st = 0;
  if (::waitpid(pid_, &st, WNOHANG) != pid_) return true;
  pid_ = -1;
  exit_status_ = decode_status(st);
  return false;
}

int PlantProcess::stop() {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGTERM);
  int st = 0;
  ::waitpid(pid_, &st, 0);
  pid_ = -1;
  exit_status_ = decode_status(st);
  return exit_status_;
}

PlantProcess::~PlantProcess() { stop(); }

}  // namespace strider::test
