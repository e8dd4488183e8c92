#pragma once
// The simulated strider robot in-process: MuJoCo rigid-body physics of
// config/robot/strider.urdf (floating base, floor, toe/heel sphere contacts),
// the per-joint hydraulic actuator models (or ideal torque sources), the ankle
// foot motors, disturbance forces, sensor models and ground truth.
//
// Lifecycle (the SIL harness and strider-plant drive it like this):
//   PlantSim sim;                         // nothing loaded
//   sim.configure(robot_config, options); // loads MuJoCo, allocates everything (throws on error)
//   sim.reset();                          // standing pose, settled, t = 0
//   loop { cmd = controller(sim.sensors()); sim.step(cmd); log(sim.truth()); }
// One step() is one servo period (options.servo_period_s, 1 ms): the actuator
// models integrate with the commands held, MuJoCo substeps at options.timestep_s
// with an implicit integrator, and the sensor models sample at their own rates.
// step(), sensors(), truth(), add_disturbance() are real-time safe (no allocation).
#include <array>
#include <optional>
#include <vector>

#include "control/robot/robot_config.h"
#include "sim_plant/hydraulics/hydraulic_actuator.h"
#include "sim_plant/hydraulics/torque_source.h"
#include "sim_plant/mujoco/floating_model.h"
#include "sim_plant/plant/plant_types.h"
#include "sim_plant/plant/sensor_suite.h"

namespace strider::plant {

class PlantSim {
 public:
  /// Room for this many disturbances per run (preallocated).
  static constexpr int kMaxDisturbances = 32;

  PlantSim() = default;
  PlantSim(const PlantSim&) = delete;
  PlantSim& operator=(const PlantSim&) = delete;

  /// Load the URDF named by `robot`, build floor and contact settings, actuators and sensors,
  /// with options.variation applied to the plant's own copy (`robot` is left as it is).
  /// Throws std::runtime_error naming the problem. Not real-time.
  void configure(const robot::RobotConfig& robot, const PlantOptions& options = {});

  /// Standing pose: feet flat on the floor, knees bent, base at robot.standing_base_height_m,
  /// settled for options.settle_s with an internal joint PD (not a controller), actuators
  /// initialised to hold the settled torques, disturbances cleared, t = 0. Not real-time.
  void reset();

  /// Set the free-floating base pose/twist and joint state directly (tests, gravity-off checks).
  void set_state(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& quat_WB, const Eigen::Vector3d& v_WB_W,
                 const Eigen::Vector3d& w_WB_B);

  /// Advance one servo period with `cmd` held. Real-time safe; kNumericalFault on NaN state.
  PlantStatus step(const ActuatorCommands& cmd);

  /// Schedule a disturbance; false if kMaxDisturbances are already scheduled. Real-time safe.
  bool add_disturbance(const Disturbance& d);
  void clear_disturbances() { n_disturbances_ = 0; }

  const SensorReadings& sensors() const { return sensors_->readings(); }
  const GroundTruth& truth() const { return truth_; }
  double time_s() const { return data_ ? data_->time : 0.0; }
  const PlantOptions& options() const { return options_; }
  /// The robot as simulated (configure()'s robot after vary_robot), not the controller's model.
  const robot::RobotConfig& robot() const { return robot_; }

  /// Standing joint angles used by reset(): hydraulic joints and ankles (for test PD helpers).
  const std::array<double, kNumHydraulic>& standing_q() const { return standing_q_; }
  const std::array<double, kNumAnkles>& standing_ankle_q() const { return standing_ankle_q_; }

  /// Read-only MuJoCo access (tests compare against it).
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  /// Base link CoM in B, m (the scenario files' disturbance point).
  Eigen::Vector3d base_com_B() const {
    return Eigen::Vector3d(model_->body_ipos[3 * base_body_], model_->body_ipos[3 * base_body_ + 1],
                           model_->body_ipos[3 * base_body_ + 2]);
  }
  /// Total robot mass, kg (after base_mass_scale).
  double total_mass_kg() const;

 private:
  void substep(const ActuatorCommands& cmd, double h);
  void apply_disturbances();
  void update_truth();
  TrueSignals true_signals() const;
  void compute_standing_pose();

  robot::RobotConfig robot_;
  PlantOptions options_;
  MjModelPtr model_;
  MjDataPtr data_;
  int base_body_ = -1;
  std::array<int, kNumHydraulic> hyd_qpos_{}, hyd_dof_{};
  std::array<int, kNumAnkles> ankle_qpos_{}, ankle_dof_{};
  std::array<int, kNumFeet> foot_body_{};
  std::array<std::array<int, 2>, kNumFeet> foot_geoms_{};   ///< [toe, heel] geom ids
  std::vector<HydraulicActuator> hydraulic_;
  std::array<LaggedTorqueSource, kNumHydraulic> ideal_{};
  std::array<LaggedTorqueSource, kNumAnkles> foot_motor_{};
  std::array<double, kNumHydraulic> tau_hyd_{};
  std::array<double, kNumAnkles> tau_ankle_{};
  std::optional<SensorSuite> sensors_;
  std::array<Disturbance, kMaxDisturbances> disturbances_{};
  int n_disturbances_ = 0;
  long steps_ = 0;  ///< physics steps since reset (time = steps x timestep)
  Eigen::Vector3d dist_force_W_ = Eigen::Vector3d::Zero(), dist_point_W_ = Eigen::Vector3d::Zero();
  std::array<double, kNumHydraulic> standing_q_{};
  std::array<double, kNumAnkles> standing_ankle_q_{};
  double standing_base_z_ = 0.0;
  GroundTruth truth_;
};

}  // namespace strider::plant
