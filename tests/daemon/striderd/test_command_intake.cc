// Operator command validation (daemon/striderd/command_intake.h): in-range commands pass
// unchanged, everything else is rejected with a reason naming the field and the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "daemon/striderd/command_intake.h"

namespace strider::daemon {
namespace {

dds::OperatorCommandMsg good() {
  dds::OperatorCommandMsg m;
  m.seq = 7;
  std::snprintf(m.sender_id, sizeof m.sender_id, "remote-1");
  m.vx_mps = 1.2;
  m.vy_mps = -0.3;
  m.wz_radps = 0.4;
  m.mode = dds::CommandMode::kWalk;
  m.t_apply_s = 2.5;
  m.deadline_s = 0.3;
  return m;
}

TEST(CommandIntake, InRangeCommandPassesUnchanged) {
  OperatorCommand out;
  char why[160] = {};
  ASSERT_TRUE(validate_command(good(), CommandLimits{}, out, why, sizeof why)) << why;
  EXPECT_EQ(out.seq, 7u);
  EXPECT_EQ(out.vx_mps, 1.2);
  EXPECT_EQ(out.vy_mps, -0.3);
  EXPECT_EQ(out.wz_radps, 0.4);
  EXPECT_EQ(out.mode, controller::Mode::kWalk);
  EXPECT_EQ(out.t_apply_s, 2.5);
  EXPECT_EQ(out.deadline_s, 0.3);
  EXPECT_STREQ(out.sender, "remote-1");
  // The modes map one to one (same order in the IDL and the controller).
  for (auto [dm, cm] : {std::pair{dds::CommandMode::kStand, controller::Mode::kStand},
                        std::pair{dds::CommandMode::kDamp, controller::Mode::kDamp},
                        std::pair{dds::CommandMode::kEstop, controller::Mode::kEstop}}) {
    dds::OperatorCommandMsg m = good();
    m.mode = dm;
    ASSERT_TRUE(validate_command(m, CommandLimits{}, out, why, sizeof why));
    EXPECT_EQ(out.mode, cm);
  }
}

TEST(CommandIntake, OutOfRangeNanAndUnknownModeAreRejectedWithTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    void (*set)(dds::OperatorCommandMsg&, double, double);
    const char* field;
  };
  const Case cases[] = {
      {[](dds::OperatorCommandMsg& m, double, double) { m.vx_mps = 3.01; }, "vx_mps"},
      {[](dds::OperatorCommandMsg& m, double n, double) { m.vx_mps = n; }, "vx_mps"},
      {[](dds::OperatorCommandMsg& m, double, double) { m.vy_mps = -0.61; }, "vy_mps"},
      {[](dds::OperatorCommandMsg& m, double, double i) { m.wz_radps = i; }, "wz_radps"},
      {[](dds::OperatorCommandMsg& m, double, double) { m.deadline_s = -1.0; }, "deadline_s"},
      {[](dds::OperatorCommandMsg& m, double n, double) { m.t_apply_s = n; }, "t_apply_s"},
      {[](dds::OperatorCommandMsg& m, double, double) { m.mode = static_cast<dds::CommandMode>(9); }, "mode"},
  };
  for (const Case& c : cases) {
    dds::OperatorCommandMsg m = good();
    c.set(m, nan, inf);
    OperatorCommand out;
    out.seq = 99;
    char why[160] = {};
    EXPECT_FALSE(validate_command(m, CommandLimits{}, out, why, sizeof why)) << c.field;
    EXPECT_NE(std::string(why).find(c.field), std::string::npos) << why;
    EXPECT_NE(std::string(why).find("remote-1"), std::string::npos) << why;
    EXPECT_EQ(out.seq, 99u) << "a rejected command must not touch the output";
  }
}

TEST(CommandIntake, LimitsComeFromTheConfiguration) {
  CommandLimits tight;
  tight.max_vx_mps = 1.0;
  OperatorCommand out;
  char why[160] = {};
  EXPECT_FALSE(validate_command(good(), tight, out, why, sizeof why));
  EXPECT_NE(std::string(why).find("<= 1"), std::string::npos) << why;
}

}  // namespace
}  // namespace strider::daemon
