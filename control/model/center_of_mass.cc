// Centre of mass and its Jacobian (used by the base/CoM tasks and to check h's gravity part).
#include "control/model/algorithms.h"
#include "control/model/composite.h"

namespace strider::model {

void center_of_mass(const Model& model, Data& data) {
  accumulate_subtrees(model, data);
  const double m = data.m_sub[0];
  const Eigen::Vector3d r_c = data.mc_sub[0] / m;  // CoM minus p_WB
  data.p_WCoM = data.X_WBody[0].translation() + r_c;
  // Base columns: v_com = v_B + w x r_c.
  data.J_com.setZero();
  data.J_com.block<3, 3>(0, 0) << 0.0, r_c.z(), -r_c.y(), -r_c.z(), 0.0, r_c.x(), r_c.y(), -r_c.x(), 0.0;
  data.J_com.block<3, 3>(0, 3).setIdentity();
  // Joint columns: the subtree's CoM moves with S_lin + a x r_sub, weighted m_sub / m.
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const Vector6d& S = data.S[i];
    data.J_com.col(6 + model.bodies[i].joint_index) =
        (data.m_sub[i] * S.tail<3>() + S.head<3>().cross(data.mc_sub[i])) / m;
  }
}

}  // namespace strider::model
