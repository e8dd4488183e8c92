// DeviceEmulator's lockstep cycle on the userspace virtual bus, in process: the controller's
// frames of one cycle delivered out of order, as the kernel's vcan loopback does under load
// (a leg command sent before the next SYNC arriving after it: per-CPU receive backlogs,
// docs/vcan.md). The emulator must step on the command that answers the previous SYNC, keep
// what came after it for after the step, and bound its wait for a command that never comes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "drivers/can/open_can_bus.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/cia408.h"
#include "drivers/protocol/codecs.h"
#include "sim_plant/can/device_emulator.h"
#include "tests/support/test_paths.h"

namespace strider::plant {
namespace {

using protocol::CodecError;
constexpr int kLeftKnee = 3;   // robot::kHydraulicJointNames
constexpr int kRightKnee = 7;
constexpr double kSpoolLsb = 1.0 / 32767;  // the leg command's spool field step (i16)

class EmulatorLockstep : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = protocol::load_can_map(test::source_path("config/can/can_map.yaml"));
    const std::string base = "virtual:emu_test_" + std::to_string(getpid()) + "_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::vector<can::CanBus*> plant_side;
    for (int b = 0; b < static_cast<int>(map_.buses.size()); ++b) {
      plant_.push_back(can::open_can_bus(protocol::bus_uri(base, map_, b)));
      controller_.push_back(can::open_can_bus(protocol::bus_uri(base, map_, b)));
      plant_side.push_back(plant_.back().get());
    }
    emu_ = std::make_unique<DeviceEmulator>(map_, plant_side);
    emu_->set_cycle_hold(true);
    emu_->start(0.0);
    can::CanFrame f;
    ASSERT_EQ(protocol::encode(protocol::NmtMsg{protocol::NmtCommandCode::kStart, 0}, f), CodecError::kOk);
    for (auto& b : controller_) ASSERT_EQ(b->send(f), can::CanStatus::kOk);
    heartbeat();
  }

  void heartbeat() {
    can::CanFrame f;
    ASSERT_EQ(protocol::encode(protocol::HeartbeatMsg{protocol::NmtState::kOperational}, map_.controller_node_id, f),
              CodecError::kOk);
    for (auto& b : controller_) ASSERT_EQ(b->send(f), can::CanStatus::kOk);
  }
  void sync(uint8_t counter) {
    for (int b = 0; b < static_cast<int>(controller_.size()); ++b) sync_on(b, counter);
  }
  void sync_on(int bus, uint8_t counter) {
    can::CanFrame f;
    ASSERT_EQ(protocol::encode(protocol::SyncMsg{counter}, f), CodecError::kOk);
    ASSERT_EQ(controller_[bus]->send(f), can::CanStatus::kOk);
  }
  // Both legs' commands answering SYNC `counter`, every valve at `spool`.
  void command(uint8_t counter, double spool) {
    for (const auto& leg : map_.legs) {
      protocol::LegCommand m;
      m.counter = counter;
      for (auto& v : m.valve) {
        v.control_word = protocol::cia408::kCtlActive;
        v.spool_setpoint = spool;
      }
      m.foot.control_word = protocol::cia408::kCtlActive;
      can::CanFrame f;
      ASSERT_EQ(protocol::encode(m, leg.group_id, f), CodecError::kOk);
      ASSERT_EQ(controller_[leg.bus]->send(f), can::CanStatus::kOk);
    }
  }
  // The emulator's lockstep wait until the cycle is ready (the hub delivers asynchronously).
  bool wait_ready() {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!emu_->cycle_ready() && std::chrono::steady_clock::now() < until) emu_->wait_any(t_s_, 10'000'000);
    return emu_->cycle_ready();
  }
  // Feedback TPDO1 counters the controller received within wait_ms (the IMU's: one per SYNC).
  std::vector<int> imu_feedback_counters(int wait_ms) {
    std::vector<int> out;
    const int imu = map_.find_node("imu");
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
    can::CanFrame f;
    while (std::chrono::steady_clock::now() < until) {
      if (controller_[map_.nodes[imu].bus]->receive(f, 1'000'000) != can::CanStatus::kOk) continue;
      protocol::ImuFeedback m;
      if (f.id() == 0x180u + map_.nodes[imu].node_id && protocol::decode(f, map_.nodes[imu].node_id, m) == CodecError::kOk)
        out.push_back(m.counter);
    }
    return out;
  }
  /// Wall seconds one await_commands(timeout_ns) took; its result in *current.
  double timed_await_s(int64_t timeout_ns, bool* current) {
    const auto t0 = std::chrono::steady_clock::now();
    *current = emu_->await_commands(t_s_, timeout_ns);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // Cycles 1 and 2 stepped (command 1 in time, spool 0.1), SYNC 3 seen on every bus, the
  // command answering SYNC 2 not sent.
  void ready_for_cycle_3_without_command_2() {
    sync(1);
    ASSERT_TRUE(wait_ready());
    step();
    command(1, 0.1);
    sync(2);
    ASSERT_TRUE(wait_ready());
    step();
    sync(3);
    ASSERT_TRUE(wait_ready());
  }
  void step() {
    emu_->consume_cycle();
    t_s_ += 0.001;
    emu_->poll(t_s_);
  }

  protocol::CanMap map_;
  std::vector<std::unique_ptr<can::CanBus>> plant_, controller_;
  std::unique_ptr<DeviceEmulator> emu_;
  double t_s_ = 0.0;
};

// In order: SYNC 1, command 1, SYNC 2: the step of cycle 2 runs on command 1 at once.
TEST_F(EmulatorLockstep, CommandBeforeTheNextSyncIsCurrent) {
  sync(1);
  ASSERT_TRUE(wait_ready());
  EXPECT_TRUE(emu_->commands_current()) << "nothing to answer before the first cycle";
  step();
  command(1, 0.1);
  sync(2);
  ASSERT_TRUE(wait_ready());
  EXPECT_TRUE(emu_->commands_current());
  EXPECT_NEAR(emu_->commands().spool[kLeftKnee], 0.1, kSpoolLsb);
  EXPECT_NEAR(emu_->commands().spool[kRightKnee], 0.1, kSpoolLsb);
}

// Out of order: the command answering SYNC 2 arrives after command 3 and SYNC 4. The step of
// cycle 3 waits for it and runs on it; command 3 and SYNC 4 are handled after that step only
// (no feedback for SYNC 4 from the unstepped state).
TEST_F(EmulatorLockstep, LateCommandIsWaitedForAndLaterFramesWaitForTheStep) {
  ready_for_cycle_3_without_command_2();
  if (HasFatalFailure()) return;
  EXPECT_FALSE(emu_->commands_current()) << "command 2 has not come";
  EXPECT_FALSE(emu_->controller_ahead()) << "no bus has a later SYNC: in lockstep, a late command";
  EXPECT_EQ(emu_->answered_counter(), 2);
  imu_feedback_counters(50);  // feedback 1..3 out of the way
  command(3, 0.3);
  sync(4);
  command(2, 0.2);
  EXPECT_TRUE(emu_->await_commands(t_s_, 2'000'000'000));
  EXPECT_TRUE(emu_->commands_current());
  EXPECT_NEAR(emu_->commands().spool[kLeftKnee], 0.2, kSpoolLsb) << "the step of cycle 3 runs on command 2";
  EXPECT_NEAR(emu_->commands().spool[kRightKnee], 0.2, kSpoolLsb);
  EXPECT_TRUE(imu_feedback_counters(50).empty()) << "SYNC 4 answered before the step";
  step();  // cycle 3 stepped: command 3 and SYNC 4, kept, are handled now
  EXPECT_TRUE(emu_->cycle_ready());
  EXPECT_TRUE(emu_->commands_current());
  EXPECT_NEAR(emu_->commands().spool[kLeftKnee], 0.3, kSpoolLsb);
  EXPECT_EQ(imu_feedback_counters(200), std::vector<int>{4});
}

// A controller that stopped waiting for the plant (its lockstep reply timeout, its fallback
// clock after a bus-off) puts later SYNCs on a bus before the plant steps: the cycle's command is
// then not late but not coming, and the plant must not wait for it (in the bus-off test it waited
// for hundreds, 2 s each, and the run took 12 minutes).
TEST_F(EmulatorLockstep, ControllerAheadIsSeenFromALaterSync) {
  sync(1);
  ASSERT_TRUE(wait_ready());
  step();
  sync_on(0, 2);
  sync_on(0, 3);  // bus 0 runs ahead: the controller did not wait for the replies to SYNC 2
  for (int b = 1; b < static_cast<int>(controller_.size()); ++b) sync_on(b, 2);
  // Every frame in the plant's sockets before it reads (it reads bus 0 to the end first).
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(wait_ready());
  EXPECT_FALSE(emu_->commands_current()) << "command 1 was never sent";
  EXPECT_TRUE(emu_->controller_ahead());
}

// The controller moves on while the plant waits (two more SYNCs on a bus): the wait ends then,
// not at its timeout.
TEST_F(EmulatorLockstep, WaitEndsWhenTheControllerMovesOn) {
  ready_for_cycle_3_without_command_2();
  if (HasFatalFailure()) return;
  sync(4);
  sync(5);
  bool current = true;
  EXPECT_LT(timed_await_s(5'000'000'000, &current), 2.0);
  EXPECT_FALSE(current);
}

// A command that never comes (the controller killed between SYNC and command): the wait ends
// at its timeout, the frames read meanwhile are kept for after the step.
TEST_F(EmulatorLockstep, MissingCommandWaitIsBounded) {
  ready_for_cycle_3_without_command_2();
  if (HasFatalFailure()) return;
  imu_feedback_counters(50);
  sync(4);
  bool current = true;
  const double waited_s = timed_await_s(100'000'000, &current);
  EXPECT_FALSE(current);
  EXPECT_GE(waited_s, 0.1);
  EXPECT_LT(waited_s, 2.0);
  EXPECT_NEAR(emu_->commands().spool[kLeftKnee], 0.1, kSpoolLsb) << "the last command received stays";
  EXPECT_TRUE(imu_feedback_counters(50).empty());
  step();
  EXPECT_EQ(imu_feedback_counters(200), std::vector<int>{4});
}

}  // namespace
}  // namespace strider::plant
