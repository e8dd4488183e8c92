#include "control/mpc/srb_model.h"

#include <cmath>

namespace strider::mpc {

Eigen::Matrix3d euler_rate_from_angular_velocity(double pitch_rad, double yaw_rad) {
  // Inverse of R_rw (eq. 4): w = R_rw * [roll_dot, pitch_dot, yaw_dot] for ZYX angles.
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  double cp = std::cos(pitch_rad);
  const double sp = std::sin(pitch_rad);
  constexpr double kMinCos = 1e-3;  // gimbal lock guard (|pitch| > 89.9 deg)
  if (std::abs(cp) < kMinCos) cp = cp < 0 ? -kMinCos : kMinCos;
  Eigen::Matrix3d E_inv;
  E_inv << cy / cp, sy / cp, 0.0,
           -sy, cy, 0.0,
           sp * cy / cp, sp * sy / cp, 1.0;
  return E_inv;
}

Eigen::Matrix3d inertia_world(const Eigen::Vector3d& inertia_diag_B_kgm2, double yaw_rad) {
  const Eigen::Matrix3d R_WY = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return R_WY * inertia_diag_B_kgm2.asDiagonal() * R_WY.transpose();
}

void srb_continuous(const MpcSettings& s, double pitch_rad, double yaw_rad,
                    const Eigen::Vector3d r_BF_W[2], const bool stance[2], StateMatrix& A_c,
                    InputMatrix& B_c) {
  A_c.setZero();
  B_c.setZero();
  // Kinematics: rpy_dot = E^-1 w, p_dot = v, v_dot gets -g along z (the 13th state).
  A_c.block<3, 3>(0, 6) = euler_rate_from_angular_velocity(pitch_rad, yaw_rad);
  A_c.block<3, 3>(3, 9).setIdentity();
  A_c(11, 12) = -1.0;

  // Eq. 11: I_W w_dot = sum(tau_i e_z + r_i x f_i), m v_dot = sum f_i - m g.
  const Eigen::Matrix3d I_W_inv =
      inertia_world(s.inertia_diag_B_kgm2.cwiseInverse(), yaw_rad);  // R D^-1 R' = (R D R')^-1
  for (int i = 0; i < 2; ++i) {
    if (!stance[i]) continue;
    const int c = kFootInputDim * i;
    Eigen::Matrix3d r_cross;
    r_cross << 0.0, -r_BF_W[i].z(), r_BF_W[i].y(),
               r_BF_W[i].z(), 0.0, -r_BF_W[i].x(),
               -r_BF_W[i].y(), r_BF_W[i].x(), 0.0;
    B_c.block<3, 1>(6, c) = I_W_inv.col(2);
    B_c.block<3, 3>(6, c + 1) = I_W_inv * r_cross;
    B_c.block<3, 3>(9, c + 1) = Eigen::Matrix3d::Identity() / s.mass_kg;
  }
}

void srb_discretize(const StateMatrix& A_c, const InputMatrix& B_c, double dt_s, StateMatrix& A,
                    InputMatrix& B) {
  const StateMatrix A2 = A_c * A_c;
  A = StateMatrix::Identity() + A_c * dt_s + A2 * (0.5 * dt_s * dt_s);
  const StateMatrix S = StateMatrix::Identity() * dt_s + A_c * (0.5 * dt_s * dt_s) +
                        A2 * (dt_s * dt_s * dt_s / 6.0);
  B.noalias() = S * B_c;
}

}  // namespace strider::mpc
