// striderd's configuration: the shipped config/striderd.yaml loads with the documented
// defaults, and every kind of broken file fails naming the file, the key path and what was
// expected.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "daemon/config/daemon_config.h"
#include "tests/support/load_error.h"
#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"

namespace strider::daemon {
namespace {

namespace fs = std::filesystem;
using test::read_text;

const std::string kShipped = test::source_path("config/striderd.yaml");

std::string normal(const std::string& relative) { return fs::path(test::source_path(relative)).lexically_normal().string(); }

TEST(DaemonConfig, ShippedFileLoadsWithTheDocumentedDefaults) {
  const DaemonConfig c = load_daemon_config(kShipped);
  EXPECT_EQ(c.source, kShipped);
  EXPECT_EQ(c.robot_yaml, normal("config/robot/strider.yaml"));
  EXPECT_EQ(c.controller_yaml, normal("config/controller/default.yaml"));
  EXPECT_EQ(c.can_map_yaml, normal("config/can/can_map.yaml"));
  EXPECT_EQ(c.bus_uri, "virtual:strider");
  EXPECT_EQ(c.clock, "realtime");
  EXPECT_EQ(c.servo_period_s, 0.001);
  EXPECT_EQ(c.thoc_divider, 2);
  EXPECT_EQ(c.mpc_divider, 10);
  EXPECT_EQ(c.servo.priority, 90);
  EXPECT_EQ(c.thoc.priority, 80);
  EXPECT_EQ(c.mpc.priority, 70);
  EXPECT_EQ(c.telemetry.priority, 0);
  for (const ThreadSettings& t : {c.servo, c.thoc, c.mpc, c.telemetry}) EXPECT_EQ(t.cpu, -1);
  EXPECT_EQ(c.telemetry_period_s, 0.01);
  EXPECT_TRUE(c.lock_memory);
  EXPECT_EQ(c.stack_prefault_bytes, 262144u);
  EXPECT_EQ(c.feedback_timeout_s, 0.0008);
  EXPECT_EQ(c.lockstep_reply_timeout_s, 2.0);
  EXPECT_EQ(c.heartbeat_period_s, 0.02);
  EXPECT_EQ(c.node_heartbeat_timeout_s, 0.05);
  EXPECT_EQ(c.boot_timeout_s, 5.0);
  EXPECT_EQ(c.node_silent_periods, 3);
  EXPECT_EQ(c.imu_max_age_s, 0.005);
  EXPECT_EQ(c.max_abs_roll_pitch_rad, 0.8);
  EXPECT_EQ(c.joint_limit_margin_rad, 0.05);
  EXPECT_EQ(c.mpc_fail_ticks, 5);
  EXPECT_EQ(c.thoc_fail_ticks, 10);
  EXPECT_EQ(c.stand_up_s, 0.05);  // the supervisor's stand-up = the controller's walk_start_s
  EXPECT_EQ(c.stand_clear_s, 0.2);
  EXPECT_EQ(c.max_vx_mps, 3.0);
  EXPECT_EQ(c.max_vy_mps, 0.6);
  EXPECT_EQ(c.max_wz_radps, 1.0);
  EXPECT_EQ(c.deadman_s, 0.5);
  EXPECT_TRUE(c.dds_enabled);
  EXPECT_EQ(c.dds_domain_id, 0);
  EXPECT_EQ(c.dds_config_xml, normal("config/dds/loopback.xml"));
  EXPECT_EQ(c.log_dir, "");
}

/// describe() without the lines of file paths (the struct leaves those empty).
std::string without_paths(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    const std::string key = line.substr(0, line.find(':'));
    if (key != "source" && key != "robot" && key != "controller" && key != "can_map" && key != "dds.config")
      out += line + "\n";
  }
  return out;
}

TEST(DaemonConfig, ShippedFileAgreesWithTheStructDefaults) {
  // The struct's initialisers and the file document the same numbers.
  EXPECT_EQ(without_paths(describe(load_daemon_config(kShipped))), without_paths(describe(DaemonConfig{})));
}

TEST(DaemonConfig, DescribePrintsOneLinePerKey) {
  const std::string text = describe(load_daemon_config(kShipped));
  EXPECT_NE(text.find("threads.servo.priority: 90\n"), std::string::npos) << text;
  EXPECT_NE(text.find("can.feedback_timeout_s: 0.0008\n"), std::string::npos) << text;
  EXPECT_NE(text.find("dds.domain_id: 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("log.dir: \"\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("robot: " + normal("config/robot/strider.yaml") + "\n"), std::string::npos) << text;
  // Every "key: value" line of the file (not the section headers) has its line, plus source.
  const std::string file = read_text(kShipped);
  const std::regex leaf(R"(^\s*[a-zA-Z_]+: *[^#\s])", std::regex::multiline);  // keys may end in a unit (_Pa)
  const auto leaves = std::distance(std::sregex_iterator(file.begin(), file.end(), leaf), std::sregex_iterator());
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), leaves + 1) << text;
}

// ---- broken files ---------------------------------------------------------------------

/// One broken variant of the shipped file: the first `from` after `anchor` becomes `to`.
/// `message` is what follows "FILE: " ({dir}: the temp dir; a trailing "..." matches a prefix).
struct BadCase {
  const char* name;
  const char* anchor;
  const char* from;
  const char* to;
  const char* message;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

/// Variants are written into a temp dir whose robot/, controller/, can/ and dds/ link to the
/// source tree's, so the shipped relative paths resolve there too.
class BrokenFile : public ::testing::TestWithParam<BadCase> {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& ch : name)
      if (ch == '/') ch = '_';
    dir_ = fs::temp_directory_path() / ("strider_daemon_cfg_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);  // a crashed run with the same pid may have left one behind
    fs::create_directories(dir_);
    for (const char* sub : {"robot", "controller", "can", "dds"})
      fs::create_directory_symlink(test::source_path(std::string("config/") + sub), dir_ / sub);
    path_ = (dir_ / "striderd.yaml").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The shipped text with the first `from` after `anchor` replaced by `to`.
  static std::string edited(const std::string& anchor, const std::string& from, const std::string& to) {
    std::string text = read_text(kShipped);
    const auto a = text.find(anchor);
    const auto p = a == std::string::npos ? a : text.find(from, a);
    if (p == std::string::npos) {
      ADD_FAILURE() << "'" << from << "' after '" << anchor << "' not in the shipped file";
      return text;
    }
    return text.replace(p, from.size(), to);
  }

  fs::path dir_;
  std::string path_;
};

TEST_P(BrokenFile, IsRejectedNamingFileKeyAndExpectation) {
  const BadCase& c = GetParam();
  std::ofstream(path_) << edited(c.anchor, c.from, c.to);
  try {
    load_daemon_config(path_);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(test::load_error_matches(e.what(), path_, c.message, dir_.string()));
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, BrokenFile,
    ::testing::Values(
        BadCase{"missing_key", "  thoc:", "    priority: 80\n", "", "threads.thoc.priority: missing (required)"},
        BadCase{"missing_section", "log:", "log:\n  dir: \"\"", "", "log: missing (required)"},
        BadCase{"wrong_type", "realtime:", "lock_memory: true", "lock_memory: sometimes",
                "realtime.lock_memory: expected true or false, got 'sometimes'"},
        BadCase{"quoted_number", "dds:", "domain_id: 0", "domain_id: \"0\"",
                "dds.domain_id: expected an integer in 0..230, got the quoted string '0'"},
        BadCase{"list_for_a_scalar", "safety:", "node_silent_periods: 3", "node_silent_periods: [3]",
                "safety.node_silent_periods: expected an integer in 1..100, got a list"},
        BadCase{"out_of_range", "  servo:", "period_s: 0.001", "period_s: 0.01",
                "threads.servo.period_s: expected a servo period in [0.0005, 0.005] s, got 0.01"},
        BadCase{"domain_id_out_of_range", "dds:", "domain_id: 0", "domain_id: 231",
                "dds.domain_id: expected an integer in 0..230, got 231"},
        BadCase{"state_decimation_zero", "dds:", "state_decimation: 2", "state_decimation: 0",
                "dds.state_decimation: expected an integer in 1..1000, got 0"},
        BadCase{"heartbeat_past_consumer_time", "can:", "heartbeat_period_s: 0.02", "heartbeat_period_s: 0.05",
                "can.heartbeat_period_s: expected a period in [0.001, 0.05) s (below the nodes' 50 ms consumer "
                "time), got 0.05"},
        BadCase{"priority_120", "  servo:", "priority: 90", "priority: 120",
                "threads.servo.priority: expected an integer in 1..99, got 120"},
        BadCase{"priority_order", "  mpc:", "priority: 70", "priority: 85",
                "threads.mpc.priority: expected a priority below threads.thoc.priority = 80 (a faster thread "
                "preempts a slower one), got 85"},
        BadCase{"unknown_key", "threads:", "  servo:", "  servo_hz: 1000\n  servo:",
                "threads.servo_hz: unknown key (expected one of: servo, thoc, mpc, telemetry)"},
        BadCase{"unknown_top_level_key", "log:", "log:", "extra: 1\nlog:",
                "extra: unknown key (expected one of: robot, controller, can_map, bus, clock, threads, realtime, "
                "can, safety, command, test_hooks, dds, log)"},
        BadCase{"test_hook_time", "log:", "log:", "test_hooks:\n  inject_mpc_failure_from_s: -2\nlog:",
                "test_hooks.inject_mpc_failure_from_s: expected a daemon time >= 0 s (or -1: off), got -2"},
        BadCase{"unknown_test_hook", "log:", "log:", "test_hooks:\n  fail_everything: 1\nlog:",
                "test_hooks.fail_everything: unknown key (expected one of: inject_mpc_failure_from_s, "
                "inject_thoc_failure_from_s)"},
        BadCase{"pressure_margin", "safety:", "pressure_margin_Pa: 2.0e6", "pressure_margin_Pa: 30e6",
                "safety.pressure_margin_Pa: expected a margin in [0, 20e6] Pa, got 30e6"},
        BadCase{"nan", "safety:", "imu_max_age_s: 0.005", "imu_max_age_s: .nan",
                "safety.imu_max_age_s: expected an age in [0.001, 0.1] s, got .nan"},
        BadCase{"inf", "can:", "boot_timeout_s: 5.0", "boot_timeout_s: .inf",
                "can.boot_timeout_s: expected a wait in [0.1, 60] s, got .inf"},
        BadCase{"malformed_yaml", "threads:", "  servo:\n", "  servo: [\n", "cannot parse: line ..."},
        BadCase{"bad_clock", "clock:", "realtime", "wallclock", "clock: expected realtime | lockstep, got 'wallclock'"},
        BadCase{"divider_not_a_multiple", "  thoc:", "divider: 2", "divider: 3",
                "threads.mpc.divider: expected a multiple of threads.thoc.divider = 3 (an MPC update starts on a "
                "THOC tick), got 10"},
        BadCase{"missing_robot_file", "robot:", "robot/strider.yaml", "robot/nope.yaml",
                "robot: expected an existing robot YAML file, got {dir}/robot/nope.yaml (no such file)"},
        BadCase{"missing_dds_file", "dds:", "dds/loopback.xml", "dds/none.xml",
                "dds.config: expected an existing Cyclone DDS XML file or \"\", got {dir}/dds/none.xml (no such "
                "file)"},
        BadCase{"feedback_timeout_not_below_period", "can:", "feedback_timeout_s: 0.0008", "feedback_timeout_s: 0.001",
                "can.feedback_timeout_s: expected a wait < threads.servo.period_s = 0.001 s (the servo tick must "
                "still compute and send), got 0.001"},
        BadCase{"deadman_within_telemetry_period", "  telemetry:", "period_s: 0.01", "period_s: 0.5",
                "command.deadman_s: expected more than threads.telemetry.period_s = 0.5 s (commands are taken in "
                "once per telemetry period), got 0.5"},
        BadCase{"bad_bus_uri", "bus:", "virtual:strider", "can0",
                "bus: expected virtual:NAME[?options] or socketcan[:IFACE] (protocol::bus_uri), got 'can0'"},
        BadCase{"log_dir_is_a_file", "log:", "dir: \"\"", "dir: robot/strider.yaml",
                "log.dir: expected a directory or \"\", got {dir}/robot/strider.yaml (not a directory)"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

class ShippedTextInTempDir : public BrokenFile {};

TEST_F(ShippedTextInTempDir, LoadsAndResolvesPathsThere) {
  std::ofstream(path_) << read_text(kShipped);
  EXPECT_EQ(load_daemon_config(path_).robot_yaml, (dir_ / "robot" / "strider.yaml").string());
  std::ofstream(path_) << edited("controller:", "controller/default.yaml", "\"\"");
  EXPECT_EQ(load_daemon_config(path_).controller_yaml, "");  // "" = compiled defaults
}

TEST(DaemonConfig, UnreadableFile) {
  try {
    load_daemon_config("/nonexistent/striderd.yaml");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/striderd.yaml: cannot read: No such file or directory");
  }
}

}  // namespace
}  // namespace strider::daemon
