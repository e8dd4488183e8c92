// Mass matrix (CRBA), inverse dynamics and nonlinear effects (RNEA): paper
// eq. 9, M udot + h = S^T tau + J_c^T f_c. Spatial quantities about p_WB (data.h).
#include <cassert>

#include "control/model/algorithms.h"
#include "control/model/composite.h"
#include "control/model/spatial.h"

namespace strider::model {
namespace {

// Composite inertia of subtree i times a motion vector [a; b] about p_WB:
// [I_sub a + mc x b; m b + a x mc].
Vector6d composite_times(const Data& data, int i, const Vector6d& S) {
  Vector6d F;
  F.head<3>() = data.I_sub[i] * S.head<3>() + data.mc_sub[i].cross(S.tail<3>());
  F.tail<3>() = data.m_sub[i] * S.tail<3>() + S.head<3>().cross(data.mc_sub[i]);
  return F;
}

// RNEA (Featherstone table 5.1) with gravity as a fictitious base acceleration.
// udot == nullptr means udot = 0. Generalized forces go to `out` (nv).
void rnea_impl(const Model& model, Data& data, const Eigen::VectorXd* udot, Eigen::VectorXd& out) {
  const std::size_t n = model.bodies.size();
  // Forward pass: accelerations and body forces f = I A + V x* I V.
  data.A[0] = data.a_bias[0];
  if (udot) data.A[0] += udot->head<6>();
  data.A[0].tail<3>() -= model.gravity_W;
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    if (i > 0) {
      data.A[i] = data.A[b.parent] + data.c_J[i];
      if (udot) data.A[i] += data.S[i] * (*udot)[6 + b.joint_index];
    }
    const Vector6d IV = inertia_times(b.mass, data.r_com_W[i], data.I_com_W[i], data.V[i]);
    data.f[i] = inertia_times(b.mass, data.r_com_W[i], data.I_com_W[i], data.A[i]) + cross_force(data.V[i], IV);
  }
  // Backward pass: joint torques tau = S . f, forces passed to the parent.
  for (std::size_t i = n - 1; i > 0; --i) {
    const Body& b = model.bodies[i];
    out[6 + b.joint_index] = data.S[i].dot(data.f[i]);
    data.f[b.parent] += data.f[i];
  }
  out.head<6>() = data.f[0];  // S_base = 1 about p_WB: base wrench [moment about p_WB; force]
}

}  // namespace

void crba(const Model& model, Data& data) {
  accumulate_subtrees(model, data);
  Eigen::MatrixXd& M = data.M;
  M.setZero();
  // Base block: the whole robot's composite inertia about p_WB.
  M.block<3, 3>(0, 0) = 0.5 * (data.I_sub[0] + data.I_sub[0].transpose());  // exactly symmetric
  M.block<3, 3>(3, 3) = data.m_sub[0] * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d& mc = data.mc_sub[0];
  Eigen::Matrix3d mc_x;
  mc_x << 0.0, -mc.z(), mc.y(), mc.z(), 0.0, -mc.x(), -mc.y(), mc.x(), 0.0;
  M.block<3, 3>(0, 3) = mc_x;
  M.block<3, 3>(3, 0) = mc_x.transpose();
  // Joint rows: F = I_c S_i; M_ik = S_k . F for every ancestor k, base columns F^T.
  for (std::size_t i = model.bodies.size() - 1; i > 0; --i) {
    const int ci = 6 + model.bodies[i].joint_index;
    const Vector6d F = composite_times(data, static_cast<int>(i), data.S[i]);
    M(ci, ci) = data.S[i].dot(F);
    for (int k = model.bodies[i].parent; k > 0; k = model.bodies[k].parent) {
      const int ck = 6 + model.bodies[k].joint_index;
      M(ci, ck) = M(ck, ci) = data.S[k].dot(F);
    }
    M.block<1, 6>(ci, 0) = F.transpose();
    M.block<6, 1>(0, ci) = F;
  }
}

void nonlinear_effects(const Model& model, Data& data) { rnea_impl(model, data, nullptr, data.h); }

void rnea(const Model& model, Data& data, const Eigen::VectorXd& udot) {
  assert(udot.size() == model.nv);
  rnea_impl(model, data, &udot, data.tau);
}

void compute_all(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  forward_kinematics(model, data, q, u);
  crba(model, data);
  nonlinear_effects(model, data);
  center_of_mass(model, data);
}

}  // namespace strider::model
