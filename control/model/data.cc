#include "control/model/data.h"

namespace strider::model {

Data::Data(const Model& model)
    : q(Eigen::VectorXd::Zero(model.nq)),
      u(Eigen::VectorXd::Zero(model.nv)),
      X_WBody(model.bodies.size(), Eigen::Isometry3d::Identity()),
      w_W(model.bodies.size(), Eigen::Vector3d::Zero()),
      v_W(model.bodies.size(), Eigen::Vector3d::Zero()),
      V(model.bodies.size(), Vector6d::Zero()),
      S(model.bodies.size(), Vector6d::Zero()),
      c_J(model.bodies.size(), Vector6d::Zero()),
      a_bias(model.bodies.size(), Vector6d::Zero()),
      r_com_W(model.bodies.size(), Eigen::Vector3d::Zero()),
      I_com_W(model.bodies.size(), Eigen::Matrix3d::Zero()),
      M(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      h(Eigen::VectorXd::Zero(model.nv)),
      tau(Eigen::VectorXd::Zero(model.nv)),
      J_com(Eigen::MatrixXd::Zero(3, model.nv)),
      A(model.bodies.size(), Vector6d::Zero()),
      f(model.bodies.size(), Vector6d::Zero()),
      m_sub(model.bodies.size(), 0.0),
      mc_sub(model.bodies.size(), Eigen::Vector3d::Zero()),
      I_sub(model.bodies.size(), Eigen::Matrix3d::Zero()) {
  q[3] = 1.0;  // identity base orientation (w, x, y, z)
}

}  // namespace strider::model
