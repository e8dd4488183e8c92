// strider-candump: prints the frames of a CAN bus URI in can-utils candump log format.
//   strider-candump URI [-n COUNT] [-T TIMEOUT_MS] [--name IFACE] [-e]
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <linux/can/error.h>

#include "drivers/can/candump_log.h"
#include "drivers/can/open_can_bus.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

int usage(int rc) {
  std::fprintf(rc == 0 ? stdout : stderr,
               "usage: strider-candump URI [-n COUNT] [-T TIMEOUT_MS] [--name IFACE] [-e]\n"
               "Prints every frame on the bus URI (socketcan:IFACE or virtual:NAME[?...]) as a\n"
               "candump log line \"(seconds.micros) IFACE ID#DATA\" (CAN FD: ID##<flags><data>).\n"
               "  -n COUNT      exit after COUNT frames\n"
               "  -T MS         exit when no frame arrived for MS milliseconds\n"
               "  --name IFACE  interface name to print (default: the bus name)\n"
               "  -e            also print error frames\n"
               "Writes \"listening on URI\" to stderr once the bus is open.\n");
  return rc;
}
}  // namespace

int main(int argc, char** argv) {
  std::string uri, name;
  long count = -1, timeout_ms = -1;
  bool errors = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") return usage(0);
    if (a == "-n" && i + 1 < argc) count = std::atol(argv[++i]);
    else if (a == "-T" && i + 1 < argc) timeout_ms = std::atol(argv[++i]);
    else if (a == "--name" && i + 1 < argc) name = argv[++i];
    else if (a == "-e") errors = true;
    else if (uri.empty() && a[0] != '-') uri = a;
    else return usage(2);
  }
  if (uri.empty()) return usage(2);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    auto bus = strider::can::open_can_bus(uri);
    if (errors) bus->set_error_mask(CAN_ERR_MASK);
    if (name.empty()) name = bus->name();
    std::fprintf(stderr, "listening on %s\n", uri.c_str());
    std::fflush(stderr);
    long n = 0;
    strider::can::CanFrame f;
    const int64_t wait_ns = timeout_ms >= 0 ? timeout_ms * 1000000LL : 200000000LL;
    while (!g_stop && (count < 0 || n < count)) {
      const auto s = bus->receive(f, wait_ns);
      if (s == strider::can::CanStatus::kTimeout) {
        if (timeout_ms >= 0) break;
        continue;
      }
      if (s == strider::can::CanStatus::kDisconnected) continue;  // virtual hub restarting
      if (s != strider::can::CanStatus::kOk) {
        std::fprintf(stderr, "strider-candump: receive: %s\n", strider::can::to_string(s));
        return 1;
      }
      std::printf("%s\n", strider::can::format_candump_line(f, name).c_str());
      std::fflush(stdout);
      ++n;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-candump: %s\n", e.what());
    return 1;
  }
  return 0;
}
