// strider-monitor cmd: the operator's remote on strider/command.
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "daemon/telemetry/bounded_string.h"
#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tools/monitor/monitor_args.h"
#include "tools/monitor/subcommands.h"

namespace strider::monitor {
namespace {

constexpr const char* kHelp =
    "usage: strider-monitor cmd [--vx M/S] [--vy M/S] [--wz RAD/S] [--mode walk|stand|damp]\n"
    "                           [--estop] [--rate HZ] [--duration S] [--sender ID] [--wait S]\n"
    "                           [DDS options]\n\n"
    "Sends an operator command on strider/command (reliable) and repeats it at --rate HZ\n"
    "(default 20) so striderd's deadman (command.deadman_s, 0.5 s) stays alive, until\n"
    "SIGINT / SIGTERM or --duration S of wall time; leaving walk it sends one stand (zero\n"
    "velocity) first. Velocities are in the heading frame; mode defaults to walk when a\n"
    "velocity is given, else stand. striderd validates the values (config command.max_*):\n"
    "an out-of-range command is rejected there and reported on strider/faults.\n"
    "  --estop      send one emergency stop, wait for its acknowledgement, exit\n"
    "  --sender ID  sender_id (default monitor-HOST-PID)\n"
    "  --wait S     wait this long for striderd's command reader (default 10; exit 1)\n";

dds::CommandMode parse_mode(const std::string& m) {
  if (m == "walk") return dds::CommandMode::kWalk;
  if (m == "stand") return dds::CommandMode::kStand;
  if (m == "damp") return dds::CommandMode::kDamp;
  throw std::invalid_argument("--mode: expected walk, stand or damp, got '" + m + "' (--estop for an emergency stop)");
}

}  // namespace

int run_cmd(const Args& args) {
  const MonitorArgs a(args, {"vx", "vy", "wz", "mode", "rate", "duration", "sender", "wait"}, {"estop"}, 0);
  if (a.help(kHelp)) return 0;
  dds::OperatorCommandMsg c;
  c.vx_mps = a.number("vx", 0.0);
  c.vy_mps = a.number("vy", 0.0);
  c.wz_radps = a.number("wz", 0.0);
  const bool moving = a.has("vx") || a.has("vy") || a.has("wz");
  if (a.flag("estop")) {
    if (a.has("mode")) throw std::invalid_argument("--estop and --mode exclude each other");
    c.mode = dds::CommandMode::kEstop;
  } else {
    c.mode = parse_mode(a.text("mode", moving ? "walk" : "stand"));
  }
  const double rate_hz = a.number("rate", 20.0), duration_s = a.number("duration", 0.0);
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) throw std::invalid_argument("--rate: expected 0 < HZ <= 1000");
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  const std::string sender = a.text("sender", "monitor-" + std::string(host) + "-" + std::to_string(getpid()));
  dds::copy_bounded(c.sender_id, sender);

  dds::DdsDomain domain(a.dds());
  dds::CommandWriter writer(domain);
  const double wait_s = a.number("wait", 10.0);
  if (!writer.wait_for_readers(1, wait_s)) {
    std::fprintf(stderr, "strider-monitor cmd: no striderd command reader on DDS domain %d within %g s\n",
                 domain.domain_id(), wait_s);
    return 1;
  }
  const auto send = [&](const dds::OperatorCommandMsg& m) {
    if (!writer.write(m)) std::fprintf(stderr, "strider-monitor cmd: DDS write of seq %u failed\n", m.seq);
  };
  if (c.mode == dds::CommandMode::kEstop) {
    c.seq = 1;
    send(c);
    const bool acked = writer.wait_for_acks(2.0);
    std::fprintf(stderr, "strider-monitor cmd: estop sent as %s%s\n", sender.c_str(), acked ? "" : " (not acknowledged)");
    return acked ? 0 : 1;
  }
  std::fprintf(stderr, "strider-monitor cmd: %s vx %g vy %g wz %g at %g Hz as %s\n",
               c.mode == dds::CommandMode::kWalk ? "walk" : c.mode == dds::CommandMode::kStand ? "stand" : "damp",
               c.vx_mps, c.vy_mps, c.wz_radps, rate_hz, sender.c_str());
  const double t0 = now_s();
  double next = t0;
  while (!stop_requested() && !(duration_s > 0.0 && now_s() - t0 >= duration_s)) {
    ++c.seq;
    send(c);
    next += 1.0 / rate_hz;
    sleep_s(next - now_s());
  }
  if (c.mode == dds::CommandMode::kWalk) {
    dds::OperatorCommandMsg stand = c;
    stand.seq = c.seq + 1;
    stand.mode = dds::CommandMode::kStand;
    stand.vx_mps = stand.vy_mps = stand.wz_radps = 0.0;
    send(stand);
  }
  writer.wait_for_acks(2.0);
  return 0;
}

}  // namespace strider::monitor
