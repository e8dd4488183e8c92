// strider-controller-config: the controller settings file tool (docs/controller-config.md).
//   --dump-defaults      print ControllerSettings{} as commented YAML (config/controller/default.yaml)
//   --dump FILE          print the effective settings of FILE (its overrides on the defaults)
//   --check FILE         validate FILE, list the keys whose values differ from the defaults
// Exit status: 0 ok, 1 invalid settings file, 2 usage error.
#include <cstdio>
#include <exception>
#include <string>

#include "control/controller/load_controller_settings.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: strider-controller-config --dump-defaults\n"
               "       strider-controller-config --dump FILE\n"
               "       strider-controller-config --check FILE\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace strider::controller;
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "--dump-defaults" && argc == 2) {
    std::fputs(dump_controller_settings(ControllerSettings{}).c_str(), stdout);
    return 0;
  }
  if ((mode == "--dump" || mode == "--check") && argc == 3) {
    try {
      const ControllerSettings s = load_controller_settings(argv[2]);
      if (mode == "--dump") {
        std::fputs(dump_controller_settings(s).c_str(), stdout);
      } else {
        const auto diffs = differing_controller_settings(s, ControllerSettings{});
        std::printf("%s: valid, %zu value(s) differ from the compiled defaults (file vs default)\n", argv[2],
                    diffs.size());
        for (const std::string& d : diffs) std::printf("  %s\n", d.c_str());
      }
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }
  return usage();
}
