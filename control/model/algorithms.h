#pragma once
// Whole-body kinematics and dynamics over (Model, Data). All functions are
// allocation-free and real-time safe once Data is constructed from the Model
// (they never throw; inputs of the wrong size are a programming error, checked
// by assert in debug builds). Jacobian rows are [angular (3); linear (3)],
// world-aligned (paper eq. 5). Coordinates q, u: see model.h. Index ranges of
// the eq. 10 split: see split.h.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/model/data.h"
#include "control/model/model.h"

namespace strider::model {

/// Body poses, velocities and velocity-product accelerations. Results in data.X_WBody,
/// data.w_W, data.v_W (and data.V, S, c_J, a_bias, r_com_W, I_com_W). q: nq, u: nv.
void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u);

/// Joint-space mass matrix (CRBA), nv x nv, symmetric PD (eq. 9). Result in data.M. Needs forward_kinematics.
void crba(const Model& model, Data& data);

/// Nonlinear term h(q,u): Coriolis, centrifugal and gravity (RNEA with udot = 0). Result in data.h.
void nonlinear_effects(const Model& model, Data& data);

/// Inverse dynamics M udot + h (RNEA), nv. Result in data.tau (rows 0..5: base wrench
/// [moment about p_WB; force], world axes, that would be needed). Needs forward_kinematics.
void rnea(const Model& model, Data& data, const Eigen::VectorXd& udot);

/// Centre of mass p_WCoM (data.p_WCoM) and its Jacobian (data.J_com, 3 x nv). Needs forward_kinematics.
void center_of_mass(const Model& model, Data& data);

/// Everything the controller needs each tick: FK, M, h, CoM (the "full dynamics update").
void compute_all(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& u);

/// Pose of frame F in W. Needs forward_kinematics.
Eigen::Isometry3d frame_pose(const Model& model, const Data& data, int frame_id);

/// 6 x nv Jacobian of frame F, world-aligned: [w_WF_W; v_WF_W] = J u (eq. 5, 7, 8).
void frame_jacobian(const Model& model, const Data& data, int frame_id, Eigen::Ref<Eigen::MatrixXd> J);

/// Jdot u of frame F (6, world-aligned classical acceleration bias: a_F = J udot + Jdot u).
Eigen::Matrix<double, 6, 1> frame_jdot_u(const Model& model, const Data& data, int frame_id);

/// 6 x nv Jacobian of the point p_W (world, m) moving with body `body`: [w_W; v_point_W] = J u.
void point_jacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_W,
                    Eigen::Ref<Eigen::MatrixXd> J);

/// Jdot u (6) of the point p_W moving with body `body` (classical acceleration bias).
Eigen::Matrix<double, 6, 1> point_jdot_u(const Model& model, const Data& data, int body, const Eigen::Vector3d& p_W);

/// 4 x nv strip-foot contact Jacobian (eq. 8-9) of frame F: rows [w_z; v_x; v_y; v_z]
/// (world), dual to f_c = [tau_yaw, f_x, f_y, f_z]. Use frame "<side>_ankle_pitch" (docs/model.md).
void contact_jacobian(const Model& model, const Data& data, int frame_id, Eigen::Ref<Eigen::MatrixXd> J);

/// Jdot u (4) matching contact_jacobian: [alpha_z; a_x; a_y; a_z] bias.
Eigen::Vector4d contact_jdot_u(const Model& model, const Data& data, int frame_id);

}  // namespace strider::model
