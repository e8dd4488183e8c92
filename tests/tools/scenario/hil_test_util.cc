#include "tests/tools/scenario/hil_test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "daemon/supervisor/fault.h"

#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"

namespace strider::scenario::test_hil {

HilOptions options(const std::string& suffix) {
  HilOptions o;
  o.robot_yaml = test::source_path("config/robot/strider.yaml");
  o.daemon_config = test::source_path("config/striderd.yaml");
  o.controller_yaml = test::source_path("config/controller/default.yaml");
  o.bin_dir = test::binary_path("bin");
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  o.out_dir = (std::filesystem::temp_directory_path() /
               ("strider_hil_" + std::to_string(getpid()) + "_" + info->name() + suffix))
                  .string();
  std::filesystem::remove_all(o.out_dir);
  std::filesystem::create_directories(o.out_dir);
  return o;
}

std::vector<FaultLine> read_fault_log(const std::string& out_dir) {
  std::vector<FaultLine> v;
  std::ifstream in(out_dir + "/daemon/faults.log");
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[6];
    for (int i = 0; i < 5; ++i) std::getline(ss, f[i], ',');
    std::getline(ss, f[5]);
    FaultLine l;
    l.t_s = std::stod(f[0]);
    l.code = std::stoi(f[2]);
    l.active = f[3] == "1";
    l.source = std::stoi(f[4]);
    l.text = f[5];
    v.push_back(l);
  }
  return v;
}

const FaultLine* first_line(const std::vector<FaultLine>& log, int code) {
  for (const FaultLine& l : log)
    if (l.code == code && l.active) return &l;
  return nullptr;
}

double damp_time(const std::vector<FaultLine>& log) {
  return first_time(log, static_cast<int>(daemon::FaultCode::kStateChange), "-> damp");
}

void expect_damped_at(const std::vector<FaultLine>& log, double t_fault) {
  const double t_damp = damp_time(log);
  ASSERT_GE(t_damp, 0.0) << "never damped";
  EXPECT_NEAR(t_damp, t_fault, 1e-9) << "damping must start in the tick the fault is detected";
  EXPECT_LT(first_time(log, code(daemon::FaultCode::kStateChange), "damp -> "), 0.0)
      << "left damping without an operator stand";
}

Scenario fault_walk(double duration_s) {
  const std::string d = std::to_string(duration_s);
  return parse_scenario("name: hil_fault\nduration_s: " + d +
                            "\nheight_m: 0.75\ncontroller: mpc_thoc\ncommand:\n  - {t: 0.0, vx: 0.0}\n"
                            "  - {t: 1.0, vx: 0.5, shape: quintic}\n  - {t: " + d + ", vx: 0.5}\n",
                        "hil_fault");
}

void expect_daemon_kept_running(const HilResult& r, double duration_s) {
  EXPECT_EQ(r.error, "") << "the daemon or the plant did not finish cleanly";
  ASSERT_FALSE(r.run.log.empty());
  EXPECT_GT(r.run.log.back().truth.t_s, duration_s - 0.1) << "the daemon's log stops early";
}

void use_config_copy(HilOptions& o, const std::string& robot_yaml, const std::string& extra) {
  std::ifstream cfg_in(o.daemon_config);
  std::stringstream cfg;
  cfg << cfg_in.rdbuf();
  const std::string conf_dir = test::source_path("config");
  std::string c = cfg.str();
  c = std::regex_replace(c, std::regex("robot: robot/strider.yaml"),
                         "robot: " + (robot_yaml.empty() ? conf_dir + "/robot/strider.yaml" : robot_yaml));
  c = std::regex_replace(c, std::regex("controller: controller/"), "controller: " + conf_dir + "/controller/");
  c = std::regex_replace(c, std::regex("can_map: can/"), "can_map: " + conf_dir + "/can/");
  c = std::regex_replace(c, std::regex("config: dds/"), "config: " + conf_dir + "/dds/");
  o.daemon_config = (std::filesystem::path(o.out_dir) / "striderd_test.yaml").string();
  std::ofstream(o.daemon_config) << c << "\n" << extra;
}

double first_time(const std::vector<FaultLine>& log, int code, const std::string& text_contains) {
  for (const FaultLine& l : log)
    if (l.code == code && l.active && l.text.find(text_contains) != std::string::npos) return l.t_s;
  return -1.0;
}

}  // namespace strider::scenario::test_hil
