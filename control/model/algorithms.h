#pragma once
// Whole-body kinematics and dynamics over (Model, Data). All functions are
// allocation-free and real-time safe once Data is constructed from the Model.
// Jacobian rows are [angular (3); linear (3)], world-aligned (paper eq. 5).
#include "control/model/data.h"
#include "control/model/model.h"

namespace strider::model {

/// Body poses and spatial velocities. Results in data.X_WBody, data.w_W, data.v_W.
void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u);

/// Joint-space mass matrix (CRBA), nv x nv, symmetric PD. Result in data.M. Needs forward_kinematics.
void crba(const Model& model, Data& data);

/// Nonlinear term h(q,u): Coriolis, centrifugal and gravity (RNEA with udot = 0). Result in data.h.
void nonlinear_effects(const Model& model, Data& data);

/// Inverse dynamics M udot + h (RNEA). Result in data.tau.
void rnea(const Model& model, Data& data, const Eigen::VectorXd& udot);

/// Centre of mass p_WCoM (data.p_WCoM) and its Jacobian (data.J_com, 3 x nv).
void center_of_mass(const Model& model, Data& data);

/// Everything the controller needs each tick: FK, M, h, CoM (the "full dynamics update").
void compute_all(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u);

/// Pose of frame F in W. Needs forward_kinematics.
Eigen::Isometry3d frame_pose(const Model& model, const Data& data, int frame_id);

/// 6 x nv Jacobian of frame F, world-aligned: [w_WF_W; v_WF_W] = J u (eq. 5, 7, 8).
void frame_jacobian(const Model& model, const Data& data, int frame_id, Eigen::Ref<Eigen::MatrixXd> J);

/// Jdot u of frame F (6, world-aligned classical acceleration bias: a_F = J udot + Jdot u).
Eigen::Matrix<double, 6, 1> frame_jdot_u(const Model& model, const Data& data, int frame_id);

}  // namespace strider::model
