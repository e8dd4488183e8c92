// striderd under a service manager, for real: the test owns the NOTIFY_SOCKET (a Unix datagram
// socket), runs the striderd binary in lockstep HIL with strider-plant, and reads what
// libsystemd's sd_notify sends. READY=1 only once the CAN nodes are up (none while the plant
// is absent), WATCHDOG=1 keeps coming while every real-time thread runs, stops while the MPC
// thread is held (ptrace-stopped from outside: no hook in the daemon), resumes when it is let
// go, and STOPPING=1 plus exit status 0 on SIGTERM.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/plant_process.h"
#include "tests/support/test_paths.h"

extern char** environ;

namespace strider {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The notify socket: a bound datagram socket whose path goes into NOTIFY_SOCKET.
class NotifySocket {
 public:
  NotifySocket() : path_(fs::temp_directory_path() / ("strider_notify_" + std::to_string(getpid()))) {
    fs::remove(path_);
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path_.c_str(), sizeof a.sun_path - 1);
    if (fd_ < 0 || bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
      throw std::runtime_error("notify socket " + path_.string() + ": " + std::strerror(errno));
  }
  ~NotifySocket() {
    close(fd_);
    fs::remove(path_);
  }
  std::string path() const { return path_.string(); }
  // Every message arriving within `seconds`.
  std::vector<std::string> collect(double seconds) {
    std::vector<std::string> v;
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      const int ms = static_cast<int>(std::chrono::duration<double, std::milli>(end - Clock::now()).count()) + 1;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, ms) <= 0) continue;
      char buf[4096];
      const ssize_t n = recv(fd_, buf, sizeof buf, 0);
      if (n > 0) v.emplace_back(buf, static_cast<std::size_t>(n));
    }
    return v;
  }
  // Waits up to `seconds` for a message containing `what`; every message seen lands in `seen`.
  bool wait_for(const std::string& what, double seconds, std::vector<std::string>& seen) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      for (const std::string& m : collect(0.05)) {
        seen.push_back(m);
        if (m.find(what) != std::string::npos) return true;
      }
    }
    return false;
  }

 private:
  fs::path path_;
  int fd_ = -1;
};

int count(const std::vector<std::string>& v, const std::string& what) {
  int n = 0;
  for (const std::string& m : v) n += m.find(what) != std::string::npos;
  return n;
}

// The striderd binary as a child with the notify environment.
pid_t start_daemon(const std::vector<std::string>& args, const std::vector<std::string>& env_extra,
                   const std::string& log) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "NOTIFY_SOCKET=", 14) && std::strncmp(*e, "WATCHDOG_", 9)) env.emplace_back(*e);
  env.insert(env.end(), env_extra.begin(), env_extra.end());
  std::vector<char*> argv, envp;
  std::vector<std::string> a = args;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  for (auto& s : env) envp.push_back(s.data());
  envp.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::freopen(log.c_str(), "w", stderr);
    (void)f;
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

// Kernel thread id of the daemon's thread named `comm` (pthread_setname_np), or -1.
pid_t thread_named(pid_t pid, const std::string& comm) {
  for (const auto& t : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
    std::ifstream in(t.path() / "comm");
    std::string c;
    std::getline(in, c);
    if (c == comm) return static_cast<pid_t>(std::stoi(t.path().filename().string()));
  }
  return -1;
}

std::string tail(const std::string& path) {
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return s.size() > 2000 ? s.substr(s.size() - 2000) : s;
}

TEST(ServiceNotify, ReadyAfterNodesWatchdogOnlyWhileRealtimeThreadsRun) {
  NotifySocket sock;
  const std::string tag = std::to_string(getpid());
  const std::string bus = "virtual:notify_" + tag + "?bitrate=0";
  const std::string log = (fs::temp_directory_path() / ("strider_notify_" + tag + ".log")).string();
  const double watchdog_s = 0.6;  // fed every 0.2 s while alive
  const pid_t daemon = start_daemon(
      {test::binary_path("bin/striderd"), "--config", test::source_path("config/striderd.yaml"), "--bus", bus,
       "--clock", "lockstep", "--no-dds", "--auto-stand"},  // the controller threads run (stall test below)
      {"NOTIFY_SOCKET=" + sock.path(), "WATCHDOG_USEC=" + std::to_string(static_cast<int>(watchdog_s * 1e6))}, log);
  ASSERT_GT(daemon, 0);
  struct Reap {
    pid_t pid;
    ~Reap() {
      if (pid > 0) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
      }
    }
  } reap{daemon};

  // No plant yet: the nodes cannot boot, so no READY; the status names the state (init or
  // wait_nodes: in lockstep the servo waits for the plant's first reply).
  std::vector<std::string> before = sock.collect(2.0);
  EXPECT_EQ(count(before, "READY=1"), 0) << tail(log);
  EXPECT_GE(count(before, "STATUS=supervisor init") + count(before, "STATUS=supervisor wait_nodes"), 1) << tail(log);

  // The plant boots the nodes: READY=1 with the supervisor past wait_nodes.
  test::PlantProcess plant(bus);
  std::vector<std::string> seen;
  ASSERT_TRUE(sock.wait_for("READY=1", 60.0, seen)) << tail(log);
  const std::string ready = seen.back();
  EXPECT_EQ(ready.find("wait_nodes"), std::string::npos) << ready;
  EXPECT_NE(ready.find("STATUS=supervisor "), std::string::npos) << ready;

  // Running: the watchdog keeps coming (15 expected in 3 s; a loaded host may lose a few).
  const std::vector<std::string> running = sock.collect(3.0);
  EXPECT_GE(count(running, "WATCHDOG=1"), 5) << tail(log);

  // Hold the MPC thread (ptrace group-stop of that one thread): the watchdog stops.
  const pid_t mpc = thread_named(daemon, "strider-mpc");
  ASSERT_GT(mpc, 0);
  ASSERT_EQ(ptrace(PTRACE_SEIZE, mpc, nullptr, nullptr), 0) << std::strerror(errno);
  ASSERT_EQ(ptrace(PTRACE_INTERRUPT, mpc, nullptr, nullptr), 0) << std::strerror(errno);
  int st = 0;
  ASSERT_EQ(waitpid(mpc, &st, __WALL), mpc);
  sock.collect(2.0 * watchdog_s);  // feeds judged before the stall, and one interval to notice it
  const std::vector<std::string> stalled = sock.collect(2.0);
  EXPECT_EQ(count(stalled, "WATCHDOG=1"), 0) << tail(log);
  ASSERT_EQ(ptrace(PTRACE_DETACH, mpc, nullptr, nullptr), 0) << std::strerror(errno);
  const std::string log_text = tail(log);
  EXPECT_NE(log_text.find("watchdog: not fed, real-time thread stalled"), std::string::npos) << log_text;
  EXPECT_NE(log_text.find("mpc: release of tick"), std::string::npos) << log_text;

  // Let go: every thread catches up and the feeding resumes.
  std::vector<std::string> after;
  EXPECT_TRUE(sock.wait_for("WATCHDOG=1", 20.0, after)) << tail(log);

  // SIGTERM: STOPPING=1, exit 0.
  kill(daemon, SIGTERM);
  std::vector<std::string> stop;
  EXPECT_TRUE(sock.wait_for("STOPPING=1", 20.0, stop)) << tail(log);
  ASSERT_EQ(waitpid(daemon, &st, 0), daemon);
  reap.pid = -1;
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "status " << st << "\n" << tail(log);
  fs::remove(log);
}

}  // namespace
}  // namespace strider
