// strider-monitor record FILE: every telemetry sample as one JSON line, until SIGINT.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tools/monitor/message_json.h"
#include "tools/monitor/monitor_args.h"
#include "tools/monitor/subcommands.h"
#include "tools/monitor/telemetry_subscription.h"

namespace strider::monitor {
namespace {

constexpr const char* kHelp =
    "usage: strider-monitor record FILE [--topics LIST] [--duration S] [DDS options]\n\n"
    "Writes every sample of strider/state, /controller, /timing and /faults to FILE, one\n"
    "JSON object per line with \"topic\" first (field names as in strider.idl), until\n"
    "SIGINT / SIGTERM (or --duration S of wall time); then takes what is still queued,\n"
    "flushes and closes FILE and prints the sample counts on stderr. The readers keep 2 s\n"
    "of samples between polls (every 2 ms), so nothing the network delivered is lost.\n"
    "  --topics LIST  comma-separated subset of state,controller,timing,faults (default all;\n"
    "                 the others are still subscribed but not written)\n";

template <class Msg>
void write_all(std::FILE* f, const char* topic, const std::vector<Msg>& v, std::size_t& count) {
  for (const Msg& m : v) {
    const std::string line = record_line(topic, m) + "\n";
    std::fwrite(line.data(), 1, line.size(), f);
  }
  count += v.size();
}

}  // namespace

int run_record(const Args& args) {
  const MonitorArgs a(args, {"duration", "topics"}, {}, 1);
  if (a.help(kHelp)) return 0;
  if (a.positionals().size() != 1) throw std::invalid_argument("expected the recording FILE (see --help)");
  const std::string path = a.positionals()[0];
  const double duration_s = a.number("duration", 0.0);
  std::set<std::string> topics;
  std::stringstream list(a.text("topics", "state,controller,timing,faults"));
  for (std::string t; std::getline(list, t, ',');) {
    if (t != "state" && t != "controller" && t != "timing" && t != "faults")
      throw std::invalid_argument("--topics: unknown topic '" + t + "' (expected state, controller, timing, faults)");
    topics.insert(t);
  }
  const auto wanted = [&](const char* t) { return topics.count(t) != 0; };
  TelemetrySubscription sub(a.dds(), 1000);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  std::size_t n_state = 0, n_controller = 0, n_timing = 0, n_faults = 0;
  TelemetrySamples s;
  const auto take = [&] {
    sub.poll(s);
    if (wanted("state")) write_all(f, "state", s.state, n_state);
    if (wanted("controller")) write_all(f, "controller", s.controller, n_controller);
    if (wanted("timing")) write_all(f, "timing", s.timing, n_timing);
    if (wanted("faults")) write_all(f, "faults", s.faults, n_faults);
  };
  std::fprintf(stderr, "strider-monitor record: writing %s until SIGINT\n", path.c_str());
  const double t0 = now_s();
  while (!stop_requested() && !(duration_s > 0.0 && now_s() - t0 > duration_s)) {
    take();
    sleep_s(0.002);
  }
  take();  // what arrived before the signal
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  std::fclose(f);
  std::fprintf(stderr, "strider-monitor record: %s: %zu state, %zu controller, %zu timing, %zu fault samples\n",
               path.c_str(), n_state, n_controller, n_timing, n_faults);
  if (!ok) throw std::runtime_error(path + ": write failed");
  return 0;
}

}  // namespace strider::monitor
