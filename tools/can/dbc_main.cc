// strider-can-dbc: writes the DBC file of the strider CAN schedule (frame table + CAN map),
// or with --load the worst-case bus-load table (markdown) used in docs/can-protocol.md.
//   strider-can-dbc [--map config/can/can_map.yaml] [--out config/can/strider.dbc] [--load]
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>

#include "drivers/protocol/bus_load.h"
#include "drivers/protocol/dbc_writer.h"

int main(int argc, char** argv) {
  std::string map_path = "config/can/can_map.yaml";
  std::string out_path;
  bool load = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--map" && i + 1 < argc) map_path = argv[++i];
    else if (a == "--out" && i + 1 < argc) out_path = argv[++i];
    else if (a == "--load") load = true;
    else {
      std::fprintf(stderr, "usage: strider-can-dbc [--map CAN_MAP.yaml] [--out FILE.dbc] [--load]\n"
                           "Writes the DBC of the strider CAN schedule (stdout without --out);\n"
                           "--load prints the worst-case bus load per bus instead.\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  try {
    const auto map = strider::protocol::load_can_map(map_path);
    if (load) {
      for (const auto& bl : strider::protocol::compute_bus_load(map)) {
        std::printf("\nBus %s (%.0f / %.0f bit/s):\n\n| frame | sender | COB-ID | worst-case us | rate Hz | load %% |\n"
                    "|---|---|---|---|---|---|\n", bl.bus.c_str(), bl.bitrate, bl.dbitrate);
        for (const auto& it : bl.items)
          std::printf("| %s | %s | 0x%03X | %.1f | %.0f | %.2f |\n", strider::protocol::frame_spec(it.kind).name,
                      it.sender.c_str(), it.cob_id, it.frame_time_us, it.rate_hz, 100.0 * it.load);
        std::printf("| **total** | | | | | **%.1f** |\n", 100.0 * bl.total);
      }
      return 0;
    }
    const std::string dbc = strider::protocol::write_dbc(map);
    if (out_path.empty()) {
      std::fwrite(dbc.data(), 1, dbc.size(), stdout);
    } else {
      std::ofstream f(out_path, std::ios::binary);
      f << dbc;
      if (!f) throw std::runtime_error(out_path + ": cannot write");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-can-dbc: %s\n", e.what());
    return 1;
  }
  return 0;
}
