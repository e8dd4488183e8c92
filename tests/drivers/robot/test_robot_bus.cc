// RobotBus, the daemon's CANopen master, against strider-plant as a separate process on
// virtual buses (the plant's device emulation is the independent counterpart): NMT boot-up
// and start, SYNC cycles with every node's feedback decoded, heartbeats consumed, a
// silenced node and a garbage-sending node detected, leg commands reaching the valves.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/open_can_bus.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/cia408.h"
#include "drivers/robot/robot_bus.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/plant_process.h"
#include "tests/support/test_paths.h"

namespace strider::drivers {
namespace {

std::int64_t now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

class RobotBusOnPlant : public ::testing::Test {
 protected:
  void start(const std::vector<std::string>& extra = {}) {
    map_ = protocol::load_can_map(test::source_path("config/can/can_map.yaml"));
    const std::string base = "virtual:robot_bus_test_" + std::to_string(getpid()) + "_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + "?bitrate=0";
    std::vector<can::CanBus*> raw;
    for (int b = 0; b < static_cast<int>(map_.buses.size()); ++b) {
      owned_.push_back(can::open_can_bus(protocol::bus_uri(base, map_, b)));
      raw.push_back(owned_.back().get());
    }
    bus_ = std::make_unique<RobotBus>(map_, raw, RobotBusSettings{});
    plant_ = test::PlantProcess(base, extra);
  }
  // Every node but `except` booted.
  bool booted(int except) const {
    for (int i = 0; i < static_cast<int>(map_.nodes.size()); ++i)
      if (i != except && !bus_->nodes()[i].booted) return false;
    return true;
  }
  // Reset the nodes until all (but `except`) booted (the plant may still be loading MuJoCo),
  // then start them.
  void boot(int except = -1) {
    const std::int64_t end = now_ns() + 30'000'000'000;
    while (!booted(except) && now_ns() < end) {
      bus_->reset_nodes(0.0);
      const std::int64_t retry = now_ns() + 500'000'000;
      while (!booted(except) && now_ns() < retry) {
        bus_->drain(0.0);
        usleep(1000);
      }
    }
    ASSERT_TRUE(booted(except));
    EXPECT_EQ(bus_->all_nodes_booted(), except < 0);
    bus_->start_nodes();
  }
  bool cycle(std::int64_t k, const std::vector<bool>& expect, std::int64_t timeout_ns = 500'000'000) {
    bus_->start_cycle(k, static_cast<double>(k) * 1e-3);
    const bool ok = bus_->collect(now_ns() + timeout_ns, expect);
    bus_->send_commands(cmd_, protocol::cia408::kCtlActive, protocol::cia408::kCtlActive);
    return ok;
  }

  protocol::CanMap map_;
  std::vector<std::unique_ptr<can::CanBus>> owned_;
  std::unique_ptr<RobotBus> bus_;
  controller::ActuatorCommand cmd_;
  test::PlantProcess plant_;
};

TEST_F(RobotBusOnPlant, BootsStartsAndDecodesEveryNodeEveryCycle) {
  start();
  boot();
  const std::vector<bool> all(map_.nodes.size(), true);
  int complete = 0;
  for (std::int64_t k = 0; k < 200; ++k) complete += cycle(k, all) ? 1 : 0;
  // Every cycle complete: the plant answers every SYNC of an operational node in lockstep.
  EXPECT_EQ(complete, 200);
  EXPECT_EQ(bus_->counters().incomplete_cycles, 0u);
  for (int e = 1; e < protocol::kCodecErrorCount; ++e)
    EXPECT_EQ(bus_->counters().rejected.n[e], 0u) << protocol::to_string(static_cast<protocol::CodecError>(e));
  EXPECT_EQ(bus_->counters().unknown_frames, 0u);
  // Heartbeats every 20 ms: all nodes operational after 200 ms.
  EXPECT_TRUE(bus_->all_nodes_in(protocol::NmtState::kOperational));
  const controller::SensorFrame& s = bus_->frame();
  // Standing still: the IMU reads gravity up (+9.81 along base z within 0.3 m/s^2 of bias,
  // noise and the 5e-3 quantum), the base nearly level.
  EXPECT_NEAR(s.imu.f_B_mps2.z(), 9.81, 0.3);
  EXPECT_LT(std::abs(s.imu.quat_WB.x()) + std::abs(s.imu.quat_WB.y()), 0.05);
  // Knees bent (standing pose), chamber pressures between return and supply (0..21 MPa).
  EXPECT_GT(std::abs(s.q_rad[3]), 0.2);
  for (int j = 0; j < 8; ++j) {
    EXPECT_GT(s.p_A_Pa[j], -1e5);
    EXPECT_LT(s.p_A_Pa[j], 22e6);
  }
  for (const NodeHealth& n : bus_->nodes()) {
    EXPECT_EQ(n.missed_cycles, 0);
    EXPECT_EQ(n.feedback_frames, 200u);
  }
}

TEST_F(RobotBusOnPlant, SilencedNodeMissesEveryCycleOthersDoNot) {
  start({"--silence", "l_knee"});
  const int knee = map_.find_node("l_knee");
  boot(knee);
  std::vector<bool> expect(map_.nodes.size(), true);
  expect[knee] = false;  // not waited for (as the daemon does once a node missed a cycle)
  for (std::int64_t k = 0; k < 50; ++k) EXPECT_TRUE(cycle(k, expect));
  EXPECT_EQ(bus_->nodes()[knee].missed_cycles, 50);
  EXPECT_FALSE(bus_->nodes()[knee].heard);
  for (int i = 0; i < static_cast<int>(map_.nodes.size()); ++i)
    if (i != knee) {
      EXPECT_EQ(bus_->nodes()[i].missed_cycles, 0) << map_.nodes[i].name;
    }
}

TEST_F(RobotBusOnPlant, GarbageFramesAreRejectedAndCounted) {
  start({"--garbage", "imu"});
  // A garbage node's boot-up heartbeat is garbage too: it never counts as booted.
  const int imu = map_.find_node("imu");
  boot(imu);
  std::vector<bool> expect(map_.nodes.size(), true);
  expect[imu] = false;
  for (std::int64_t k = 0; k < 30; ++k) cycle(k, expect);
  usleep(20000);
  bus_->drain(0.03);
  EXPECT_GT(bus_->nodes()[imu].rejected_frames, 0u);
  EXPECT_GT(bus_->counters().rejected.errors(), 0u);
  EXPECT_EQ(bus_->nodes()[imu].feedback_frames, 0u);
}

TEST_F(RobotBusOnPlant, LegCommandOpensTheKneeValveAndCycleDoesNotAllocate) {
  start();
  boot();
  const std::vector<bool> all(map_.nodes.size(), true);
  for (std::int64_t k = 0; k < 20; ++k) cycle(k, all);
  const double q0 = bus_->frame().q_rad[3];
  cmd_.spool[3] = 0.1;  // l_knee valve opened: the knee moves (test_plant_on_bus checks the direction)
  test::AllocationGuard guard;
  for (std::int64_t k = 20; k < 120; ++k) cycle(k, all);
  const std::size_t allocations = guard.count();
  EXPECT_GT(std::abs(bus_->frame().q_rad[3] - q0), 0.01);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace strider::drivers
