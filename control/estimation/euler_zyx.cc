#include "control/estimation/euler_zyx.h"

#include <Eigen/Geometry>

#include <cmath>

namespace strider::estimation {

Eigen::Vector3d euler_zyx_from_rotation(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = sin y cos p, R(0,0) = cos y cos p. Clamp guards |R(2,0)| > 1 by rounding.
  const double sp = std::fmax(-1.0, std::fmin(1.0, -R(2, 0)));
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(sp), std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Matrix3d rotation_from_euler_zyx(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace strider::estimation
