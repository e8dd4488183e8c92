#pragma once
// Data exchanged with the simulated plant (PlantSim): options, commands in,
// sensor readings and ground truth out. Frames: W world (z up), B base link
// (IMU at the base origin, axes aligned with B). SI units.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string_view>

#include "control/robot/robot_config.h"
#include "sim_plant/plant/plant_variation.h"

namespace strider::plant {

inline constexpr int kNumHydraulic = robot::kNumHydraulicJoints;  ///< 8, robot::kHydraulicJointNames order
inline constexpr int kNumAnkles = robot::kNumFootMotors;           ///< 2, robot::kFootMotorJointNames order
inline constexpr int kNumFeet = 2;                                  ///< 0 left, 1 right

enum class ActuatorKind { kHydraulic, kIdeal };

/// Plant set-up (documented defaults); scenario files override some.
struct PlantOptions {
  ActuatorKind actuator = ActuatorKind::kHydraulic;
  PlantVariation variation;              ///< how the simulated robot differs from the nominal one
  double timestep_s = 0.0005;            ///< MuJoCo step (<= 0.5 ms), must divide servo_period_s
  double servo_period_s = 0.001;         ///< one step() call
  std::uint64_t seed = 1;                ///< sensor noise and biases
  bool gravity = true;
  bool sensor_noise = true;              ///< false: quantisation and latency only, no noise/bias/drift
  double settle_s = 0.5;                 ///< reset(): PD-held settling time before t = 0
  double hydraulic_substep_s = 25e-6;    ///< actuator model's internal step
};

/// One servo period's commands.
struct ActuatorCommands {
  std::array<double, kNumHydraulic> spool{};       ///< valve set-point -1..1 (hydraulic actuator)
  std::array<double, kNumHydraulic> tau_des_Nm{};  ///< torque request (ideal actuator only)
  std::array<double, kNumAnkles> ankle_tau_Nm{};   ///< foot-pitch motor torque
};

/// A world-frame force on the base at a point fixed in B, active for t in [t0, t1).
struct Disturbance {
  double t0_s = 0.0;
  double t1_s = 0.0;
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_B_m = Eigen::Vector3d::Zero();  ///< application point in B (base origin by default)
};

/// What the robot's sensors report (latest released sample of each, see SensorSuite).
struct SensorReadings {
  double t_s = 0.0;                                   ///< plant time of this read-out
  std::array<double, kNumHydraulic> q_rad{};          ///< joint encoders (quantised)
  std::array<double, kNumHydraulic> qd_rad_s{};       ///< encoder differences / sample period
  std::array<double, kNumHydraulic> p_A_Pa{};         ///< cap-side chamber pressure
  std::array<double, kNumHydraulic> p_B_Pa{};         ///< rod-side chamber pressure
  std::array<double, kNumAnkles> ankle_q_rad{};
  std::array<double, kNumAnkles> ankle_qd_rad_s{};
  Eigen::Quaterniond quat_WB{1, 0, 0, 0};             ///< IMU orientation (noise, yaw drift)
  Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();  ///< angular rate of B, in B (bias, noise)
  Eigen::Vector3d f_B_mps2 = Eigen::Vector3d::Zero();      ///< specific force a - g in B (bias, noise)
  double encoder_stamp_s = 0.0;   ///< sample times (before latency) of the values above
  double pressure_stamp_s = 0.0;
  double gyro_stamp_s = 0.0;
  double accel_stamp_s = 0.0;
  double orientation_stamp_s = 0.0;
};

/// Exact plant state for scoring and logs (never for the controller).
struct GroundTruth {
  double t_s = 0.0;
  Eigen::Vector3d p_WB_m = Eigen::Vector3d::Zero();        ///< base origin in W
  Eigen::Quaterniond quat_WB{1, 0, 0, 0};
  Eigen::Vector3d v_WB_W_mps = Eigen::Vector3d::Zero();    ///< base origin velocity, in W
  Eigen::Vector3d w_WB_B_radps = Eigen::Vector3d::Zero();  ///< base angular velocity, in B
  std::array<double, kNumHydraulic> q_rad{}, qd_rad_s{}, tau_Nm{};   ///< hydraulic joints
  std::array<double, kNumAnkles> ankle_q_rad{}, ankle_qd_rad_s{}, ankle_tau_Nm{};
  std::array<double, kNumHydraulic> p_A_Pa{}, p_B_Pa{}, spool{};     ///< actuator states (hydraulic)
  std::array<Eigen::Vector3d, kNumFeet> f_toe_W_N{}, f_heel_W_N{};   ///< ground force on each contact
  std::array<Eigen::Vector3d, kNumFeet> f_foot_W_N{};                ///< toe + heel
  std::array<double, kNumFeet> sole_z_W_m{};  ///< lowest point of the foot's toe and heel spheres above the floor (z = 0), m
  Eigen::Vector3d disturbance_force_W_N = Eigen::Vector3d::Zero();   ///< applied this period
  Eigen::Vector3d disturbance_point_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_B = Eigen::Vector3d::Zero();             ///< the sensor model's drawn biases
  Eigen::Vector3d accel_bias_B = Eigen::Vector3d::Zero();
};

/// step() outcome (real-time style status, never an exception).
enum class PlantStatus { kOk, kNotConfigured, kNumericalFault };

}  // namespace strider::plant
