#include "tests/tools/scenario/hil_test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

double first_time(const std::vector<FaultLine>& log, int code, const std::string& text_contains) {
  for (const FaultLine& l : log)
    if (l.code == code && l.active && l.text.find(text_contains) != std::string::npos) return l.t_s;
  return -1.0;
}

}  // namespace strider::scenario::test_hil
