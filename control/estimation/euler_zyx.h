#pragma once
// ZYX (yaw-pitch-roll) Euler angles, the paper's attitude coordinates (eq. 1-4):
// R_WB = Rz(yaw) Ry(pitch) Rx(roll). Real-time safe.
#include <Eigen/Core>

namespace strider::estimation {

/// [roll, pitch, yaw] in rad of R_WB; pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi].
Eigen::Vector3d euler_zyx_from_rotation(const Eigen::Matrix3d& R_WB);

/// R_WB = Rz(rpy[2]) Ry(rpy[1]) Rx(rpy[0]) for rpy = [roll, pitch, yaw] in rad.
Eigen::Matrix3d rotation_from_euler_zyx(const Eigen::Vector3d& rpy_rad);

}  // namespace strider::estimation
