// The watchdog's liveness rule (daemon/striderd/realtime_liveness.h) on heartbeat sequences:
// a servo without a new cycle is stalled; THOC / MPC are stalled only when a release that was
// already posted at the previous sample is still not done and they finished nothing since.
#include <gtest/gtest.h>

#include "daemon/striderd/realtime_liveness.h"

namespace strider::daemon {
namespace {

RealtimeHeartbeat beat(std::uint64_t servo, std::uint64_t thoc, std::int64_t thoc_rel, std::int64_t thoc_done,
                       std::uint64_t mpc = 0, std::int64_t mpc_rel = -1, std::int64_t mpc_done = -1) {
  RealtimeHeartbeat h;
  h.servo_cycles = servo;
  h.thoc_cycles = thoc;
  h.thoc_released = thoc_rel;
  h.thoc_done = thoc_done;
  h.mpc_cycles = mpc;
  h.mpc_released = mpc_rel;
  h.mpc_done = mpc_done;
  return h;
}

TEST(RealtimeLiveness, FirstSampleOnlyRecords) {
  RealtimeLiveness l;
  EXPECT_EQ(l.update(beat(0, 0, -1, -1)), "");
}

TEST(RealtimeLiveness, ServoMustAdvanceEveryInterval) {
  RealtimeLiveness l;
  l.update(beat(100, 0, -1, -1));
  EXPECT_EQ(l.update(beat(200, 0, -1, -1)), "");
  const std::string why = l.update(beat(200, 0, -1, -1));
  EXPECT_NE(why.find("servo"), std::string::npos) << why;
  EXPECT_EQ(l.update(beat(201, 0, -1, -1)), "");  // alive again
}

TEST(RealtimeLiveness, IdleReleasedThreadsAreAlive) {
  // Damping: THOC and MPC not released, their counters stand still, nothing pending.
  RealtimeLiveness l;
  l.update(beat(10, 50, 98, 98, 10, 90, 90));
  EXPECT_EQ(l.update(beat(20, 50, 98, 98, 10, 90, 90)), "");
}

TEST(RealtimeLiveness, AReleaseJustPostedIsNotAStall) {
  // Idle at the previous sample; a release posted just before this one is not done yet.
  RealtimeLiveness l;
  l.update(beat(10, 50, 98, 98));
  EXPECT_EQ(l.update(beat(20, 50, 120, 98)), "");
  // Still not done one interval later, nothing finished: stalled.
  const std::string why = l.update(beat(30, 50, 120, 98));
  EXPECT_NE(why.find("thoc: release of tick 120 not done"), std::string::npos) << why;
}

TEST(RealtimeLiveness, MpcStallIsNamedWhileServoAndThocRun) {
  RealtimeLiveness l;
  l.update(beat(100, 50, 100, 100, 10, 100, 90));
  const std::string why = l.update(beat(200, 100, 200, 200, 10, 200, 90));
  EXPECT_NE(why.find("mpc"), std::string::npos) << why;
  EXPECT_EQ(why.find("servo"), std::string::npos) << why;
  EXPECT_EQ(why.find("thoc"), std::string::npos) << why;
  // It finished a cycle (even if late): alive.
  EXPECT_EQ(l.update(beat(300, 150, 300, 300, 11, 300, 200)), "");
}

}  // namespace
}  // namespace strider::daemon
