#pragma once
// Test helpers: ZYX Euler angles <-> rotation matrices, written independently of the MPC code.
#include <Eigen/Dense>
#include <cmath>

namespace strider::mpc::test_util {

/// R_WB = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d rot_zyx(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// ZYX angles [roll, pitch, yaw] of a rotation (pitch in (-pi/2, pi/2)).
inline Eigen::Vector3d zyx_of(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), -std::asin(R(2, 0)), std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace strider::mpc::test_util
