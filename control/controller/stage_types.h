#pragma once
// Data passed between the controller's rate groups (ARCHITECTURE.md threads),
// in pipeline order: sense -> estimate (1 kHz) -> MPC plan (100 Hz) -> THOC
// torques (500 Hz) -> servo (1 kHz). Plain fixed-size structs: copyable through
// the daemon's lock-free buffers. Joint vectors use the controller model's
// joint order (Model::joint_names: l_hip_yaw .. r_knee).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>

#include "control/estimation/imu_sample.h"
#include "control/estimation/state_estimator.h"
#include "control/thoc/thoc.h"

namespace strider::controller {

inline constexpr int kNumJoints = 8;   ///< hydraulic joints
inline constexpr int kNumFeet = 2;
inline constexpr int kJointsPerLeg = kNumJoints / kNumFeet;  ///< hip yaw, roll, pitch, knee: joint j is on leg j / 4
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

// ---- sense (producer: drivers / plant sensor models) ----
struct SensorFrame {
  double t_s = 0.0;
  JointVector q_rad = JointVector::Zero();      ///< joint encoders
  JointVector qd_rad_s = JointVector::Zero();
  JointVector p_A_Pa = JointVector::Zero();     ///< cap-side chamber pressure
  JointVector p_B_Pa = JointVector::Zero();     ///< rod-side chamber pressure
  std::array<double, kNumFeet> ankle_q_rad{}, ankle_qd_rad_s{};
  estimation::ImuSample imu;
};

// ---- operator command (producer: DDS command intake / scenario player) ----
enum class Mode : std::uint8_t { kStand = 0, kWalk, kDamp, kEstop };
struct MotionCommand {
  double vx_mps = 0.0;      ///< heading frame
  double vy_mps = 0.0;
  double wz_radps = 0.0;
  double height_m = 0.75;
  Mode mode = Mode::kWalk;
};

// ---- estimate (producer: EstimationStage, 1 kHz) ----
struct EstimatedState {
  double t_s = 0.0;
  estimation::BaseState base;
  JointVector q_rad = JointVector::Zero(), qd_rad_s = JointVector::Zero();
  JointVector tau_meas_Nm = JointVector::Zero();           ///< from chamber pressures
  std::array<double, kNumFeet> ankle_q_rad{}, ankle_qd_rad_s{};
  std::array<Eigen::Vector4d, kNumFeet> f_c_est{};         ///< [tau_yaw, f_x, f_y, f_z], W
  std::array<Eigen::Vector3d, kNumFeet> p_WA{};            ///< contact (ankle) points from kinematics, W
  std::array<double, kNumFeet> z_sole_low_W_m{};           ///< W height of the lower of the foot's toe and heel (measured ankle angle)
  std::array<Eigen::Vector3d, kNumFeet> v_WB_kin_W{};      ///< base velocity if foot f were fixed: -(w x p_BF + R v_BF), W
  bool valid = false;
};

// ---- MPC plan (producer: PlannerStage, 100 Hz) ----
struct MpcPlan {
  double t_s = 0.0;
  thoc::FootWrenches f_mpc = thoc::FootWrenches::Zero();   ///< eq. 16d
  std::array<Eigen::Vector3d, kNumFeet> foothold_W{};      ///< eq. 17 target of the contact point, W
  thoc::BaseReference base;                                ///< eq. 24 references
  Eigen::Vector3d v_des_W = Eigen::Vector3d::Zero();
  double yaw_des_rad = 0.0;
  std::uint8_t mpc_status = 0;
  int iterations = 0;
  double solve_time_us = 0.0;
  bool valid = false;
};

// ---- joint torques (producer: WbcStage, 500 Hz) ----
struct TorqueCommand {
  double t_s = 0.0;
  JointVector tau_Nm = JointVector::Zero();
  std::array<bool, kNumFeet> stance{true, true};           ///< ankle limp in stance
  std::uint8_t thoc_status = 0;
  double solve_time_us = 0.0;
  std::array<double, thoc::kNumLevels> level_residual{};
  double yaw_residual = 0.0;  ///< THOC's base yaw row (between the swing foot and min torque), rad/s^2
  thoc::FootWrenches f_total = thoc::FootWrenches::Zero();
  /// Joint velocities of each leg's reference (rad/s), through the leg's contact Jacobian at the
  /// estimate: a swing leg's move its foot at the swing reference's velocity and yaw rate (W), the
  /// estimated base motion taken off; a stance leg's hold its foot still while the base moves at
  /// the plan's twist (MpcPlan: v_des_W, the desired yaw rate, vz_des). Zero where qd_ref_valid is
  /// false (leg Jacobian near singular, or swing_flow_reference / stance_flow_reference 0 for that
  /// role: not computed).
  JointVector qd_ref_rad_s = JointVector::Zero();
  std::array<bool, kNumFeet> qd_ref_valid{};
  bool valid = false;
};

// ---- servo output (producer: ServoStage, 1 kHz) -> valve nodes / foot motors ----
struct ActuatorCommand {
  double t_s = 0.0;
  JointVector spool = JointVector::Zero();        ///< valve set-point, -1..1
  JointVector tau_des_Nm = JointVector::Zero();   ///< the torque the spool is meant to produce
  std::array<double, kNumFeet> ankle_tau_Nm{};    ///< foot-pitch motor torque
};

}  // namespace strider::controller
