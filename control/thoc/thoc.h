#pragma once
// THOC: task-hierarchical optimisation controller on the whole-body model
// (paper section 5.3, eq. 19-32). Decision variable X = [udot (nv); delta_f (8)],
// delta_f the relaxation of the MPC contact wrenches f_mpc (eq. 19). Six levels in
// the paper's order: floating-base dynamics (eq. 21), no-slip contact (eq. 23),
// base posture and height (eq. 24-25), swing foot (eq. 26-27), minimum joint
// torque (eq. 29), minimum relaxation (eq. 30) - with one change: the base yaw
// row of eq. 24 sits between the swing foot and the torque level, because the
// strip foot's small yaw-moment cone (eq. 14c) would otherwise freeze the swing
// leg (docs/thoc.md). Torque limits (eq. 31c) and the
// strip-foot friction cone on f_mpc + delta_f (eq. 31d) as shared inequalities.
// Joint torques by eq. 32. Construct once (allocates); update() is real-time safe.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>

#include "control/model/data.h"
#include "control/model/model.h"
#include "control/thoc/thoc_settings.h"

namespace strider::thoc {

inline constexpr int kNumFeet = 2;        ///< 0 = left, 1 = right
inline constexpr int kWrenchDim = 4;      ///< [tau_yaw_Nm, f_x_N, f_y_N, f_z_N], world frame
inline constexpr int kNumLevels = 6;
using FootWrenches = Eigen::Matrix<double, kNumFeet * kWrenchDim, 1>;  ///< left then right

/// Desired base posture and height (eq. 24), world frame.
struct BaseReference {
  Eigen::Matrix3d R_WB_des = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w_WB_W_des = Eigen::Vector3d::Zero();     ///< rad/s
  Eigen::Vector3d wdot_WB_W_des = Eigen::Vector3d::Zero();  ///< rad/s^2
  double z_des_m = 0.75;                                     ///< base-origin height
  double vz_des_mps = 0.0;
  double az_des_mps2 = 0.0;
};

/// Desired swing-foot motion of the contact point (ankle centre, docs/model.md), world frame (eq. 26).
struct SwingReference {
  Eigen::Vector3d p_W_des = Eigen::Vector3d::Zero();   ///< m
  Eigen::Vector3d v_W_des = Eigen::Vector3d::Zero();   ///< m/s
  Eigen::Vector3d a_W_des = Eigen::Vector3d::Zero();   ///< m/s^2
  double yaw_des_rad = 0.0;                            ///< shank yaw about world z
  double yaw_rate_des_radps = 0.0;
};

struct ThocInput {
  std::array<bool, kNumFeet> stance{true, true};       ///< from the gait scheduler
  FootWrenches f_mpc = FootWrenches::Zero();           ///< MPC wrenches (eq. 16d); a swing foot's is cancelled
  BaseReference base;
  std::array<SwingReference, kNumFeet> swing;          ///< used for feet not in stance
};

enum class ThocStatus : std::uint8_t { kOk = 0, kSolverFailed, kBadInput };
const char* to_string(ThocStatus s);

struct ThocOutput {
  ThocStatus status = ThocStatus::kBadInput;
  Eigen::VectorXd tau_Nm;                 ///< n_a actuated-joint torques (eq. 32), model joint order
  Eigen::VectorXd udot;                   ///< nv generalised accelerations
  FootWrenches delta_f = FootWrenches::Zero();   ///< relaxation (eq. 19)
  FootWrenches f_total = FootWrenches::Zero();   ///< f_mpc + delta_f
  std::array<double, kNumLevels> level_residual{};  ///< ||A_i X - b_i|| per paper level (3: roll, pitch, height)
  double yaw_residual = 0.0;              ///< base yaw row, solved between levels 4 and 5 (docs/thoc.md)
  std::array<Eigen::Vector4d, kNumFeet> task_error_swing{};  ///< swing [x, y, z, yaw] error
  Eigen::Vector4d task_error_base = Eigen::Vector4d::Zero(); ///< [roll, pitch, yaw, height] error
  int failed_level = -1;                  ///< solver level (1-4 paper, 5 yaw, 6-7 paper 5-6) that failed, -1 if none
  bool degraded = false;                  ///< paper level 5 or 6 failed; torques from the levels above (status still kOk)
  int iterations = 0;
  double solve_time_us = 0.0;
};

class Thoc {
 public:
  /// The model must be the controller model (ankles locked) with frames
  /// l_ankle_pitch / r_ankle_pitch. Throws std::invalid_argument otherwise.
  Thoc(const model::Model& model, const ThocSettings& settings);
  ~Thoc();
  Thoc(Thoc&&) noexcept;
  Thoc& operator=(Thoc&&) noexcept;

  /// One 500 Hz update. `data` must hold compute_all() at the current estimate.
  /// Real-time safe; never throws; a failed solve sets status and leaves the
  /// previous torques in the output (the supervisor decides what to do).
  const ThocOutput& update(const model::Data& data, const ThocInput& input);

  const ThocOutput& output() const;
  const ThocSettings& settings() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Rotation error e with R_des = exp([e]x) R, in world axes (small-angle: Euler differences).
Eigen::Vector3d rotation_error_W(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R);

}  // namespace strider::thoc
