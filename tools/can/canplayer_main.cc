// strider-canplayer: replays a candump log onto a CAN bus URI with the log's timing.
//   strider-canplayer URI FILE [-i LOGIFACE] [-t] [-l LOOPS]
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "drivers/can/candump_log.h"
#include "drivers/can/open_can_bus.h"

namespace {
int usage(int rc) {
  std::fprintf(rc == 0 ? stdout : stderr,
               "usage: strider-canplayer URI FILE [-i LOGIFACE] [-t] [-l LOOPS]\n"
               "Sends the frames of a candump log FILE (\"(sec.usec) IFACE ID#DATA\" lines) on the\n"
               "bus URI, keeping the gaps between the logged timestamps.\n"
               "  -i LOGIFACE  replay only lines logged on LOGIFACE (remapped onto URI); default all\n"
               "  -t           ignore timestamps, send as fast as the bus accepts\n"
               "  -l LOOPS     play the file LOOPS times (default 1)\n");
  return rc;
}
int64_t mono_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  std::string uri, file, only;
  bool timing = true;
  long loops = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") return usage(0);
    if (a == "-i" && i + 1 < argc) only = argv[++i];
    else if (a == "-t") timing = false;
    else if (a == "-l" && i + 1 < argc) loops = std::atol(argv[++i]);
    else if (a[0] != '-' && uri.empty()) uri = a;
    else if (a[0] != '-' && file.empty()) file = a;
    else return usage(2);
  }
  if (uri.empty() || file.empty()) return usage(2);
  try {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": cannot open");
    std::vector<strider::can::CandumpRecord> records;
    std::string line, err;
    for (int lineno = 1; std::getline(in, line); ++lineno) {
      if (line.empty() || line[0] == '#') continue;
      strider::can::CandumpRecord r;
      if (!strider::can::parse_candump_line(line, r, &err))
        throw std::runtime_error(file + ":" + std::to_string(lineno) + ": " + err + ": '" + line + "'");
      if (only.empty() || r.iface == only) records.push_back(r);
    }
    auto bus = strider::can::open_can_bus(uri);
    for (long loop = 0; loop < loops; ++loop) {
      const int64_t start = mono_ns();
      for (const auto& r : records) {
        if (timing) {
          const int64_t due = start + (r.timestamp_ns - records.front().timestamp_ns);
          const int64_t now = mono_ns();
          if (due > now) {
            const timespec ts{static_cast<time_t>((due - now) / 1000000000LL), static_cast<long>((due - now) % 1000000000LL)};
            nanosleep(&ts, nullptr);
          }
        }
        strider::can::CanStatus s;
        while ((s = bus->send(r.frame)) == strider::can::CanStatus::kNoBuffer) ::usleep(200);  // queue full: wait
        if (s != strider::can::CanStatus::kOk) {
          std::fprintf(stderr, "strider-canplayer: send: %s\n", strider::can::to_string(s));
          return 1;
        }
      }
    }
    // Give the virtual hub time to hand the last frames out before this node leaves.
    strider::can::CanFrame f;
    bus->receive(f, 50000000);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-canplayer: %s\n", e.what());
    return 1;
  }
  return 0;
}
