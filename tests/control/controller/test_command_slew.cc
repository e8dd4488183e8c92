// CommandSlew against the ramp worked out by hand: a stepped command is reached at the bound's
// slope, a t, per heading-frame axis, then held exactly; a zero bound passes the command through.
#include "control/controller/command_slew.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace strider::controller {
namespace {

constexpr double kDt = 0.01;  // s, the MPC period

TEST(CommandSlew, StepIsReachedAtTheBoundsSlopeOnEachAxisThenHeldExactly) {
  CommandSlewSettings s;
  s.max_accel_H_mps2 = {2.0, 4.0};
  CommandSlew slew;
  const Eigen::Vector2d cmd(1.0, -0.6);
  for (int k = 1; k <= 60; ++k) {
    slew.update(s, cmd, kDt);
    const double t = k * kDt;
    EXPECT_NEAR(slew.v_H_mps().x(), std::min(2.0 * t, 1.0), 1e-12) << "k " << k;
    EXPECT_NEAR(slew.v_H_mps().y(), std::max(-4.0 * t, -0.6), 1e-12) << "k " << k;
  }
  EXPECT_EQ(slew.v_H_mps(), cmd);  // reached: the command itself, not a rounding of it
}

TEST(CommandSlew, ReversalTakesTwiceTheSpeedOverTheBound) {
  CommandSlewSettings s;
  s.max_accel_H_mps2 = {2.5, 2.5};
  CommandSlew slew;
  slew.reset({2.0, 0.0});
  int k = 0;
  while (slew.v_H_mps().x() != -2.0 && k < 1000) slew.update(s, {-2.0, 0.0}, kDt), ++k;
  EXPECT_GE(k, 160);  // 4 m/s at 2.5 m/s^2: 1.6 s (the last step may be a rounding's)
  EXPECT_LE(k, 161);
  EXPECT_EQ(slew.v_H_mps().y(), 0.0);
}

TEST(CommandSlew, ZeroBoundFollowsTheCommandAtOnce) {
  CommandSlewSettings s;  // 0, 0: off
  CommandSlew slew;
  slew.update(s, {2.5, -0.5}, kDt);
  EXPECT_EQ(slew.v_H_mps(), Eigen::Vector2d(2.5, -0.5));
  s.max_accel_H_mps2 = {0.0, 1.0};  // one axis limited
  slew.update(s, {0.0, 0.5}, kDt);
  EXPECT_EQ(slew.v_H_mps().x(), 0.0);
  EXPECT_NEAR(slew.v_H_mps().y(), -0.49, 1e-12);
}

TEST(CommandSlew, ResetTracksFromTheGivenVelocity) {
  CommandSlewSettings s;
  s.max_accel_H_mps2 = {1.0, 1.0};
  CommandSlew slew;
  slew.reset({0.7, 0.1});
  slew.update(s, {0.0, 0.1}, kDt);
  EXPECT_NEAR(slew.v_H_mps().x(), 0.69, 1e-12);
  EXPECT_EQ(slew.v_H_mps().y(), 0.1);
  slew.reset();
  EXPECT_EQ(slew.v_H_mps(), Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace strider::controller
