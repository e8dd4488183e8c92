#include "sim_plant/app/plant_scenario.h"

#include <limits>
#include <numbers>

namespace strider::plant {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ScenarioDisturbance read_disturbance(yaml::MapReader r) {
  ScenarioDisturbance d;
  d.t0_s = r.number("t0", 0.0, kInf, "a start time >= 0 s");
  d.t1_s = r.number("t1", yaml::Range{d.t0_s, kInf, true, false}, "an end time > t0 (s)");
  d.force_W_N = r.vec3("force_N", -5000.0, 5000.0, "a force component in [-5000, 5000] N");
  if (d.force_W_N.norm() > 5000.0)
    r.fail("force_N", "expected |force| <= 5000 N, got " + yaml::number_text(d.force_W_N.norm()) + " N");
  // A point 1 m or more from the base origin is off the robot (0.4 m x 0.45 m): a typo.
  if (r.has("point_B")) d.point_B_m = r.vec3("point_B", -1.0, 1.0, "a coordinate in the base frame in [-1, 1] m");
  r.finish();
  return d;
}

}  // namespace

PlantScenario read_plant_scenario(yaml::MapReader& root) {
  PlantScenario s;
  yaml::MapReader p = root.optional_map("plant");
  s.actuator = p.optional_one_of("actuator", {"hydraulic", "ideal"}, "hydraulic") == "ideal" ? ActuatorKind::kIdeal
                                                                                             : ActuatorKind::kHydraulic;
  PlantVariation& v = s.variation;
  v.base_mass_scale = p.optional_number("base_mass_scale", yaml::Range{0.5, 2.0, true, false},
                                        "a mass factor in (0.5, 2]", v.base_mass_scale);
  v.friction = p.optional_number("friction", yaml::Range{0.0, 2.0, true, false}, "a friction coefficient in (0, 2]",
                                 v.friction);
  v.extra_sensor_latency_s = 1e-3 * p.optional_number("extra_sensor_latency_ms", 0.0, 20.0,
                                                      "an added sensor latency in [0, 20] ms", 0.0);
  v.valve_bandwidth_scale = p.optional_number("valve_bandwidth_scale", 0.1, 2.0, "a bandwidth factor in [0.1, 2]",
                                              v.valve_bandwidth_scale);
  v.supply_pressure_scale = p.optional_number("supply_pressure_scale", 0.3, 1.5,
                                              "a supply pressure factor in [0.3, 1.5]", v.supply_pressure_scale);
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  v.imu_roll_bias_rad =
      kRadPerDeg * p.optional_number("imu_roll_bias_deg", -10.0, 10.0, "a mounting error in [-10, 10] degrees", 0.0);
  v.imu_pitch_bias_rad =
      kRadPerDeg * p.optional_number("imu_pitch_bias_deg", -10.0, 10.0, "a mounting error in [-10, 10] degrees", 0.0);
  s.seed = p.optional_integer<std::uint32_t>("seed", 0, std::numeric_limits<std::uint32_t>::max(), s.seed);
  p.finish();

  const yaml::SequenceReader list = root.optional_sequence("disturbances");
  for (std::size_t i = 0; i < list.size(); ++i) s.disturbances.push_back(read_disturbance(list.map(i)));
  return s;
}

PlantScenario load_plant_scenario(const std::string& path) {
  yaml::MapReader root = yaml::YamlFile::load(path).root();
  return read_plant_scenario(root);  // no root.finish(): the other keys are the scenario runner's
}

}  // namespace strider::plant
