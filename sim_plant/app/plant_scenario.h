#pragma once
// The plant's part of a scenario file (config/scenarios/*.yaml): the `plant:` overrides and the
// `disturbances:` list, checked strictly (unknown keys, types, ranges). strider-plant --scenario
// reads only these two keys and leaves the rest of the file to the scenario runner, which reads
// them through the same function. Set-up code: throws std::runtime_error naming file and key.
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/yaml/strict_yaml.h"
#include "sim_plant/plant/plant_types.h"

namespace strider::plant {

/// One `disturbances:` entry {t0, t1, force_N: [x, y, z], point_B: [x, y, z]}.
struct ScenarioDisturbance {
  double t0_s = 0.0;  ///< start, s (>= 0)
  double t1_s = 0.0;  ///< end, s (> t0_s)
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();  ///< world frame, |f| <= 5000 N
  std::optional<Eigen::Vector3d> point_B_m;              ///< application point in B; absent: the base CoM
};

/// `plant:` {actuator, base_mass_scale, friction, seed} (each optional) and `disturbances:`.
struct PlantScenario {
  ActuatorKind actuator = ActuatorKind::kHydraulic;  ///< hydraulic | ideal
  double base_mass_scale = 1.0;                      ///< base link mass and inertia factor, (0.5, 2]
  double friction = 0.6;                             ///< ground Coulomb friction, (0, 2]
  std::uint32_t seed = 1;                            ///< sensor-noise seed
  std::vector<ScenarioDisturbance> disturbances;
};

/// Reads the `plant:` and `disturbances:` keys of a scenario's top-level mapping (both
/// optional); marks them known to root.finish() and leaves the other keys alone.
PlantScenario read_plant_scenario(yaml::MapReader& root);

/// strider-plant --scenario: loads `path` and reads only `plant:` and `disturbances:`.
PlantScenario load_plant_scenario(const std::string& path);

}  // namespace strider::plant
