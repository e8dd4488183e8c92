#pragma once
// One IMU sample as the driver reports it (1 kHz). IMU frame = base frame B.
#include <Eigen/Geometry>

namespace strider::estimation {

/// Raw IMU measurement; the estimator corrects biases, the driver only converts units.
struct ImuSample {
  Eigen::Quaterniond quat_WB{1.0, 0.0, 0.0, 0.0};     ///< IMU's own orientation of B in W (noisy, slow yaw drift)
  Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();  ///< angular rate of B in W, in B, rad/s (with bias)
  Eigen::Vector3d f_B_mps2 = Eigen::Vector3d::Zero();      ///< specific force a - g, in B, m/s^2 (with bias)
};

}  // namespace strider::estimation
