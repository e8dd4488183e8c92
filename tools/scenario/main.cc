// strider-scenario: run a closed-loop scenario and write its report.
//   strider-scenario run SCENARIO.yaml --out DIR [--mode hil|sil] [--clock lockstep|realtime]
//                    [--robot config/robot/strider.yaml] [--daemon-config config/striderd.yaml] [--no-plots]
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "control/controller/load_controller_settings.h"
#include "tools/scenario/hil_run.h"
#include "tools/scenario/scenario.h"
#include "tools/scenario/sil_run.h"

namespace {

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: strider-scenario run SCENARIO.yaml --out DIR [options]\n"
               "  --mode hil|sil        hil: strider-plant and striderd as processes on a CAN bus, the\n"
               "                        command profile over DDS strider/command (default);\n"
               "                        sil: plant and controller in one process\n"
               "  --clock lockstep|realtime  lockstep: as fast as possible, deterministic (default)\n"
               "  --robot FILE          robot YAML (default: config/robot/strider.yaml under the source tree)\n"
               "  --controller FILE     controller settings YAML (default: config/controller/default.yaml)\n"
               "  --daemon-config FILE  hil: striderd configuration (default: config/striderd.yaml)\n"
               "  --bus URI             hil: base CAN URI (default: a fresh virtual bus; socketcan for the CAN\n"
               "                        map's interfaces, socketcan:vcan0,vcan1,vcan2 for one per bus)\n"
               "  --start-timeout S     hil: wall seconds for the plant to start and the daemon to subscribe\n"
               "                        (default 60; more under emulation, e.g. the qemu VM of docs/vcan.md)\n"
               "  --stall-timeout S     hil: wall seconds without simulated progress that end the run (default 30)\n"
               "  --log-rate HZ         log.csv rows per second, 1..1000 (default 100)\n"
               "  --no-plots            skip the PNG plots\n"
               "Writes DIR/report.json (metrics from the plant's ground truth), DIR/log.csv and plots.\n"
               "Exit status: 0 when the run completed and the report was written, whatever the robot did;\n"
               "2 on bad input; 3 when a HIL child died or hung (the report is written, with \"error\").\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace strider::scenario;
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) != "run") {
    std::fprintf(stderr, "strider-scenario: unknown command '%s' (expected 'run')\n", argv[1]);
    usage(stderr);
    return 2;
  }
  std::string scenario_path, out_dir, mode = "hil", clock = "lockstep", bus_uri;
  std::string daemon_config = std::string(STRIDER_SOURCE_DIR) + "/config/striderd.yaml";
  std::string robot = std::string(STRIDER_SOURCE_DIR) + "/config/robot/strider.yaml";
  std::string controller = std::string(STRIDER_SOURCE_DIR) + "/config/controller/default.yaml";
  bool plots = true;
  double log_rate_Hz = 100.0;
  double start_timeout_s = 60.0, stall_timeout_s = 30.0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "strider-scenario: %s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out") out_dir = value("--out");
    else if (a == "--mode") mode = value("--mode");
    else if (a == "--clock") clock = value("--clock");
    else if (a == "--robot") robot = value("--robot");
    else if (a == "--controller") controller = value("--controller");
    else if (a == "--daemon-config") daemon_config = value("--daemon-config");
    else if (a == "--bus") bus_uri = value("--bus");
    else if (a == "--no-plots") plots = false;
    else if (a == "--start-timeout" || a == "--stall-timeout") {
      const std::string v = value(a.c_str());
      char* end = nullptr;
      const double s = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(s > 0.0 && s <= 3600.0)) {
        std::fprintf(stderr, "strider-scenario: %s must be seconds in (0, 3600], got '%s'\n", a.c_str(), v.c_str());
        return 2;
      }
      (a == "--start-timeout" ? start_timeout_s : stall_timeout_s) = s;
    }
    else if (a == "--log-rate") {
      const std::string v = value("--log-rate");
      char* end = nullptr;
      log_rate_Hz = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(log_rate_Hz >= 1.0 && log_rate_Hz <= 1000.0)) {
        std::fprintf(stderr, "strider-scenario: --log-rate must be a number of Hz in [1, 1000], got '%s'\n", v.c_str());
        return 2;
      }
    }
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "strider-scenario: unknown option '%s'\n", a.c_str());
      return 2;
    } else if (scenario_path.empty()) scenario_path = a;
    else {
      std::fprintf(stderr, "strider-scenario: unexpected argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (scenario_path.empty() || out_dir.empty()) {
    usage(stderr);
    return 2;
  }
  if (mode != "sil" && mode != "hil") {
    std::fprintf(stderr, "strider-scenario: --mode must be hil or sil, got '%s'\n", mode.c_str());
    return 2;
  }
  if (clock != "lockstep" && clock != "realtime") {
    std::fprintf(stderr, "strider-scenario: --clock must be lockstep or realtime, got '%s'\n", clock.c_str());
    return 2;
  }
  Scenario sc;
  try {
    sc = load_scenario(scenario_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-scenario: %s\n", e.what());
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "strider-scenario: %s: cannot create output directory: %s\n", out_dir.c_str(),
                 ec.message().c_str());
    return 2;
  }
  SilOptions opt;
  opt.robot_yaml = robot;
  try {
    opt.controller = strider::controller::load_controller_settings(controller);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-scenario: %s\n", e.what());
    return 2;
  }
  opt.realtime = clock == "realtime";
  opt.log_rate_Hz = log_rate_Hz;
  opt.progress = [&](double t, double d) {
    std::fprintf(stderr, "\r%s: t = %5.1f / %.1f s", sc.name.c_str(), t, d);
    std::fflush(stderr);
  };
  SilResult res;
  std::string hil_error;
  try {
    if (mode == "sil") {
      res = run_sil(sc, opt);
      write_report(out_dir, sc, res, mode, clock);
    } else {
      HilOptions h;
      h.robot_yaml = robot;
      h.daemon_config = daemon_config;
      h.controller_yaml = controller;
      h.bin_dir = std::filesystem::canonical("/proc/self/exe").parent_path().string();
      h.out_dir = out_dir;
      h.realtime = opt.realtime;
      h.bus_uri = bus_uri;
      h.start_timeout_s = start_timeout_s;
      h.stall_timeout_s = stall_timeout_s;
      h.progress = opt.progress;
      const HilResult hr = run_hil(sc, h);
      res = hr.run;
      write_report(out_dir, sc, res, mode, clock, ReportExtras{hr.transport, hr.daemon_timing_json, hr.error});
      hil_error = hr.error;
      if (!hr.error.empty()) std::fprintf(stderr, "\nstrider-scenario: HIL run ended early: %s\n", hr.error.c_str());
    }
    write_log_csv(out_dir + "/log.csv", res.log);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nstrider-scenario: %s\n", e.what());
    return 2;
  }
  const Metrics& m = res.metrics;
  // A fall names the fall's time (report.json fall_time_s), then when the run stopped.
  char outcome[96];
  if (m.fell)
    std::snprintf(outcome, sizeof outcome, "FELL at %.2f s, run stopped at %.2f s", m.fall_time_s.value_or(m.duration_s),
                  m.duration_s);
  else
    std::snprintf(outcome, sizeof outcome, "ok after %.2f s", m.duration_s);
  std::fprintf(stderr, "\n%s: %s (wall %.1f s), max tracked %.2f m/s, vx last 2 s %.2f m/s, height %.3f m [%.3f, %.3f]\n",
               sc.name.c_str(), outcome, res.wall_s, m.max_tracked_speed_mps, m.vx_mean_last2s_mps, m.height_mean_m,
               m.height_min_m, m.height_max_m);
  if (plots) {
    const char* script_env = std::getenv("STRIDER_PLOT_SCRIPT");
    const std::string script = script_env ? script_env : std::string(STRIDER_SOURCE_DIR) + "/tools/plot/plot_run.py";
    const std::string cmd = "python3 '" + script + "' '" + out_dir + "'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "strider-scenario: warning: plotting failed (%s)\n", cmd.c_str());
  }
  std::printf("%s/report.json\n", out_dir.c_str());
  return hil_error.empty() ? 0 : 3;
}
