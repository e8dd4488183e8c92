// The whole daemon in HIL (in this process, strider-plant as a child on a fresh virtual bus,
// lockstep): after the first second of daemon time, its real-time threads (servo, THOC, MPC)
// make no malloc-level allocation (malloc, calloc, realloc, aligned variants: Eigen's
// temporaries included), counted per kernel thread id by tests/support/alloc_counter.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "daemon/config/daemon_config.h"
#include "daemon/striderd/daemon.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/plant_process.h"
#include "tests/support/test_paths.h"

namespace strider::daemon {
namespace {

// Wait (wall clock, bounded) until the daemon has run `cycles` servo cycles; fails at once
// if the plant exited.
::testing::AssertionResult wait_cycles(const Daemon& d, test::PlantProcess& plant, std::uint64_t cycles,
                                       double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (d.bus().counters().cycles < cycles) {
    if (!plant.running())
      return ::testing::AssertionFailure() << "strider-plant exited with status " << plant.exit_status() << " after "
                                           << d.bus().counters().cycles << " servo cycles";
    if (std::chrono::steady_clock::now() > end)
      return ::testing::AssertionFailure() << "timed out after " << d.bus().counters().cycles << " servo cycles";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return ::testing::AssertionSuccess();
}

TEST(DaemonAllocation, RealtimeThreadsDoNotAllocateAfterTheFirstSecond) {
  DaemonConfig cfg = load_daemon_config(test::source_path("config/striderd.yaml"));
  const std::string base = "virtual:daemon_alloc_" + std::to_string(getpid()) + "?bitrate=0";
  const std::string logs = (std::filesystem::temp_directory_path() / ("strider_alloc_" + std::to_string(getpid()))).string();
  std::filesystem::create_directories(logs);
  DaemonOptions opt;
  opt.bus_uri = base;
  opt.clock = "lockstep";
  opt.log_dir = logs;                           // the log ring and CSV writer run too
  opt.dds_domain = 1 + static_cast<int>(getpid() % 200);  // the command intake runs (no sender)

  test::PlantProcess plant(base, {"--duration", "4"});

  Daemon d(cfg, opt);
  d.start();
  ASSERT_TRUE(wait_cycles(d, plant, 1000, 120.0)) << "the daemon did not run 1 s of servo cycles";
  const std::array<int, 3> tid = d.realtime_tids();
  std::array<std::size_t, 3> at_1s{};
  for (int i = 0; i < 3; ++i) {
    ASSERT_GT(tid[i], 0);
    at_1s[i] = test::allocation_count_of_thread(tid[i]);
  }
  ASSERT_TRUE(wait_cycles(d, plant, 3000, 240.0)) << "the daemon did not run 3 s of servo cycles";
  std::array<std::size_t, 3> at_3s{};
  for (int i = 0; i < 3; ++i) at_3s[i] = test::allocation_count_of_thread(tid[i]);
  d.request_stop();
  d.join();

  const char* names[3] = {"servo", "THOC", "MPC"};
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(at_3s[i] - at_1s[i], 0u) << names[i] << " thread allocated between 1 s and 3 s";
  // The controller really ran in those 2 s: THOC and MPC were released and the robot stepped.
  const DaemonTiming t = d.timing();
  EXPECT_GT(t.thoc_compute.count, 1400u);
  EXPECT_GT(t.mpc_compute.count, 280u);
  const ServoSnapshot& s = d.last_snapshot();
  EXPECT_EQ(s.state, SupervisorState::kStand) << to_string(s.state);
  EXPECT_GT(s.est.base.p_WB.z(), 0.65);
  std::filesystem::remove_all(logs);
}

}  // namespace
}  // namespace strider::daemon
