#pragma once
// How the simulated robot differs from the nominal model the controller uses (issue 16: a
// real robot differs in mass, friction, sensor latency, valve bandwidth, supply pressure and
// IMU mounting). Selected by a scenario's `plant:` block (sim_plant/app/plant_scenario.h);
// applied by PlantSim to its own copy of the robot and to its MuJoCo model only, so the
// controller, built from the unvaried robot YAML, keeps its nominal model.
#include <Eigen/Geometry>

#include "control/robot/robot_config.h"

namespace strider::plant {

struct PlantVariation {
  double base_mass_scale = 1.0;          ///< multiplies the base link's mass and inertia
  double friction = 0.6;                 ///< sliding friction coefficient of every contact
  double extra_sensor_latency_s = 0.0;   ///< added to every sensor channel's latency, s (>= 0)
  double valve_bandwidth_scale = 1.0;    ///< multiplies every servo valve's spool bandwidth (> 0)
  double supply_pressure_scale = 1.0;    ///< multiplies every actuator's supply pressure (> 0)
  double imu_roll_bias_rad = 0.0;        ///< IMU mounting error about B x (roll), rad
  double imu_pitch_bias_rad = 0.0;       ///< IMU mounting error about B y (pitch), rad

  /// Rotation from the IMU's axes to B: R_BI = Rx(roll) Ry(pitch). The IMU reports its own
  /// axes: orientation R_WB R_BI, rates and specific force R_BI^T (value in B).
  Eigen::Quaterniond imu_mount_BI() const;
};

/// Throws std::runtime_error naming the field if a value is outside its physical range.
void check_plant_variation(const PlantVariation& v);

/// The robot as simulated: `nominal` with latency, valve bandwidth and supply pressure varied
/// (the base mass, friction and IMU mounting are applied by PlantSim to MuJoCo and the sensors).
robot::RobotConfig vary_robot(const robot::RobotConfig& nominal, const PlantVariation& v);

}  // namespace strider::plant
