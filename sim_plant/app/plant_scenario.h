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

/// `plant:` (every key optional; docs/plant.md "Plant variations"):
///   actuator                 hydraulic | ideal
///   seed                     sensor-noise seed
///   base_mass_scale          base link mass and inertia factor, (0.5, 2]
///   friction                 ground Coulomb friction coefficient, (0, 2]
///   extra_sensor_latency_ms  added to every sensor's latency, ms, [0, 20]
///   valve_bandwidth_scale    servo-valve spool bandwidth factor, [0.1, 2]
///   supply_pressure_scale    hydraulic supply pressure factor, [0.3, 1.5]
///   imu_roll_bias_deg, imu_pitch_bias_deg   IMU mounting error, degrees, [-10, 10]
/// and `disturbances:`.
struct PlantScenario {
  ActuatorKind actuator = ActuatorKind::kHydraulic;  ///< hydraulic | ideal
  PlantVariation variation;                          ///< the plant-only differences from the nominal robot
  std::uint32_t seed = 1;                            ///< sensor-noise seed
  std::vector<ScenarioDisturbance> disturbances;
};

/// Reads the `plant:` and `disturbances:` keys of a scenario's top-level mapping (both
/// optional); marks them known to root.finish() and leaves the other keys alone.
PlantScenario read_plant_scenario(yaml::MapReader& root);

/// strider-plant --scenario: loads `path` and reads only `plant:` and `disturbances:`.
PlantScenario load_plant_scenario(const std::string& path);

}  // namespace strider::plant
