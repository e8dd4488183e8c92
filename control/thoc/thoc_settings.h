#pragma once
// Settings of the task-hierarchical whole-body controller (paper section 5.3,
// gains from section 6 unless docs/thoc.md says otherwise). Units SI.
#include <Eigen/Core>

namespace strider::thoc {

struct ThocSettings {
  /// Base posture PD (eq. 24), roll/pitch/yaw. Section 6: Kp = 20 diag(3,3,1), Kd = 2 diag(3,3,1);
  /// yaw raised to the roll/pitch values (SIL: yaw wandered 0.6 rad at 0.5 m/s with 20/2, docs/controller.md).
  Eigen::Vector3d kp_posture{60.0, 60.0, 60.0};    ///< 1/s^2
  Eigen::Vector3d kd_posture{6.0, 6.0, 6.0};       ///< 1/s
  /// Base height PD (eq. 24): section 6 Kp = 300, Kd = 30.
  double kp_height = 300.0;                        ///< 1/s^2
  double kd_height = 30.0;                         ///< 1/s
  /// Swing-foot PD (eq. 26) for [x, y, z, yaw]; section 6 gives 5 diag(1,1,1,7) and
  /// 0.5 diag(1,1,1,7) (too soft for our leg, see docs/thoc.md), default stiffer.
  Eigen::Vector4d kp_swing{900.0, 900.0, 900.0, 300.0};  ///< 1/s^2
  Eigen::Vector4d kd_swing{60.0, 60.0, 60.0, 30.0};      ///< 1/s
  /// false: the swing foot's yaw row is part of the swing-foot level (eq. 26-27, above the base
  /// yaw). true: it joins the base yaw row's level instead, so the swing hip yaw may trade foot
  /// yaw for base yaw (the swing leg as a reaction wheel: in single support the stance foot's yaw
  /// moment, eq. 14c, is the base's only other yaw authority). docs/controller.md, session 15.
  bool swing_yaw_with_base_yaw = false;

  /// Contact wrench limits on f_mpc + delta_f (eq. 31d, same cone as eq. 14).
  double mu = 0.6;
  double fore_aft_mu_scale = 1.0;  ///< |f_x| <= scale mu f_z, as MpcSettings::fore_aft_mu_scale
  double fz_min_N = 0.0;
  double fz_max_N = 600.0;
  double l_toe_m = 0.12;
  double l_heel_m = 0.08;

  /// Fraction of the URDF effort limit used as the torque bound of eq. 31c, (0, 1].
  double torque_limit_fraction = 1.0;
  /// Tikhonov weight added to every level (keeps each level's Hessian PD), >= 0.
  double regularization = 1e-8;
};

/// Throws std::invalid_argument naming the field when a value is out of range.
void validate(const ThocSettings& s);

}  // namespace strider::thoc
