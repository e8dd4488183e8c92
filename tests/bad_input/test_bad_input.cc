// The bad-input suite (issue 13): every broken file of cases.yaml is rejected by its loader with
// a message that starts with the file's path and says which key was wrong and what was expected.
// A case that is accepted, crashes, or gives another message fails. Each broken file is also
// kept in the build tree (BUILD/bad_input/NAME/) for a reader who wants to see it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "control/controller/load_controller_settings.h"
#include "control/model/model.h"
#include "control/robot/load_robot_config.h"
#include "control/yaml/strict_yaml.h"
#include "daemon/config/daemon_config.h"
#include "drivers/protocol/can_map.h"
#include "sim_plant/app/plant_scenario.h"
#include "sim_plant/mujoco/floating_model.h"
#include "tests/support/load_error.h"
#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"
#include "tools/scenario/scenario.h"

namespace strider {
namespace {

namespace fs = std::filesystem;
using test::read_text;

struct Edit {
  std::string after, replace, with;
};

struct BadInput {
  std::string name, loader, base, file, text, expect;
  bool has_text = false;
  std::vector<Edit> edits;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

const std::string kCases = "tests/bad_input/cases.yaml";

std::vector<BadInput> read_cases() {
  yaml::MapReader root = yaml::YamlFile::load(test::source_path(kCases)).root();
  yaml::SequenceReader list = root.sequence("cases");
  std::vector<BadInput> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    yaml::MapReader m = list.map(i);
    BadInput c;
    c.name = m.string("name");
    c.loader = m.one_of("loader", {"daemon", "robot", "controller", "can_map", "scenario", "plant_scenario", "urdf",
                                   "urdf_mujoco"});
    c.expect = m.string("expect");
    c.has_text = m.has("text");
    if (c.has_text) {
      c.text = m.string("text", true);
      c.file = m.optional_string("file", c.name + (c.loader.rfind("urdf", 0) == 0 ? ".urdf" : ".yaml"));
    } else {
      c.base = m.string("base");
      c.file = m.optional_string("file", fs::path(c.base).filename().string());
      yaml::SequenceReader edits = m.sequence("edits");
      for (std::size_t k = 0; k < edits.size(); ++k) {
        yaml::MapReader e = edits.map(k);
        c.edits.push_back({e.string("after", true), e.string("replace"), e.string("with", true)});
        e.finish();
      }
    }
    m.finish();
    out.push_back(c);
  }
  root.finish();
  return out;
}

/// Calls the case's loader on `path`; each throws std::runtime_error (or a subclass) on bad input.
void load(const std::string& loader, const std::string& path) {
  static const std::map<std::string, std::function<void(const std::string&)>> loaders = {
      {"daemon", [](const std::string& p) { daemon::load_daemon_config(p); }},
      {"robot", [](const std::string& p) { robot::load_robot_config(p); }},
      {"controller", [](const std::string& p) { controller::load_controller_settings(p); }},
      {"can_map", [](const std::string& p) { protocol::load_can_map(p); }},
      {"scenario", [](const std::string& p) { scenario::load_scenario(p); }},
      {"plant_scenario", [](const std::string& p) { plant::load_plant_scenario(p); }},
      {"urdf", [](const std::string& p) { model::load_model(p); }},
      {"urdf_mujoco", [](const std::string& p) { plant::load_floating_model(p); }},
  };
  loaders.at(loader)(path);
}

class BadInputSuite : public ::testing::TestWithParam<BadInput> {
 protected:
  /// The broken file, written into BUILD/bad_input/NAME/ beside links to the base's siblings.
  std::string write_case(const BadInput& c) {
    const fs::path dir = fs::path(test::binary_path("bad_input")) / c.name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string text = c.text;
    if (!c.has_text) {
      const fs::path base = test::source_path(c.base);
      for (const auto& e : fs::directory_iterator(base.parent_path()))
        if (e.path().filename() != c.file) fs::create_symlink(e.path(), dir / e.path().filename());
      text = read_text(base.string());
      for (const Edit& e : c.edits) {
        const auto a = text.find(e.after);
        const auto p = a == std::string::npos ? a : text.find(e.replace, a);
        if (p == std::string::npos) {
          ADD_FAILURE() << c.name << ": '" << e.replace << "' after '" << e.after << "' is not in " << c.base;
          continue;
        }
        text.replace(p, e.replace.size(), e.with);
      }
    }
    const fs::path path = dir / c.file;
    std::ofstream(path) << text;
    return path.string();
  }
};

TEST_P(BadInputSuite, IsRejectedNamingFileKeyAndExpectation) {
  const BadInput& c = GetParam();
  const std::string path = write_case(c);
  try {
    load(c.loader, path);
    FAIL() << c.name << ": the " << c.loader << " loader accepted " << path;
  } catch (const std::runtime_error& e) {
    if (std::getenv("STRIDER_BAD_INPUT_PRINT")) std::printf("%s | %s\n", c.name.c_str(), e.what());
    EXPECT_TRUE(test::load_error_matches(e.what(), path, c.expect, fs::path(path).parent_path().string()));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputSuite, ::testing::ValuesIn(read_cases()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

/// The command that makes a binary read the case's file, or "" when no binary reads it alone.
std::string command_for(const BadInput& c, const std::string& path) {
  const std::string plant = test::binary_path("bin/strider-plant") + " --bus virtual:bad-input-" +
                            std::to_string(::getpid()) + " --robot ";
  const std::string striderd = test::binary_path("bin/striderd") + " --no-dds --config ";
  if (c.loader == "daemon") return striderd + path;
  if (c.loader == "controller")
    return striderd + test::source_path("config/striderd.yaml") + " --bus virtual:bad-input-" +
           std::to_string(::getpid()) + " --controller " + path;
  if (c.loader == "robot") return plant + path;
  if (c.loader == "plant_scenario")
    return plant + test::source_path("config/robot/strider.yaml") + " --scenario " + path;
  if (c.loader == "scenario")
    return test::binary_path("bin/strider-scenario") + " run " + path + " --mode sil --out " +
           (fs::path(path).parent_path() / "out").string();
  return "";
}

// The same files given to the binaries a user runs: each exits with a status (no signal, no
// core), prints "PROGRAM: FILE: key: expected ..." as its last line, and starts nothing.
// (CAN map and URDF files are read by the same binaries through striderd.yaml and the robot
// YAML; the loader cases above cover their messages.)
class BadInputBinary : public BadInputSuite {};

TEST_P(BadInputBinary, ExitsWithTheMessage) {
  const BadInput& c = GetParam();
  const std::string path = write_case(c);
  const std::string cmd = command_for(c, path);
  ASSERT_FALSE(cmd.empty()) << c.loader;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), p)) out += buf;
  const int st = ::pclose(p);
  ASSERT_TRUE(WIFEXITED(st)) << cmd << " died of a signal: " << out;
  EXPECT_NE(WEXITSTATUS(st), 0) << cmd << " accepted the file: " << out;
  // The last line is the error: "PROGRAM: FILE: ..." (the program's name, then the file).
  std::string last = out;
  while (!last.empty() && last.back() == '\n') last.pop_back();
  last = last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1);
  const std::string program = fs::path(cmd.substr(0, cmd.find(' '))).filename().string();
  EXPECT_EQ(last.rfind(program + ": " + path + ": ", 0), 0u) << cmd << ": the last line is not the error: " << out;
  // Nothing started: no supervisor state change, no plant step.
  EXPECT_EQ(out.find(" -> wait_nodes"), std::string::npos) << cmd << " started running: " << out;
  EXPECT_EQ(out.find("stopped at t ="), std::string::npos) << cmd << " started running: " << out;
}

std::vector<BadInput> cases_read_by_a_binary() {
  std::vector<BadInput> out;
  for (const BadInput& c : read_cases())
    if (!command_for(c, "x").empty()) out.push_back(c);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputBinary, ::testing::ValuesIn(cases_read_by_a_binary()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(BadInputSuite, CoversAtLeastFortyFilesOfEveryKind) {
  const std::vector<BadInput> cases = read_cases();
  EXPECT_GE(cases.size(), 40u);
  std::map<std::string, int> per_loader;
  for (const BadInput& c : cases) ++per_loader[c.loader];
  for (const char* l : {"daemon", "robot", "controller", "can_map", "scenario", "plant_scenario", "urdf", "urdf_mujoco"})
    EXPECT_GE(per_loader[l], 2) << l;
}

}  // namespace
}  // namespace strider
