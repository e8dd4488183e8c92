// strider-can-dbc: writes the DBC file of the strider CAN schedule (frame table + CAN map).
//   strider-can-dbc [--map config/can/can_map.yaml] [--out config/can/strider.dbc]
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>

#include "drivers/protocol/dbc_writer.h"

int main(int argc, char** argv) {
  std::string map_path = "config/can/can_map.yaml";
  std::string out_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--map" && i + 1 < argc) map_path = argv[++i];
    else if (a == "--out" && i + 1 < argc) out_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: strider-can-dbc [--map CAN_MAP.yaml] [--out FILE.dbc]\n"
                           "Writes the DBC of the strider CAN schedule (stdout without --out).\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  try {
    const std::string dbc = strider::protocol::write_dbc(strider::protocol::load_can_map(map_path));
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
