#pragma once
// Robot parameters that the URDF cannot hold (config/robot/strider.yaml):
// hydraulic actuators, foot motors, sensors, servo-law gains. Plain data,
// loaded once by load_robot_config(); SI units throughout (docs/robot.md).
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

namespace strider::robot {

/// Number of hydraulic joints (4 per leg) and of ankle foot motors.
inline constexpr int kNumHydraulicJoints = 8;
inline constexpr int kNumFootMotors = 2;

/// Canonical order of the hydraulic joints (the order of RobotConfig::actuators).
inline constexpr std::array<std::string_view, kNumHydraulicJoints> kHydraulicJointNames = {
    "l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee"};
/// Canonical order of the passive ankle joints with their small motors.
inline constexpr std::array<std::string_view, kNumFootMotors> kFootMotorJointNames = {"l_ankle_pitch", "r_ankle_pitch"};

/// Joint limits as the URDF states them (copied by the loader so the plant and servo use one source).
struct JointLimits {
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double effort_Nm = 0.0;        ///< URDF <limit effort>: the ideal actuator's torque limit
  double velocity_rad_s = 0.0;
};

/// Double-acting single-rod cylinder. Chamber A is the cap side (extends the rod).
struct CylinderParams {
  double bore_m = 0.0;
  double rod_m = 0.0;
  double stroke_m = 0.0;
  double dead_volume_m3 = 0.0;   ///< per chamber, oil left at the end of stroke
  double area_A_m2() const { return 0.25 * std::numbers::pi * bore_m * bore_m; }
  double area_B_m2() const { return 0.25 * std::numbers::pi * (bore_m * bore_m - rod_m * rod_m); }
};

/// Two-pivot slider-crank: the cylinder joins a pivot at base_pivot_m from the
/// joint axis on the parent link to one at rod_pivot_m on the child link; the
/// angle between the two pivot arms is phi(q) = angle_offset_rad + direction*q.
struct LinkageParams {
  double base_pivot_m = 0.0;       ///< a
  double rod_pivot_m = 0.0;        ///< b
  double angle_offset_rad = 0.0;   ///< phi0
  int direction = 1;               ///< +1 or -1
  double retracted_length_m = 0.0; ///< pin-to-pin length with the piston at x = 0

  double phi(double q_rad) const { return angle_offset_rad + direction * q_rad; }
  /// Pin-to-pin cylinder length L(q) = sqrt(a^2 + b^2 - 2ab cos phi), m.
  double length_m(double q_rad) const {
    const double a = base_pivot_m, b = rod_pivot_m;
    return std::sqrt(a * a + b * b - 2.0 * a * b * std::cos(phi(q_rad)));
  }
  /// Moment arm r(q) = dL/dq = direction * a b sin(phi) / L, m/rad: tau = r F, xdot = r qdot.
  double moment_arm_m(double q_rad) const {
    return direction * base_pivot_m * rod_pivot_m * std::sin(phi(q_rad)) / length_m(q_rad);
  }
  /// Piston position x = L(q) - retracted length, m (0 .. stroke).
  double piston_position_m(double q_rad) const { return length_m(q_rad) - retracted_length_m; }
};

/// Four-way servo valve (critically or slightly under-lapped spool).
struct ServoValveParams {
  double rated_flow_m3_s = 0.0;          ///< flow through one metering edge at full opening and the rated drop
  double rated_pressure_drop_Pa = 0.0;   ///< per metering edge (half the catalogue's total valve drop)
  double rated_current_mA = 0.0;         ///< coil current for full opening (spool = +-1)
  double bandwidth_Hz = 0.0;             ///< spool natural frequency (2nd order) or corner (1st order)
  double damping_ratio = 0.7;            ///< used when order == 2
  int order = 2;                         ///< spool dynamics order: 1 or 2
  double underlap = 0.0;                 ///< edge underlap as a fraction of full opening (null leakage)
  double laminar_pressure_Pa = 1e5;      ///< below this edge drop the orifice flow is linearised (regularisation)
  /// Orifice coefficient K in Q = K x sqrt(dp), m^3/s/sqrt(Pa) per unit opening.
  double flow_coefficient() const { return rated_flow_m3_s / std::sqrt(rated_pressure_drop_Pa); }
};

/// Piston seal friction: F = -viscous v - coulomb tanh(v / coulomb_velocity).
struct FrictionParams {
  double viscous_N_s_m = 0.0;
  double coulomb_N = 0.0;
  double coulomb_velocity_m_s = 0.005;   ///< tanh smoothing width
  /// Seal friction force at piston velocity xdot (m/s), N, with the sign of xdot: the part of
  /// the hydraulic force p_A A_A - p_B A_B that does not reach the linkage.
  double force_N(double xdot_m_s) const {
    return viscous_N_s_m * xdot_m_s + coulomb_N * std::tanh(xdot_m_s / coulomb_velocity_m_s);
  }
};

/// One hydraulic joint: valve, cylinder, linkage, oil, friction, ideal-actuator lag.
struct HydraulicActuatorParams {
  std::string joint;                     ///< URDF joint name
  double supply_pressure_Pa = 0.0;
  double return_pressure_Pa = 0.0;
  double bulk_modulus_Pa = 0.0;          ///< effective oil bulk modulus (hoses included)
  double line_volume_m3 = 0.0;           ///< per chamber, valve to cylinder
  double leakage_m3_s_Pa = 0.0;          ///< internal leakage across the piston
  CylinderParams cylinder;
  LinkageParams linkage;
  ServoValveParams valve;
  FrictionParams friction;
  double ideal_time_constant_s = 0.0;    ///< first-order lag of the ideal (torque source) actuator
  JointLimits limits;                    ///< from the URDF
};

/// Small ankle-pitch torque motor (the ankle is otherwise passive).
struct FootMotorParams {
  std::string joint;
  double max_torque_Nm = 0.0;
  double max_velocity_rad_s = 0.0;       ///< above this speed the motor gives no torque in the direction of motion
  double damping_Nm_s_rad = 0.0;         ///< passive joint damping (bearing, gearbox)
  double time_constant_s = 0.0;          ///< current-loop lag
  JointLimits limits;                    ///< from the URDF
};

/// Incremental / absolute encoder.
struct EncoderSpec {
  double counts_per_rev = 0.0;
  double rate_Hz = 0.0;
  double latency_s = 0.0;
};

/// Chamber pressure transducer.
struct PressureSensorSpec {
  double min_Pa = 0.0;
  double max_Pa = 0.0;
  double resolution_Pa = 0.0;            ///< LSB
  double noise_std_Pa = 0.0;
  double rate_Hz = 0.0;
  double latency_s = 0.0;
};

/// One vector IMU channel (gyro or accelerometer): white noise and a constant bias per run.
struct ImuChannelSpec {
  double noise_density = 0.0;            ///< gyro rad/s/sqrt(Hz), accel m/s^2/sqrt(Hz); std = density sqrt(rate)
  double bias_std = 0.0;                 ///< per-axis bias drawn once per run, rad/s or m/s^2
  double rate_Hz = 0.0;
  double latency_s = 0.0;
};

/// IMU orientation output (the IMU's own attitude filter).
struct OrientationSpec {
  double noise_std_rad = 0.0;            ///< per-axis small-angle noise
  double yaw_drift_rad_s = 0.0;          ///< constant heading drift
  double rate_Hz = 0.0;
  double latency_s = 0.0;
};

/// IMU at the base origin, axes aligned with the base frame B.
struct ImuSpec {
  ImuChannelSpec gyro;
  ImuChannelSpec accel;
  OrientationSpec orientation;
};

struct SensorSpecs {
  EncoderSpec joint_encoder;             ///< hydraulic joints
  EncoderSpec ankle_encoder;
  PressureSensorSpec pressure;
  ImuSpec imu;
};

/// Hydraulic torque servo law gains of one joint (control/hydraulics/servo_law.h).
struct ServoLawParams {
  double kp = 0.0;                       ///< spool per (force error / stall force), dimensionless (YAML: per joint kind)
  double ki_per_s = 0.0;                 ///< integral gain on the same normalised error, 1/s
  double integrator_limit = 0.0;         ///< |integral term| bound, spool units
  double flow_compensation = 1.0;        ///< fraction of the piston-velocity flow fed forward (0..1)
  /// Close the loop on the velocity extrapolated one period ahead (v + (v - v_prev)) behind the
  /// bus delay; false: on the measured velocity (ServoStage, docs/controller.md "Latency chain")
  bool extrapolate_velocity = true;
  double friction_compensation = 0.0;    ///< fraction of the modelled seal friction added to the force set-point (0..1)
  double spool_limit = 1.0;              ///< |spool command| bound (0..1]
};

/// Everything load_robot_config() reads.
struct RobotConfig {
  std::string source_path;               ///< the YAML file
  std::string urdf_path;                 ///< absolute, resolved relative to the YAML
  std::array<HydraulicActuatorParams, kNumHydraulicJoints> actuators;   ///< kHydraulicJointNames order
  std::array<FootMotorParams, kNumFootMotors> foot_motors;              ///< kFootMotorJointNames order
  SensorSpecs sensors;
  std::array<ServoLawParams, kNumHydraulicJoints> servo_law;           ///< kHydraulicJointNames order
  double standing_base_height_m = 0.75;  ///< base height of the plant's reset pose
};

}  // namespace strider::robot
