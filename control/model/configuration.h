#pragma once
// Operations on the configuration manifold q = [p_WB, quat_WB (w,x,y,z), q_a]
// (model.h) and the paper's Euler-angle view of the base orientation (eq. 1-4).
// All functions are allocation-free and real-time safe.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/model/model.h"

namespace strider::model {

/// q_out = q (+) u dt: p += v_WB_W dt, R_WB <- exp([w_WB_W] dt) R_WB, q_a += qdot_a dt.
/// q_out may alias q. Sizes nq, nv, nq.
void integrate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& u, double dt,
               Eigen::VectorXd& q_out);

/// Base orientation from q (normalized quaternion -> rotation matrix R_WB).
Eigen::Matrix3d base_rotation(const Eigen::VectorXd& q);

/// Z-Y-X Euler angles [roll, pitch, yaw] (rad) of R_WB = Rz(yaw) Ry(pitch) Rx(roll); pitch in [-pi/2, pi/2].
Eigen::Vector3d euler_zyx(const Eigen::Matrix3d& R_WB);

/// Paper eq. 4 R_rw: w_WB_W = R_rw(euler) * d/dt [roll, pitch, yaw]. Singular at pitch = +-pi/2.
Eigen::Matrix3d euler_rates_to_omega_W(const Eigen::Vector3d& euler_rpy);

}  // namespace strider::model
