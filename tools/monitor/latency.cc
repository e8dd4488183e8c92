// strider-monitor latency: strider/state publish-to-receipt latency (docs/telemetry.md).
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tools/monitor/monitor_args.h"
#include "tools/monitor/subcommands.h"

namespace strider::monitor {
namespace {

constexpr const char* kHelp =
    "usage: strider-monitor latency [--duration S] [DDS options]\n\n"
    "Receives strider/state for S seconds of wall time (default 5), woken by each sample's\n"
    "arrival (DDS waitset), and prints one JSON line: samples, receive rate, the latency\n"
    "from striderd's publish (t_publish_unix_ns, CLOCK_REALTIME) to receipt here, p50 / p99\n"
    "/ max in us, and the ticks missing between received samples. Same host only (or hosts\n"
    "with synchronised clocks).\n";

std::int64_t unix_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

int run_latency(const Args& args) {
  const MonitorArgs a(args, {"duration"}, {}, 0);
  if (a.help(kHelp)) return 0;
  const double duration_s = a.number("duration", 5.0);
  dds::DdsDomain domain(a.dds());
  dds::StateReader reader(domain, 1000);
  std::vector<double> lat_us;
  std::int64_t last_tick = -1, step = 0, missing = 0;
  dds::RobotStateMsg buf[64];
  const double t0 = now_s();
  double first = -1.0, last = -1.0;
  while (!stop_requested() && now_s() - t0 < duration_s) {
    if (!reader.wait_for_data(0.1)) continue;
    const std::int64_t rx = unix_ns();
    const int n = reader.take(buf, 64);
    for (int i = 0; i < n; ++i) {
      lat_us.push_back(1e-3 * static_cast<double>(rx - buf[i].t_publish_unix_ns));
      if (last_tick >= 0) {
        const std::int64_t d = buf[i].tick - last_tick;
        if (step == 0 || (d > 0 && d < step)) step = d;
        if (step > 0 && d > step) missing += d / step - 1;
      }
      last_tick = buf[i].tick;
      if (first < 0.0) first = now_s();
      last = now_s();
    }
  }
  if (lat_us.empty()) {
    std::fprintf(stderr, "strider-monitor latency: no strider/state sample on DDS domain %d\n", domain.domain_id());
    return 1;
  }
  std::sort(lat_us.begin(), lat_us.end());
  const auto pct = [&](double p) { return lat_us[static_cast<std::size_t>(p * static_cast<double>(lat_us.size() - 1))]; };
  const double rate = last > first ? static_cast<double>(lat_us.size() - 1) / (last - first) : 0.0;
  std::printf("{\"samples\": %zu, \"rate_hz\": %.1f, \"p50_us\": %.1f, \"p99_us\": %.1f, \"max_us\": %.1f, "
              "\"missing_samples\": %lld}\n",
              lat_us.size(), rate, pct(0.5), pct(0.99), lat_us.back(), static_cast<long long>(missing));
  return 0;
}

}  // namespace strider::monitor
