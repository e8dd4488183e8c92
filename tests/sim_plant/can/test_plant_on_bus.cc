// strider-plant as a separate process on virtual CAN buses, driven as the controller
// would: wait for boot-up, NMT start, SYNC every period, leg commands with CiA 408
// control words, controller heartbeat. Checks joints and pressures respond the right way,
// the IMU reports gravity at rest, the heartbeat watchdog, and a silenced node.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "drivers/can/open_can_bus.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/cia408.h"
#include "drivers/protocol/codecs.h"
#include "tests/support/plant_process.h"
#include "tests/support/test_paths.h"

namespace strider {
namespace {

using protocol::CodecError;

class PlantOnBus : public ::testing::Test {
 protected:
  void start(const std::vector<std::string>& extra = {}) {
    map_ = protocol::load_can_map(test::source_path("config/can/can_map.yaml"));
    base_ = "virtual:plant_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (int b = 0; b < static_cast<int>(map_.buses.size()); ++b) buses_.push_back(can::open_can_bus(protocol::bus_uri(base_, map_, b)));
    plant_ = test::PlantProcess(base_, extra);
  }

  int node_index(const std::string& name) const { return map_.find_node(name); }
  uint8_t node_id(const std::string& name) const { return map_.nodes[node_index(name)].node_id; }

  // Drain bus b for up to timeout_ns, recording heartbeats, EMCYs and feedback.
  void drain(int b, int64_t timeout_ns) {
    can::CanFrame f;
    while (buses_[b]->receive(f, timeout_ns) == can::CanStatus::kOk) {
      timeout_ns = 0;
      const uint32_t id = f.id();
      const uint8_t node = id & 0x7F;
      if ((id & 0x780) == 0x700) heartbeats_[node]++;
      if ((id & 0x780) == 0x080 && node != 0) emcy_[node]++;
      for (int j = 0; j < static_cast<int>(map_.nodes.size()); ++j) {
        if (map_.nodes[j].node_id != node || id != 0x180u + node) continue;
        if (map_.nodes[j].kind == protocol::NodeKind::kValve) {
          protocol::ValveFeedback m;
          if (protocol::decode(f, node, m) == CodecError::kOk) valve_[node] = m;
        } else if (map_.nodes[j].kind == protocol::NodeKind::kImu) {
          protocol::ImuFeedback m;
          if (protocol::decode(f, node, m) == CodecError::kOk) imu_ = m, imu_frames_++;
        }
      }
    }
  }

  // Drains every bus until each valve node (but those in silent_) and the IMU sent the feedback of
  // SYNC `counter` (the plant answers every SYNC), for at most 2 s: the values read are this
  // cycle's. Reading whatever had arrived (bit-time emulation spreads a cycle's frames out) gave
  // values a few cycles old on a loaded host, and a knee reading from another phase of the
  // robot's bounce failed the 0.01 rad check (a CI run).
  void collect(uint8_t counter) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    for (;;) {
      for (int b = 0; b < static_cast<int>(buses_.size()); ++b) drain(b, 1'000'000);
      bool fresh = imu_frames_ > 0 && imu_.counter == counter;
      for (const auto& n : map_.nodes)
        if (n.kind == protocol::NodeKind::kValve && !silent_.count(n.node_id))
          fresh = fresh && valve_.count(n.node_id) && valve_[n.node_id].counter == counter;
      if (fresh || std::chrono::steady_clock::now() > deadline) return;
    }
  }

  // One controller period: optional heartbeat, SYNC on every bus, collect feedback, leg commands.
  void cycle(bool heartbeat, const std::map<std::string, double>& spool) {
    can::CanFrame f;
    counter_ = counter_ >= protocol::kCounterMax ? protocol::kCounterMin : counter_ + 1;
    for (int b = 0; b < static_cast<int>(buses_.size()); ++b) {
      if (heartbeat && counter_ % 10 == 0) {
        ASSERT_EQ(protocol::encode(protocol::HeartbeatMsg{protocol::NmtState::kOperational}, map_.controller_node_id, f), CodecError::kOk);
        buses_[b]->send(f);
      }
      ASSERT_EQ(protocol::encode(protocol::SyncMsg{counter_}, f), CodecError::kOk);
      buses_[b]->send(f);
    }
    collect(counter_);
    for (const auto& leg : map_.legs) {
      protocol::LegCommand cmd;
      cmd.counter = counter_;
      for (int s = 0; s < protocol::kValvesPerLeg; ++s) {
        const auto& name = map_.nodes[leg.valve_nodes[s]].name;
        cmd.valve[s].control_word = protocol::cia408::kCtlActive;
        cmd.valve[s].spool_setpoint = spool.count(name) ? spool.at(name) : 0.0;
      }
      cmd.foot.control_word = protocol::cia408::kCtlActive;
      ASSERT_EQ(protocol::encode(cmd, leg.group_id, f), CodecError::kOk);
      buses_[leg.bus]->send(f);
    }
  }

  // Waits for every node's boot-up heartbeat (the plant configures MuJoCo first), then NMT start.
  void boot_and_start() {
    for (int k = 0; k < 300 && static_cast<int>(heartbeats_.size()) < expected_nodes_; ++k)
      for (int b = 0; b < static_cast<int>(buses_.size()); ++b) drain(b, 10'000'000);
    ASSERT_EQ(static_cast<int>(heartbeats_.size()), expected_nodes_) << "boot-up heartbeats";
    can::CanFrame f;
    ASSERT_EQ(protocol::encode(protocol::NmtMsg{protocol::NmtCommandCode::kStart, 0}, f), CodecError::kOk);
    for (auto& b : buses_) b->send(f);
  }

  protocol::CanMap map_;
  std::string base_;
  std::vector<std::unique_ptr<can::CanBus>> buses_;
  test::PlantProcess plant_;
  uint8_t counter_ = 0;
  int expected_nodes_ = 11;
  std::set<uint8_t> silent_;  // nodes started silenced: collect() does not wait for them
  std::map<uint8_t, int> heartbeats_, emcy_;
  std::map<uint8_t, protocol::ValveFeedback> valve_;
  protocol::ImuFeedback imu_;
  int imu_frames_ = 0;
};

TEST_F(PlantOnBus, JointsPressuresAndImuRespondLikeTheRobot) {
  start();
  boot_and_start();
  // After reset the robot bounces on its locked legs (~40 Hz, +-1 m/s^2 in the IMU's f_z,
  // settled within ~100 ms); on a loaded machine the last frame drained can be a few cycles old,
  // so the check waits 150 cycles and averages the IMU over the next 50.
  for (int k = 0; k < 150; ++k) cycle(true, {});
  double a_z_sum = 0.0;
  for (int k = 0; k < 50; ++k) {
    cycle(true, {});
    a_z_sum += imu_.a_I_mps2[2];
  }
  ASSERT_TRUE(valve_.count(node_id("l_knee")));
  ASSERT_GT(imu_frames_, 100);
  // At rest the IMU reports gravity along +z of the base (bias 0.02, noise 0.03 m/s^2).
  EXPECT_NEAR(a_z_sum / 50.0, 9.81, 0.3);
  EXPECT_LT(std::abs(imu_.w_WI_I_radps[0]), 0.05);
  const auto l0 = valve_[node_id("l_knee")], r0 = valve_[node_id("r_knee")];
  EXPECT_EQ(protocol::cia408::state_of(l0.status_word), protocol::cia408::DeviceState::kDeviceModeActive);
  // Open the left knee valve (+: extend the cylinder -> positive torque -> knee flexes) and
  // the right one the other way for 60 ms.
  for (int k = 0; k < 60; ++k) cycle(true, {{"l_knee", 0.1}, {"r_knee", -0.1}});
  const auto l1 = valve_[node_id("l_knee")], r1 = valve_[node_id("r_knee")];
  EXPECT_NEAR(l1.spool_actual, 0.1, 0.01);  // measured spool reached the set-point
  EXPECT_NEAR(r1.spool_actual, -0.1, 0.01);
  EXPECT_GT(l1.pos_rad, l0.pos_rad + 0.01);
  EXPECT_LT(r1.pos_rad, r0.pos_rad - 0.01);
  EXPECT_GT(l1.p_A_Pa - l1.p_B_Pa, l0.p_A_Pa - l0.p_B_Pa);  // A side pressurised
  EXPECT_LT(r1.p_A_Pa - r1.p_B_Pa, r0.p_A_Pa - r0.p_B_Pa);
}

TEST_F(PlantOnBus, ValvesGoFailSafeWhenControllerHeartbeatStops) {
  start();
  boot_and_start();
  for (int k = 0; k < 20; ++k) cycle(true, {});
  const uint8_t knee = node_id("l_knee");
  EXPECT_EQ(valve_[knee].status_word & protocol::cia408::kStsHeartbeatLost, 0);
  // No heartbeat for 150 ms of plant time (timeout 100 ms).
  for (int k = 0; k < 150; ++k) cycle(false, {{"l_knee", 0.3}});
  EXPECT_NE(valve_[knee].status_word & protocol::cia408::kStsHeartbeatLost, 0);
  // Fail-safe spool despite the 0.3 set-point: the 200 Hz spool has centred within
  // ~50 ms of the time-out (e^-6 of its travel), so < 0.01.
  EXPECT_NEAR(valve_[knee].spool_actual, 0.0, 0.01);
  EXPECT_GE(emcy_[knee], 1);
}

TEST_F(PlantOnBus, SilencedNodeSendsNoHeartbeat) {
  start({"--silence", "l_knee"});
  expected_nodes_ = 10;
  silent_ = {node_id("l_knee")};
  boot_and_start();
  heartbeats_.clear();
  for (int k = 0; k < 300; ++k) cycle(true, {});  // 0.3 s: 3 heartbeat periods
  EXPECT_EQ(heartbeats_.count(node_id("l_knee")), 0u);
  EXPECT_GE(heartbeats_[node_id("l_hip_pitch")], 2);
  EXPECT_EQ(valve_.count(node_id("l_knee")), 0u);
}

}  // namespace
}  // namespace strider
