// Forward kinematics and frame/point Jacobians (paper eq. 5-8), about the
// world-fixed point coinciding with the base origin (data.h).
#include <cassert>

#include "control/model/algorithms.h"
#include "control/model/spatial.h"

namespace strider::model {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

}  // namespace

void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  assert(q.size() == model.nq && u.size() == model.nv);
  data.q = q;
  data.u = u;
  const Eigen::Vector3d p_WB = q.head<3>();

  // Base: S_base = 1 (6x6) about p_WB, so V_B = [w_WB_W; v_WB_W]; its bias
  // acceleration about the fixed point is d/dt(v_B + w x (O - p_B)) = -w x v_B.
  Eigen::Isometry3d& X_WB = data.X_WBody[0];
  X_WB.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  X_WB.translation() = p_WB;
  data.V[0] = u.head<6>();
  data.a_bias[0].head<3>().setZero();
  data.a_bias[0].tail<3>() = u.segment<3>(3).cross(u.head<3>());

  // Revolute joints: S = [a; r x a] for axis a through r (relative to p_WB);
  // V_i = V_p + S qdot, a_bias_i = a_bias_p + V_i x S qdot (Featherstone 5.14).
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const int p = b.parent;
    const double q_j = q[7 + b.joint_index];
    const double qd_j = u[6 + b.joint_index];
    const Eigen::Isometry3d X_WJ = data.X_WBody[p] * b.X_PJ;
    data.X_WBody[i] = X_WJ * Eigen::AngleAxisd(q_j, b.axis_J);
    const Eigen::Vector3d a_W = X_WJ.linear() * b.axis_J;
    const Eigen::Vector3d r_W = data.X_WBody[i].translation() - p_WB;
    data.S[i].head<3>() = a_W;
    data.S[i].tail<3>() = r_W.cross(a_W);
    data.V[i] = data.V[p] + data.S[i] * qd_j;
    data.c_J[i] = cross_motion(data.V[i], data.S[i]) * qd_j;
    data.a_bias[i] = data.a_bias[p] + data.c_J[i];
  }

  // Per-body derived quantities: origin velocities, world CoM and inertia.
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const Eigen::Isometry3d& X = data.X_WBody[i];
    const Eigen::Vector3d r_W = X.translation() - p_WB;
    data.w_W[i] = data.V[i].head<3>();
    data.v_W[i] = data.V[i].tail<3>() + data.w_W[i].cross(r_W);
    data.r_com_W[i] = X.linear() * b.com_B + r_W;
    data.I_com_W[i] = X.linear() * b.I_com_B * X.linear().transpose();
  }
}

Eigen::Isometry3d frame_pose(const Model& model, const Data& data, int frame_id) {
  const Frame& f = model.frames[frame_id];
  return data.X_WBody[f.body] * f.X_BF;
}

void point_jacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_W,
                    Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 6 && J.cols() == model.nv);
  const Eigen::Vector3d r = p_W - data.X_WBody[0].translation();
  // Base columns (eq. 5): w = w_B, v = v_B + w x r.
  J.setZero();
  J.block<3, 3>(0, 0).setIdentity();
  J.block<3, 3>(3, 0) = -skew(r);
  J.block<3, 3>(3, 3).setIdentity();
  // Joint columns along the path to the base: [a; S_lin + a x r].
  for (int i = body; i > 0; i = model.bodies[i].parent) {
    const int col = 6 + model.bodies[i].joint_index;
    const Vector6d& S = data.S[i];
    J.block<3, 1>(0, col) = S.head<3>();
    J.block<3, 1>(3, col) = S.tail<3>() + S.head<3>().cross(r);
  }
}

Eigen::Matrix<double, 6, 1> point_jdot_u(const Model&, const Data& data, int body, const Eigen::Vector3d& p_W) {
  // Classical acceleration of a body point from the spatial one: a = A_lin + A_ang x r + w x v.
  const Eigen::Vector3d r = p_W - data.X_WBody[0].translation();
  const Vector6d& A = data.a_bias[body];
  const Eigen::Vector3d w = data.V[body].head<3>();
  const Eigen::Vector3d v = data.V[body].tail<3>() + w.cross(r);
  Vector6d out;
  out.head<3>() = A.head<3>();
  out.tail<3>() = A.tail<3>() + A.head<3>().cross(r) + w.cross(v);
  return out;
}

void frame_jacobian(const Model& model, const Data& data, int frame_id, Eigen::Ref<Eigen::MatrixXd> J) {
  const Frame& f = model.frames[frame_id];
  point_jacobian(model, data, f.body, data.X_WBody[f.body] * f.X_BF.translation(), J);
}

Eigen::Matrix<double, 6, 1> frame_jdot_u(const Model& model, const Data& data, int frame_id) {
  const Frame& f = model.frames[frame_id];
  return point_jdot_u(model, data, f.body, data.X_WBody[f.body] * f.X_BF.translation());
}

void contact_jacobian(const Model& model, const Data& data, int frame_id, Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 4 && J.cols() == model.nv);
  // Rows [w_z; v_x; v_y; v_z] of the frame Jacobian, built without a 6 x nv temporary.
  const Frame& f = model.frames[frame_id];
  const Eigen::Vector3d r = data.X_WBody[f.body] * f.X_BF.translation() - data.X_WBody[0].translation();
  J.setZero();
  J(0, 2) = 1.0;
  J.block<3, 3>(1, 0) = -skew(r);
  J.block<3, 3>(1, 3).setIdentity();
  for (int i = f.body; i > 0; i = model.bodies[i].parent) {
    const int col = 6 + model.bodies[i].joint_index;
    const Vector6d& S = data.S[i];
    J(0, col) = S[2];
    J.block<3, 1>(1, col) = S.tail<3>() + S.head<3>().cross(r);
  }
}

Eigen::Vector4d contact_jdot_u(const Model& model, const Data& data, int frame_id) {
  const Vector6d a = frame_jdot_u(model, data, frame_id);
  return Eigen::Vector4d(a[2], a[3], a[4], a[5]);
}

}  // namespace strider::model
