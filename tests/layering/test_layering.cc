// Layering (STYLE.md 11, ARCHITECTURE.md): control/ is pure algorithms - it
// never includes drivers, the plant, the daemon, tools, MuJoCo, DDS or thread
// primitives. drivers/ never includes the daemon, the plant or tools.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

namespace {

namespace fs = std::filesystem;

// Every "#include" line of the .h/.cc files below `dir` that contains one of `banned`.
std::vector<std::string> offending_includes(const std::string& dir, const std::vector<std::string>& banned) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(strider::test::source_path(dir))) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    std::ifstream in(e.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.rfind("#include", 0) != 0) continue;
      for (const std::string& b : banned)
        if (line.find(b) != std::string::npos) out.push_back(e.path().string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

TEST(Layering, ControlIncludesNoIoThreadsOrSimulator) {
  const auto bad = offending_includes("control", {"\"drivers/", "\"sim_plant/", "\"daemon/", "\"tools/", "<mujoco",
                                                   "dds", "<thread>", "<mutex>", "<condition_variable>",
                                                   "<linux/can"});
  EXPECT_TRUE(bad.empty()) << join(bad);
}

TEST(Layering, DriversIncludeNoDaemonPlantOrTools) {
  const auto bad = offending_includes("drivers", {"\"daemon/", "\"sim_plant/", "\"tools/", "<mujoco"});
  EXPECT_TRUE(bad.empty()) << join(bad);
}

TEST(Layering, ScannerFindsIncludes) {
  // The scanner itself works: control/ does include Eigen.
  EXPECT_FALSE(offending_includes("control", {"<Eigen/"}).empty());
}

}  // namespace
