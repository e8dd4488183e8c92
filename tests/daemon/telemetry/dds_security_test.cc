// Who may command the robot (issue 13): striderd on a `secure` DDS configuration (made by
// scripts/dds-security-setup), in this process, with strider-plant in lockstep. Walk commands
// from an unauthenticated participant (loopback.xml), from an identity of another CA and from
// the robot's read-only monitor identity never reach the supervisor; the operator's do.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <thread>

#include "daemon/config/daemon_config.h"
#include "daemon/striderd/daemon.h"
#include "daemon/telemetry/dds_security.h"
#include "tests/daemon/telemetry/child_process.h"
#include "tests/support/plant_process.h"
#include "tests/support/test_paths.h"

namespace strider::daemon {
namespace {

namespace fs = std::filesystem;

class DdsSecurity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("strider_dds_security_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const std::string cmd = "bash " + test::source_path("scripts/dds-security-setup") + " " + dir_.string() + " >/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  /// Runs striderd (this process) on the secure configuration with strider-plant, stands up,
  /// runs dds_test_sender walk once per config (each for `seconds`, one after the other), stops;
  /// returns the senders' exit statuses and whether the supervisor ever walked (faults.log).
  static std::vector<int> run(const std::vector<std::string>& configs, double seconds, bool* walked) {
    DaemonConfig cfg = load_daemon_config(test::source_path("config/striderd.yaml"));
    cfg.dds_config_xml = (dir_ / "striderd.xml").string();
    const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(runs_++);
    const std::string bus = "virtual:dds_security_" + tag + "?bitrate=0";
    const fs::path logs = dir_ / ("logs_" + tag) / "daemon";  // striderd creates it (log.dir)
    DaemonOptions opt;
    opt.bus_uri = bus;
    opt.clock = "lockstep";
    opt.log_dir = logs.string();
    opt.dds_domain = 1 + static_cast<int>(::getpid() % 200);
    test::PlantProcess plant(bus);
    Daemon d(cfg, opt);
    for (const std::string& w : d.warnings())
      EXPECT_EQ(w.find("DDS Security is NOT configured"), std::string::npos) << "secure configuration reported unsecured";
    d.start();
    while (d.bus().counters().cycles < 200 && plant.running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::vector<int> status;
    for (const std::string& c : configs) {
      dds::test::ChildProcess sender({test::binary_path("bin/dds_test_sender"), "walk", std::to_string(opt.dds_domain), c,
                                      "sec-test", std::to_string(seconds)});
      status.push_back(sender.wait_exit(seconds + 15.0));
    }
    d.request_stop();
    d.join();
    std::ifstream in(logs / "faults.log");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_NE(ss.str().find("stand_up -> stand"), std::string::npos) << "the robot never stood: " << ss.str();
    *walked = ss.str().find("-> walk") != std::string::npos;
    return status;
  }

  static int runs_;
  static fs::path dir_;
};
fs::path DdsSecurity::dir_;
int DdsSecurity::runs_ = 0;

// Exit statuses of dds_test_sender: 2 = no command reader matched within the time, 1 = set-up
// error (the monitor identity's writer refused by access control), 0 = commands sent.
TEST_F(DdsSecurity, UnauthenticatedForeignAndReadOnlyParticipantsNeverCommandTheRobot) {
  bool walked = true;
  const std::vector<int> st = run({test::source_path("config/dds/loopback.xml"), (dir_ / "intruder.xml").string(),
                                   (dir_ / "monitor.xml").string()},
                                  2.0, &walked);
  ASSERT_EQ(st.size(), 3u);
  EXPECT_EQ(st[0], 2) << "an unauthenticated participant matched the daemon's command reader";
  EXPECT_EQ(st[1], 2) << "another CA's identity matched the daemon's command reader";
  EXPECT_EQ(st[2], 1) << "the read-only monitor identity could create a command writer";
  EXPECT_FALSE(walked) << "a walk command from one of them reached the supervisor";
}

TEST_F(DdsSecurity, TheOperatorIdentityCommandsTheRobot) {
  bool walked = false;
  const std::vector<int> st = run({(dir_ / "operator.xml").string()}, 3.0, &walked);
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0], 0);
  EXPECT_TRUE(walked) << "the operator's walk command did not reach the supervisor";
}

TEST(DdsSecurityInspection, LoopbackIsUnsecuredOnLoAndTheWarningSaysSo) {
  const std::string f = test::source_path("config/dds/loopback.xml");
  const dds::DdsSecurityInfo info = dds::inspect_dds_security(f);
  EXPECT_FALSE(info.secured);
  ASSERT_EQ(info.interfaces.size(), 1u);
  EXPECT_EQ(info.interfaces[0], "lo");
  const std::string w = dds::unsecured_warning(info, f);
  EXPECT_NE(w.find("NOT configured"), std::string::npos) << w;
  EXPECT_NE(w.find("reaches lo can command"), std::string::npos) << w;
}

TEST(DdsSecurityInspection, CommentedOutSecurityDoesNotCountAndMissingFileIsNamed) {
  const fs::path f = fs::temp_directory_path() / ("strider_dds_comment_" + std::to_string(::getpid()) + ".xml");
  {
    std::FILE* out = std::fopen(f.c_str(), "w");
    ASSERT_NE(out, nullptr);
    std::fputs("<CycloneDDS><Domain><!-- <Security><Authentication/></Security> --></Domain></CycloneDDS>\n", out);
    std::fclose(out);
  }
  EXPECT_FALSE(dds::inspect_dds_security(f.string()).secured);
  EXPECT_TRUE(dds::inspect_dds_security(f.string()).interfaces.empty());
  EXPECT_NE(dds::unsecured_warning(dds::inspect_dds_security(f.string()), f.string()).find("default interface"),
            std::string::npos);
  fs::remove(f);
  try {
    dds::inspect_dds_security("/nonexistent/dds.xml");
    FAIL() << "accepted a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dds.xml: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace strider::daemon
