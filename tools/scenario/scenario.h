#pragma once
// A closed-loop scenario (config/scenarios/*.yaml): operator command profile,
// disturbances on the base, plant overrides. Schema in docs/scenarios.md.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "sim_plant/plant/plant_variation.h"
#include "tools/scenario/command_profile.h"

namespace strider::scenario {

/// World-frame force on the base over [t0_s, t1_s], applied at the base CoM
/// unless point_B (a point in the base frame, m) is given.
struct Disturbance {
  double t0_s = 0.0;
  double t1_s = 0.0;
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> point_B_m;
  double impulse_Ns() const { return force_W_N.norm() * (t1_s - t0_s); }
};

enum class ControllerKind { kMpcThoc, kLmpc };
enum class ActuatorKind { kHydraulic, kIdeal };
enum class EstimatorKind { kKalman, kGroundTruth };
const char* to_string(ControllerKind k);
const char* to_string(ActuatorKind k);
const char* to_string(EstimatorKind k);

struct PlantOverrides {
  ActuatorKind actuator = ActuatorKind::kHydraulic;
  plant::PlantVariation variation;  ///< plant-only differences (mass, friction, latency, valves, IMU)
  unsigned seed = 1;              ///< sensor-noise seed
};

struct Scenario {
  std::string source;             ///< file it was loaded from
  std::string name;
  double duration_s = 0.0;
  double height_m = 0.75;         ///< desired base height
  ControllerKind controller = ControllerKind::kMpcThoc;
  EstimatorKind estimator = EstimatorKind::kKalman;  ///< ground_truth is for debugging only
  CommandProfile command;
  std::vector<Disturbance> disturbances;
  PlantOverrides plant;
};

/// Load and validate a scenario. Unknown keys and bad values throw
/// std::runtime_error naming the file, the key (e.g. "command[2].shape") and
/// what was expected.
Scenario load_scenario(const std::string& path);

/// Same, from YAML text (`source` is used in error messages).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);

}  // namespace strider::scenario
