// Landing foot reference: bounded downward speed that slows near the target, horizontal motion
// brought to rest, no position error; invalid settings name the field.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "control/gait/landing_reference.h"

namespace strider::gait {
namespace {

TEST(LandingReference, DescendsAtTheBoundedSpeedFarFromTheTarget) {
  const LandingSettings s;  // 0.8 m/s, 40 1/s, 100 1/s
  const Eigen::Vector3d p(0.3, -0.1, 0.07), v(1.5, 0.2, 0.0);
  const SwingPoint r = landing_reference(s, p, v, 0.05);  // 40 * 0.05 = 2 m/s > 0.8
  EXPECT_EQ(r.p_W, p);
  EXPECT_DOUBLE_EQ(r.v_W.z(), -0.8);
  EXPECT_DOUBLE_EQ(r.v_W.x(), 0.0);
  EXPECT_DOUBLE_EQ(r.v_W.y(), 0.0);
  // a = k_v (v_des - v): decelerates the horizontal motion, accelerates the descent.
  EXPECT_DOUBLE_EQ(r.a_W.x(), -150.0);
  EXPECT_DOUBLE_EQ(r.a_W.y(), -20.0);
  EXPECT_DOUBLE_EQ(r.a_W.z(), -80.0);
}

TEST(LandingReference, SlowsInProportionToTheGapAndStopsAtTheTarget) {
  LandingSettings s;
  s.velocity_gain_per_s = 0.0;
  const Eigen::Vector3d p(0.0, 0.0, 0.06), v(0.0, 0.0, -0.5);
  EXPECT_DOUBLE_EQ(landing_reference(s, p, v, 0.01).v_W.z(), -0.4);  // 40 * 0.01
  EXPECT_DOUBLE_EQ(landing_reference(s, p, v, 0.0).v_W.z(), 0.0);
  EXPECT_DOUBLE_EQ(landing_reference(s, p, v, -0.005).v_W.z(), 0.0);  // below the target: no push down
  EXPECT_EQ(landing_reference(s, p, v, 0.01).a_W, Eigen::Vector3d::Zero());
}

TEST(LandingReference, InvalidSettingsNameTheField) {
  const auto message = [](const LandingSettings& s) {
    try {
      validate(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  LandingSettings s;
  EXPECT_EQ(message(s), "");
  s.max_speed_mps = 0.0;
  EXPECT_NE(message(s).find("max_speed_mps"), std::string::npos);
  s = LandingSettings{};
  s.approach_gain_per_s = -1.0;
  EXPECT_NE(message(s).find("approach_gain_per_s"), std::string::npos);
  s = LandingSettings{};
  s.velocity_gain_per_s = -1.0;
  EXPECT_NE(message(s).find("velocity_gain_per_s"), std::string::npos);
}

}  // namespace
}  // namespace strider::gait
