// The supervisor's state machine (docs/daemon.md): start-up, operator modes, each fault
// taking a controlled state to damping in the same tick, deadman, estop latching.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "daemon/supervisor/supervisor.h"
#include "tests/support/alloc_counter.h"

namespace strider::daemon {
namespace {

using controller::Mode;

class SupervisorTest : public ::testing::Test {
 protected:
  SupervisorTest() : sup(SupervisorSettings{0.05, 0.5, 5.0, 0.75}, faults) {}

  const SupervisorOutput& tick(const HealthReport& h, const OperatorCommand* c = nullptr) {
    const SupervisorOutput& o = sup.update(t, h, c);
    t += 0.001;
    return o;
  }
  HealthReport ok() const {
    HealthReport h;
    h.nodes_booted = true;
    h.feedback_complete = true;
    return h;
  }
  OperatorCommand cmd(Mode m, double vx = 0.0) const {
    OperatorCommand c;
    c.mode = m;
    c.vx_mps = vx;
    return c;
  }
  // Through start-up to stand.
  void to_stand() {
    HealthReport h;
    tick(h);  // init -> wait_nodes
    ASSERT_EQ(sup.state(), SupervisorState::kWaitNodes);
    h.nodes_booted = true;
    EXPECT_TRUE(tick(h).send_nmt_start);
    ASSERT_TRUE(tick(ok()).reset_controller);
    ASSERT_EQ(sup.state(), SupervisorState::kStandUp);
    for (int i = 0; i < 60; ++i) tick(ok());
    ASSERT_EQ(sup.state(), SupervisorState::kStand);
  }
  // Fault events (state changes left out).
  std::vector<FaultEvent> events() {
    std::vector<FaultEvent> v;
    FaultEvent e;
    while (faults.pop(e))
      if (e.code != FaultCode::kStateChange) v.push_back(e);
    return v;
  }

  FaultRing faults;
  Supervisor sup;
  double t = 0.0;
};

TEST_F(SupervisorTest, StartsUpStandsAndWalksOnCommand) {
  to_stand();
  OperatorCommand w = cmd(Mode::kWalk, 1.0);
  const SupervisorOutput& o = tick(ok(), &w);
  EXPECT_EQ(o.state, SupervisorState::kWalk);
  EXPECT_EQ(o.cmd.mode, Mode::kWalk);
  EXPECT_DOUBLE_EQ(o.cmd.vx_mps, 1.0);
  EXPECT_TRUE(o.controller_active);
  OperatorCommand s = cmd(Mode::kStand);
  EXPECT_EQ(tick(ok(), &s).state, SupervisorState::kStand);
  EXPECT_DOUBLE_EQ(sup.output().cmd.vx_mps, 0.0);
  // Standing is stepping in place (passive ankles: docs/controller.md).
  EXPECT_EQ(sup.output().cmd.mode, Mode::kWalk);
}

TEST_F(SupervisorTest, WalkRequestedDuringStandUpStartsWalkingRightAfterIt) {
  HealthReport h;
  tick(h);
  h.nodes_booted = true;
  tick(h);
  OperatorCommand w = cmd(Mode::kWalk, 0.5);
  tick(ok(), &w);  // reset tick: stand_up
  ASSERT_EQ(sup.state(), SupervisorState::kStandUp);
  int walk_tick = -1;
  for (int i = 1; i < 100 && walk_tick < 0; ++i) {
    OperatorCommand again = cmd(Mode::kWalk, 0.5);
    if (tick(ok(), &again).state == SupervisorState::kWalk) walk_tick = i;
  }
  // stand_up_s = 0.05 s: walking from the 50th tick after the reset, as CascadeController does.
  EXPECT_EQ(walk_tick, 50);
}

// Each fault condition takes walk to damp in the very tick it is reported, and raises one event.
TEST_F(SupervisorTest, EveryFaultDampsInTheSameTick) {
  struct Case {
    const char* name;
    void (*set)(HealthReport&);
    FaultCode code;
  };
  const Case cases[] = {
      {"silent node", [](HealthReport& h) { h.silent_node = 3; }, FaultCode::kNodeSilent},
      {"heartbeat", [](HealthReport& h) { h.heartbeat_lost_node = 1; }, FaultCode::kNodeHeartbeatLost},
      {"imu", [](HealthReport& h) { h.imu_stale = true; }, FaultCode::kImuStale},
      {"estimator", [](HealthReport& h) { h.estimator_implausible = true; }, FaultCode::kEstimatorImplausible},
      {"joint", [](HealthReport& h) { h.joint_past_limit = 5; }, FaultCode::kJointLimit},
      {"mpc", [](HealthReport& h) { h.mpc_failed = true; }, FaultCode::kMpcFailed},
      {"thoc", [](HealthReport& h) { h.thoc_failed = true; }, FaultCode::kThocFailed},
      {"bus off", [](HealthReport& h) { h.bus_off = 0; }, FaultCode::kBusOff},
      {"stuck pressure", [](HealthReport& h) { h.stuck_sensor_joint = 2; }, FaultCode::kSensorStuck},
      {"pressure range", [](HealthReport& h) { h.pressure_joint = 6, h.pressure_Pa = 30e6; }, FaultCode::kPressureImplausible},
      {"command NaN", [](HealthReport& h) { h.command_not_finite = true; }, FaultCode::kCommandNotFinite},
      {"node reboot", [](HealthReport& h) { h.rebooted_node = 7; }, FaultCode::kNodeRebooted},
      {"node EMCY", [](HealthReport& h) { h.emcy_node = 2, h.emcy_error_code = 0x7300, h.emcy_fault_code = 3; },
       FaultCode::kNodeEmcy},
  };
  for (const Case& c : cases) {
    FaultRing ring;
    Supervisor s(SupervisorSettings{0.05, 0.5, 5.0, 0.75}, ring);
    HealthReport h;
    double tt = 0.0;
    s.update(tt, h, nullptr);
    h.nodes_booted = h.feedback_complete = true;
    s.update(tt += 0.001, h, nullptr);
    for (int i = 0; i < 60; ++i) s.update(tt += 0.001, h, nullptr);
    OperatorCommand w;
    w.mode = Mode::kWalk;
    s.update(tt += 0.001, h, &w);
    ASSERT_EQ(s.state(), SupervisorState::kWalk) << c.name;
    for (FaultEvent x; ring.pop(x);) {
    }
    HealthReport bad = h;
    c.set(bad);
    const SupervisorOutput& o = s.update(tt += 0.001, bad, nullptr);
    const double t_bad = tt;
    EXPECT_EQ(o.state, SupervisorState::kDamp) << c.name;
    EXPECT_TRUE(o.damping) << c.name;
    EXPECT_FALSE(o.controller_active) << c.name;
    const auto next_fault = [&](FaultEvent& e) {
      while (ring.pop(e))
        if (e.code != FaultCode::kStateChange) return true;
      return false;
    };
    FaultEvent e;
    ASSERT_TRUE(next_fault(e)) << c.name;
    EXPECT_EQ(e.code, c.code) << c.name;
    EXPECT_TRUE(e.active) << c.name;
    EXPECT_NE(e.text[0], '\0') << c.name << ": no cause";
    // Cleared on the falling edge, and the robot stays damped until the operator asks.
    s.update(tt += 0.001, h, nullptr);
    ASSERT_TRUE(next_fault(e)) << c.name;
    EXPECT_FALSE(e.active) << c.name;
    EXPECT_EQ(s.state(), SupervisorState::kDamp) << c.name;
    // A stand in the tick after the clear is refused (stand_clear_s 0.2 s), naming the fault;
    // stand_clear_s after the fault's last active tick it is taken.
    OperatorCommand st;
    st.mode = Mode::kStand;
    EXPECT_FALSE(s.update(tt += 0.001, h, &st).reset_controller) << c.name;
    EXPECT_EQ(s.state(), SupervisorState::kDamp) << c.name;
    ASSERT_TRUE(next_fault(e)) << c.name;
    EXPECT_EQ(e.code, FaultCode::kStandRefused) << c.name;
    EXPECT_NE(std::string(e.text).find(std::string(to_string(c.code)) + " was active 0.002 s ago"), std::string::npos)
        << c.name << ": " << e.text;
    while (tt < t_bad + 0.2 - 0.0015) EXPECT_FALSE(s.update(tt += 0.001, h, &st).reset_controller) << c.name << " at " << tt;
    EXPECT_TRUE(s.update(tt += 0.001, h, &st).reset_controller) << c.name;
    EXPECT_EQ(s.state(), SupervisorState::kStandUp) << c.name;
    EXPECT_FALSE(next_fault(e)) << c.name << ": more than one refusal reported for one stand request: " << e.text;
  }
}

// A joint resting against its stop flickers across the limit margin (on 12 ticks, off 4):
// an operator's stand stream (100 Hz) never finds a gap to stand up in, and the refusal is
// reported once. When the flicker stops the stand is taken stand_clear_s after the last clear.
TEST_F(SupervisorTest, FlickeringFaultRefusesAStandStreamOnceAndStandsWhenClearLongEnough) {
  to_stand();
  HealthReport limit = ok();
  limit.joint_past_limit = 0;
  tick(limit);
  ASSERT_EQ(sup.state(), SupervisorState::kDamp);
  events();
  const OperatorCommand st = cmd(Mode::kStand);
  double t_last_fault = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const bool on = i % 16 < 12;
    if (on) t_last_fault = t;
    EXPECT_FALSE(tick(on ? limit : ok(), i % 10 == 0 ? &st : nullptr).reset_controller) << "stood up in a gap, tick " << i;
  }
  int refused = 0;
  for (const FaultEvent& e : events())
    if (e.code == FaultCode::kStandRefused) ++refused;
  EXPECT_EQ(refused, 1);
  int ticks = 0;
  while (!tick(ok(), &st).reset_controller && ticks < 1000) ++ticks;
  EXPECT_EQ(sup.state(), SupervisorState::kStandUp);
  EXPECT_NEAR(t - 0.001 - t_last_fault, 0.2, 1e-6);
}

// The base tilted past the roll / pitch limit (a robot lying on the ground): a stand is
// refused, reported once per request; upright again, it is taken.
TEST_F(SupervisorTest, StandRefusedWhileTheBaseIsNotUpright) {
  to_stand();
  OperatorCommand d = cmd(Mode::kDamp);
  tick(ok(), &d);
  ASSERT_EQ(sup.state(), SupervisorState::kDamp);
  for (int i = 0; i < 300; ++i) tick(ok());
  events();
  HealthReport lying = ok();
  lying.tilt_implausible = true;
  const OperatorCommand st = cmd(Mode::kStand);
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(tick(lying, &st).reset_controller);
  EXPECT_EQ(sup.state(), SupervisorState::kDamp);
  auto ev = events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].code, FaultCode::kStandRefused);
  EXPECT_NE(std::string(ev[0].text).find("not upright"), std::string::npos) << ev[0].text;
  // A walk command in between ends the request: the next stand is reported again.
  const OperatorCommand w = cmd(Mode::kWalk, 0.5);
  tick(lying, &w);
  tick(lying, &st);
  EXPECT_EQ(events().size(), 1u);
  EXPECT_TRUE(tick(ok(), &st).reset_controller);
  EXPECT_EQ(sup.state(), SupervisorState::kStandUp);
}

TEST_F(SupervisorTest, WalkCommandsDoNotLeaveDampOnlyStandDoes) {
  to_stand();
  OperatorCommand d = cmd(Mode::kDamp);
  tick(ok(), &d);
  ASSERT_EQ(sup.state(), SupervisorState::kDamp);
  OperatorCommand w = cmd(Mode::kWalk, 1.0);
  for (int i = 0; i < 10; ++i) tick(ok(), &w);
  EXPECT_EQ(sup.state(), SupervisorState::kDamp);
  OperatorCommand st = cmd(Mode::kStand);
  EXPECT_TRUE(tick(ok(), &st).reset_controller);
  EXPECT_EQ(sup.state(), SupervisorState::kStandUp);
}

TEST_F(SupervisorTest, DampWhileFaultActiveRefusesToStand) {
  to_stand();
  HealthReport bad = ok();
  bad.imu_stale = true;
  tick(bad);
  ASSERT_EQ(sup.state(), SupervisorState::kDamp);
  OperatorCommand st = cmd(Mode::kStand);
  EXPECT_FALSE(tick(bad, &st).reset_controller);
  EXPECT_EQ(sup.state(), SupervisorState::kDamp);
}

TEST_F(SupervisorTest, DeadmanStopsWalkingAfterHalfASecond) {
  to_stand();
  OperatorCommand w = cmd(Mode::kWalk, 1.0);
  tick(ok(), &w);
  ASSERT_EQ(sup.state(), SupervisorState::kWalk);
  events();
  int ticks = 1;
  while (sup.state() == SupervisorState::kWalk && ticks < 2000) {
    tick(ok());
    ++ticks;
  }
  EXPECT_EQ(sup.state(), SupervisorState::kStand);
  EXPECT_NEAR(ticks * 0.001, 0.5, 0.0015);
  const auto ev = events();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].code, FaultCode::kDeadman);
}

TEST_F(SupervisorTest, EstopFromWalkLatchesUntilDamp) {
  to_stand();
  OperatorCommand w = cmd(Mode::kWalk, 1.0);
  tick(ok(), &w);
  OperatorCommand e = cmd(Mode::kEstop);
  const SupervisorOutput& o = tick(ok(), &e);
  EXPECT_EQ(o.state, SupervisorState::kEstop);
  EXPECT_TRUE(o.damping);  // the valves damp in the estop tick itself
  EXPECT_FALSE(o.controller_active);
  OperatorCommand st = cmd(Mode::kStand);
  tick(ok(), &st);
  EXPECT_EQ(sup.state(), SupervisorState::kEstop);  // stand does not leave estop
  OperatorCommand d = cmd(Mode::kDamp);
  tick(ok(), &d);
  EXPECT_EQ(sup.state(), SupervisorState::kDamp);
}

// A full CAN TX queue is reported once per episode and does not damp by itself.
TEST_F(SupervisorTest, TxQueueFullIsReportedOnceAndDoesNotDamp) {
  to_stand();
  events();
  HealthReport h = ok();
  h.tx_queue_full = true;
  for (int i = 0; i < 50; ++i) tick(h);
  EXPECT_EQ(sup.state(), SupervisorState::kStand);
  tick(ok());
  const auto ev = events();
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].code, FaultCode::kTxQueueFull);
  EXPECT_TRUE(ev[0].active);
  EXPECT_FALSE(ev[1].active);
}

TEST_F(SupervisorTest, UpdateDoesNotAllocate) {
  to_stand();
  OperatorCommand w = cmd(Mode::kWalk, 1.0), st = cmd(Mode::kStand);
  test::AllocationGuard guard;
  for (int i = 0; i < 1000; ++i) {
    HealthReport h = ok();
    h.imu_stale = (i / 100) % 2 == 1;  // faults raised and cleared
    if ((i / 50) % 2 == 1) h.pressure_joint = 1, h.pressure_Pa = 25e6;  // formatted texts too
    if ((i / 70) % 2 == 1) h.silent_node = 2, h.silent_reason = "wrong_dlc";
    h.tilt_implausible = (i / 130) % 2 == 1;
    tick(h, i % 10 == 0 ? &w : i % 10 == 5 ? &st : nullptr);  // stands refused (texts formatted) and taken
  }
  EXPECT_EQ(guard.count(), 0u);
}

// A (re)started daemon never starts in walk: a walk command stream already running when the
// nodes come up reaches walk only through stand_up (the controller reset) and stand.
TEST_F(SupervisorTest, BootNeverEntersWalkBeforeStandUp) {
  OperatorCommand w = cmd(Mode::kWalk, 1.0);
  HealthReport h;
  std::vector<SupervisorState> seen;
  for (int i = 0; i < 200; ++i) {
    if (i > 0) h = ok();
    const SupervisorOutput& o = tick(h, &w);
    if (seen.empty() || seen.back() != o.state) seen.push_back(o.state);
  }
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen[0], SupervisorState::kWaitNodes);
  EXPECT_EQ(seen[1], SupervisorState::kStandUp);
}

// --start-damped (the systemd unit): nodes up -> damp; walk commands keep it damped; only an
// explicit stand stands up (with a controller reset), then walking works as usual.
TEST(SupervisorStartDamped, ComesUpDampedAndNeedsAnOperatorStand) {
  FaultRing faults;
  SupervisorSettings st{0.05, 0.5, 5.0, 0.75};
  st.start_damped = true;
  Supervisor sup(st, faults);
  double t = 0.0;
  HealthReport up;
  up.nodes_booted = up.feedback_complete = true;
  OperatorCommand walk, stand;
  walk.mode = Mode::kWalk;
  walk.vx_mps = 1.0;
  stand.mode = Mode::kStand;
  sup.update(t += 0.001, HealthReport{}, nullptr);
  ASSERT_EQ(sup.state(), SupervisorState::kWaitNodes);
  const SupervisorOutput& o = sup.update(t += 0.001, up, &walk);
  EXPECT_EQ(o.state, SupervisorState::kDamp);
  EXPECT_TRUE(o.damping);
  EXPECT_FALSE(o.controller_active);
  EXPECT_FALSE(o.reset_controller);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sup.update(t += 0.001, up, &walk).state, SupervisorState::kDamp);
  EXPECT_TRUE(sup.update(t += 0.001, up, &stand).reset_controller);
  EXPECT_EQ(sup.state(), SupervisorState::kStandUp);
  for (int i = 0; i < 60; ++i) sup.update(t += 0.001, up, nullptr);
  EXPECT_EQ(sup.state(), SupervisorState::kStand);
  EXPECT_EQ(sup.update(t += 0.001, up, &walk).state, SupervisorState::kWalk);
}

}  // namespace
}  // namespace strider::daemon
