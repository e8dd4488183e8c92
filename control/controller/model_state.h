#pragma once
// The controller model's coordinates (control/model/model.h) from an estimate:
// q = [p_WB, quat_WB (w, x, y, z), q_a], u = [w_WB_W, v_WB_W, qdot_a]. Real-time safe.
#include <Eigen/Core>

#include "control/controller/stage_types.h"

namespace strider::controller {

/// Writes q (nq = 7 + 8) and u (nv = 6 + 8), which must already have those sizes.
inline void model_state_from_estimate(const EstimatedState& est, Eigen::VectorXd& q, Eigen::VectorXd& u) {
  const estimation::BaseState& b = est.base;
  q.head<3>() = b.p_WB;
  q[3] = b.quat_WB.w();
  q[4] = b.quat_WB.x();
  q[5] = b.quat_WB.y();
  q[6] = b.quat_WB.z();
  q.tail(kNumJoints) = est.q_rad;
  u.head<3>() = b.w_WB_W;
  u.segment<3>(3) = b.v_WB_W;
  u.tail(kNumJoints) = est.qd_rad_s;
}

}  // namespace strider::controller
