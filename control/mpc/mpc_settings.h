#pragma once
// Settings of the single-rigid-body MPC (paper section 5.1, defaults from section 6).
// Plain struct; loaded from YAML by the integration layer. Units SI.
#include <Eigen/Dense>

namespace strider::mpc {

/// State dimension: [rpy (3, ZYX Euler), p_WB (3), w_WB_W (3), v_WB_W (3), g (1)].
inline constexpr int kStateDim = 13;
/// Input dimension: [tau_yaw, f_x, f_y, f_z] of the left foot, then the right foot (world frame).
inline constexpr int kInputDim = 8;
/// Inputs per foot: [tau_yaw_Nm, f_x_N, f_y_N, f_z_N].
inline constexpr int kFootInputDim = 4;
/// Largest prediction / control horizon the class accepts (steps).
inline constexpr int kMaxHorizon = 20;

using StateVector = Eigen::Matrix<double, kStateDim, 1>;
using InputVector = Eigen::Matrix<double, kInputDim, 1>;

struct MpcSettings {
  /// Discretisation step and MPC period (s); the paper runs at 100 Hz. > 0.
  double dt_s = 0.01;
  /// Prediction horizon N_p (steps), 1..kMaxHorizon. Section 6: 3.
  int horizon_prediction = 3;
  /// Control horizon N_c (moves), 1..N_p; moves after N_c are held at the last move. Section 6: 1.
  int horizon_control = 1;

  /// Mass carried by the feet (kg). Default: whole robot, 45 kg (base 31 + legs 14), because the
  /// stance feet must support the total weight; the SRB only neglects the legs' motion.
  double mass_kg = 45.0;
  /// Rotational inertia about the CoM in the yaw-aligned body frame (kg m^2). Default: the
  /// composite inertia of config/robot/strider.urdf with straight legs (base box + legs).
  Eigen::Vector3d inertia_diag_B_kgm2{2.767, 2.534, 0.887};
  /// Gravity magnitude (m/s^2), the value of the 13th state.
  double gravity_mps2 = 9.81;

  /// State weights Q (13, diagonal), section 6. Order as the state.
  Eigen::Matrix<double, kStateDim, 1> q_diag =
      (Eigen::Matrix<double, kStateDim, 1>() << 3e6, 3e6, 1e7, 0, 0, 1e9, 1e3, 1e3, 1e4, 0, 0, 1e6, 0)
          .finished();
  /// Input weights R (8, diagonal) per control move, section 6: 0.1 I. >= 0 (H stays PD via Q only if > 0).
  InputVector r_diag = InputVector::Constant(0.1);
  /// Input-cost reference. false: ||u||_R as printed in eq. 13a. true (default): ||u - u_w||_R
  /// with u_w the weight m g shared equally by the feet in stance at that move, so the input
  /// cost does not pull the normal force below the weight (with eq. 13a's ||u||_R a short
  /// horizon sags in height; the paper reports 0.73 m of 0.75 m for its LMPC).
  bool r_about_weight_share = true;

  /// Friction coefficient mu (eq. 14b-c), > 0.
  double mu = 0.6;
  /// Fore-aft pyramid scale: |f_x| <= fore_aft_mu_scale mu f_z (W x), the lateral and yaw rows
  /// keep mu; > 0, 1: the square pyramid of eq. 14b. A rectangle inside the ground's cone of
  /// coefficient mu_g needs mu^2 (1 + scale^2) <= mu_g^2 (its corner), whatever the heading.
  double fore_aft_mu_scale = 1.0;
  /// Normal force bounds (N), eq. 14a: 0 <= f_z <= fz_max.
  double fz_min_N = 0.0;
  double fz_max_N = 600.0;
  /// Strip foot: ankle projection to toe / heel contact (m), eq. 14c. > 0.
  double l_toe_m = 0.12;
  double l_heel_m = 0.08;
};

/// Throws std::invalid_argument naming the field and the expected range if settings are invalid.
void validate(const MpcSettings& s);

}  // namespace strider::mpc
