#include "control/model/configuration.h"

#include <cassert>
#include <algorithm>
#include <cmath>

namespace strider::model {

void integrate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& u, double dt,
               Eigen::VectorXd& q_out) {
  assert(q.size() == model.nq && u.size() == model.nv && q_out.size() == model.nq);
  const Eigen::Quaterniond quat_WB(q[3], q[4], q[5], q[6]);
  // World-frame angular velocity: left-multiply by the exponential of w dt.
  const Eigen::Vector3d theta = u.head<3>() * dt;
  const double angle = theta.norm();
  const Eigen::Quaterniond dquat =
      angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle)) : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond next = (dquat * quat_WB).normalized();
  q_out.head<3>() = q.head<3>() + u.segment<3>(3) * dt;
  q_out[3] = next.w();
  q_out[4] = next.x();
  q_out[5] = next.y();
  q_out[6] = next.z();
  q_out.tail(model.n_a) = q.tail(model.n_a) + u.tail(model.n_a) * dt;
}

Eigen::Matrix3d base_rotation(const Eigen::VectorXd& q) {
  return Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
}

Eigen::Vector3d euler_zyx(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = sin y cos p, R(0,0) = cos y cos p.
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw);
}

Eigen::Matrix3d euler_rates_to_omega_W(const Eigen::Vector3d& rpy) {
  // Columns: roll axis Rz Ry e_x, pitch axis Rz e_y, yaw axis e_z (eq. 4).
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]), cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  Eigen::Matrix3d R_rw;
  R_rw << cy * cp, -sy, 0.0,
          sy * cp, cy, 0.0,
          -sp, 0.0, 1.0;
  return R_rw;
}

}  // namespace strider::model
