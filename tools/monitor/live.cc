// strider-monitor (no subcommand): the live view, or --once --json.
#include <cstdio>
#include <string>

#include "tools/monitor/live_view.h"
#include "tools/monitor/message_json.h"
#include "tools/monitor/monitor_args.h"
#include "tools/monitor/subcommands.h"

namespace strider::monitor {
namespace {

constexpr const char* kHelp =
    "usage: strider-monitor [--once --json [--timeout S]] [--period S] [--duration S] [DDS options]\n\n"
    "Live terminal view of striderd (80x24), redrawn every --period seconds (default 0.2:\n"
    "5 Hz), until Ctrl-C or --duration S of wall time.\n"
    "  --once --json   print one sample of each topic as one JSON object\n"
    "                  {\"state\", \"controller\", \"timing\", \"faults\": [every fault event\n"
    "                  received]} and exit; exit 1 naming the topics with no sample within\n"
    "                  --timeout S (default 5; strider/timing is published at 1 Hz)\n";

// --once --json: waits for state, controller and timing; faults are whatever the transient-
// local history delivered by then (plus 0.3 s for it to arrive after the first state).
int once_json(TelemetrySubscription& sub, double timeout_s) {
  TelemetrySamples s;
  bool st = false, ct = false, tm = false;
  dds::RobotStateMsg state;
  dds::ControllerStateMsg controller;
  dds::DaemonTimingMsg timing;
  std::vector<dds::FaultEventMsg> faults;
  const double t0 = now_s();
  double all_at = -1.0;
  while (!stop_requested()) {
    sub.poll(s);
    if (!s.state.empty()) state = s.state.back(), st = true;
    if (!s.controller.empty()) controller = s.controller.back(), ct = true;
    if (!s.timing.empty()) timing = s.timing.back(), tm = true;
    faults.insert(faults.end(), s.faults.begin(), s.faults.end());
    if (st && ct && tm && all_at < 0.0) all_at = now_s();
    if (all_at >= 0.0 && now_s() - all_at > 0.3) break;
    if (now_s() - t0 > timeout_s) {
      std::string missing;
      if (!st) missing += " strider/state";
      if (!ct) missing += " strider/controller";
      if (!tm) missing += " strider/timing";
      if (missing.empty()) break;
      std::fprintf(stderr, "strider-monitor: no sample within %g s on:%s (is striderd running on this DDS domain?)\n",
                   timeout_s, missing.c_str());
      return 1;
    }
    sleep_s(0.005);
  }
  std::string out = "{\"state\": " + to_json(state) + ", \"controller\": " + to_json(controller) +
                    ", \"timing\": " + to_json(timing) + ", \"faults\": [";
  for (std::size_t i = 0; i < faults.size(); ++i) out += (i ? ", " : "") + to_json(faults[i]);
  out += "]}\n";
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace

int run_live(const Args& args) {
  const MonitorArgs a(args, {"timeout", "period", "duration"}, {"once", "json"}, 0);
  if (a.help(kHelp)) return 0;
  if (a.flag("once") != a.flag("json")) throw std::invalid_argument("--once and --json go together");
  const dds::DdsSettings dds = a.dds();
  TelemetrySubscription sub(dds, 1);
  if (a.flag("once")) return once_json(sub, a.number("timeout", 5.0));

  const double period_s = a.number("period", 0.2), duration_s = a.number("duration", 0.0);
  if (!(period_s > 0.0)) throw std::invalid_argument("--period: expected seconds > 0");
  const std::string title = "strider-monitor  domain " + std::to_string(dds.domain_id);
  LiveView view;
  TelemetrySamples s;
  std::fputs("\x1b[?25l\x1b[2J", stdout);  // hide the cursor, clear
  const double t0 = now_s();
  double next = t0;
  while (!stop_requested() && !(duration_s > 0.0 && now_s() - t0 > duration_s)) {
    // Poll at 50 Hz (the state reader keeps the latest sample only), draw every period.
    sub.poll(s);
    view.update(s, now_s());
    if (now_s() >= next) {
      draw(view.render(title));
      next += period_s;
    }
    sleep_s(0.02);
  }
  std::fputs("\x1b[?25h\r\n", stdout);
  return 0;
}

}  // namespace strider::monitor
