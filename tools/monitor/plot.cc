// strider-monitor plot FILE --out DIR: runs plot_recording.py (python3-matplotlib).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "tools/monitor/monitor_args.h"
#include "tools/monitor/subcommands.h"

namespace strider::monitor {
namespace {

constexpr const char* kHelp =
    "usage: strider-monitor plot FILE --out DIR\n\n"
    "Draws a recording (strider-monitor record) like the paper's figures 5-8 into DIR:\n"
    "velocity.png (commanded vs estimated vx, vy, wz), height.png, attitude.png (roll,\n"
    "pitch, yaw), contact_forces.png (fz per foot: estimated, MPC, MPC+THOC), and the\n"
    "plotted numbers as DIR/plot_state.csv and DIR/plot_controller.csv.\n"
    "Runs " STRIDER_SOURCE_DIR "/tools/plot/plot_recording.py with python3.\n";

}  // namespace

int run_plot(const Args& args) {
  const MonitorArgs a(args, {"out"}, {}, 1);
  if (a.help(kHelp)) return 0;
  if (a.positionals().size() != 1 || !a.has("out"))
    throw std::invalid_argument("expected FILE --out DIR (see --help)");
  const std::string script = STRIDER_SOURCE_DIR "/tools/plot/plot_recording.py";
  const std::string file = a.positionals()[0], out = a.text("out", "");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    execlp("python3", "python3", script.c_str(), file.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    std::perror("strider-monitor plot: python3");
    _exit(127);
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 1;
}

}  // namespace strider::monitor
