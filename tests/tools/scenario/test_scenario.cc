#include <gtest/gtest.h>

#include <string>

#include "tests/support/test_paths.h"
#include "tools/scenario/scenario.h"

namespace strider::scenario {
namespace {

const char* kGood = R"(
name: t
duration_s: 5
height_m: 0.75
controller: lmpc
command:
  - {t: 0.0, vx: 0.0}
  - {t: 2.0, vx: 1.0, shape: quintic}
  - {t: 3.0, vy: 0.5, shape: step}
  - {t: 4.0, wz: 0.2}
disturbances:
  - {t0: 1.0, t1: 1.5, force_N: [60, 0, 0]}
plant: {actuator: ideal, friction: 0.8}
)";

TEST(Scenario, ParsesEveryField) {
  const Scenario s = parse_scenario(kGood, "good.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.controller, ControllerKind::kLmpc);
  EXPECT_EQ(s.plant.actuator, ActuatorKind::kIdeal);
  EXPECT_DOUBLE_EQ(s.plant.friction, 0.8);
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_DOUBLE_EQ(s.disturbances[0].impulse_Ns(), 30.0);
  ASSERT_EQ(s.command.points().size(), 4u);
  // Unspecified components carry over from the previous point.
  EXPECT_DOUBLE_EQ(s.command.points()[2].value.vx_mps, 1.0);
  EXPECT_DOUBLE_EQ(s.command.points()[3].value.vy_mps, 0.5);
}

TEST(CommandProfile, ShapesMatchTheirDefinitions) {
  const Scenario s = parse_scenario(kGood, "good.yaml");
  const CommandProfile& c = s.command;
  // Quintic 0 -> 1 over [0, 2]: value at s = 0.5 is 0.5, at s = 0.25 is 10/64 - 15/256 + 6/1024.
  EXPECT_NEAR(c.at(1.0).vx_mps, 0.5, 1e-12);
  const double q = 0.25;
  EXPECT_NEAR(c.at(0.5).vx_mps, q * q * q * (10 - 15 * q + 6 * q * q), 1e-12);
  // Step over [2, 3]: holds 0 until t = 3.
  EXPECT_DOUBLE_EQ(c.at(2.99).vy_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.at(3.0).vy_mps, 0.5);
  // Linear over [3, 4] (default shape).
  EXPECT_NEAR(c.at(3.5).wz_radps, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(c.at(100.0).wz_radps, 0.2);
}

std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, "bad.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, BadInputNamesFileAndKey) {
  const std::string base = "name: x\nduration_s: 3\ncommand:\n  - {t: 0}\n";
  EXPECT_NE(error_of(base + "bogus: 1\n").find("bad.yaml: bogus: unknown key"), std::string::npos);
  EXPECT_NE(error_of(base + "controller: pid\n").find("controller: expected mpc_thoc | lmpc"), std::string::npos);
  EXPECT_NE(error_of("name: x\ncommand:\n  - {t: 0}\n").find("duration_s: missing"), std::string::npos);
  EXPECT_NE(error_of(base + "  - {t: 1, vx: fast}\n").find("command[1].vx: expected a number"), std::string::npos);
  EXPECT_NE(error_of(base + "  - {t: 1, shape: cubic}\n").find("command[1].shape"), std::string::npos);
  EXPECT_NE(error_of(base + "  - {t: 0}\n").find("strictly increasing"), std::string::npos);
  EXPECT_NE(error_of(base + "disturbances:\n  - {t0: 1, t1: 2, force_N: [1, 2]}\n").find("disturbances[0].force_N"),
            std::string::npos);
  EXPECT_NE(error_of(base + "plant: {actuator: electric}\n").find("plant.actuator"), std::string::npos);
  EXPECT_NE(error_of(base + "plant: {mass: 3}\n").find("plant.mass: unknown key"), std::string::npos);
  EXPECT_NE(error_of("name: [\n").find("cannot parse"), std::string::npos);
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* f : {"paper_case_a", "paper_case_b", "stand", "turning", "lateral_walk"}) {
    SCOPED_TRACE(f);
    const Scenario s = load_scenario(test::source_path(std::string("config/scenarios/") + f + ".yaml"));
    EXPECT_EQ(s.name, f);
    EXPECT_GT(s.duration_s, 0.0);
  }
}

}  // namespace
}  // namespace strider::scenario
