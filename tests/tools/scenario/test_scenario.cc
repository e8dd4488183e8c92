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
  EXPECT_DOUBLE_EQ(s.plant.variation.friction, 0.8);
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

// Plant variations (issue 16): documented units (ms, degrees) reach the plant in SI; every
// key's range is checked and named; the defaults are the nominal robot.
TEST(Scenario, PlantVariationsInDocumentedUnits) {
  const std::string base = "name: x\nduration_s: 3\ncommand:\n  - {t: 0}\n";
  const Scenario s = parse_scenario(base + "plant: {base_mass_scale: 1.15, friction: 0.45, extra_sensor_latency_ms: 1,\n"
                                               "  valve_bandwidth_scale: 0.7, supply_pressure_scale: 0.85,\n"
                                               "  imu_roll_bias_deg: 0.5, imu_pitch_bias_deg: -0.5}\n",
                                    "v.yaml");
  const plant::PlantVariation& v = s.plant.variation;
  EXPECT_DOUBLE_EQ(v.base_mass_scale, 1.15);
  EXPECT_DOUBLE_EQ(v.friction, 0.45);
  EXPECT_DOUBLE_EQ(v.extra_sensor_latency_s, 1e-3);
  EXPECT_DOUBLE_EQ(v.valve_bandwidth_scale, 0.7);
  EXPECT_DOUBLE_EQ(v.supply_pressure_scale, 0.85);
  EXPECT_NEAR(v.imu_roll_bias_rad, 0.5 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_NEAR(v.imu_pitch_bias_rad, -0.5 * 3.14159265358979 / 180.0, 1e-12);

  const plant::PlantVariation nominal = parse_scenario(base, "n.yaml").plant.variation;
  EXPECT_EQ(nominal.base_mass_scale, 1.0);
  EXPECT_EQ(nominal.extra_sensor_latency_s, 0.0);
  EXPECT_EQ(nominal.valve_bandwidth_scale, 1.0);
  EXPECT_EQ(nominal.supply_pressure_scale, 1.0);
  EXPECT_EQ(nominal.imu_roll_bias_rad, 0.0);

  const auto err = [&](const std::string& plant) { return error_of(base + "plant: {" + plant + "}\n"); };
  EXPECT_NE(err("extra_sensor_latency_ms: -1").find("plant.extra_sensor_latency_ms: expected an added sensor latency in "
                                                    "[0, 20] ms"),
            std::string::npos);
  EXPECT_NE(err("valve_bandwidth_scale: 0").find("plant.valve_bandwidth_scale"), std::string::npos);
  EXPECT_NE(err("supply_pressure_scale: 2").find("plant.supply_pressure_scale"), std::string::npos);
  EXPECT_NE(err("imu_roll_bias_deg: 45").find("plant.imu_roll_bias_deg: expected a mounting error in [-10, 10] degrees"),
            std::string::npos);
  EXPECT_NE(err("imu_pitch_bias_deg: tilted").find("plant.imu_pitch_bias_deg"), std::string::npos);
  EXPECT_NE(err("sensor_latency_ms: 1").find("plant.sensor_latency_ms: unknown key"), std::string::npos);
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
