#pragma once
// Linear single-rigid-body (SRB) model of the floating base, eq. 11-12.
//
// State x = [rpy (ZYX Euler: R_WB = Rz(yaw) Ry(pitch) Rx(roll)), p_WB_W, w_WB_W, v_WB_W, g] (13),
// input u = [tau_yaw_L, f_L (3), tau_yaw_R, f_R (3)] (8), all in world W. Linearised about
// the current pitch/yaw (Euler-rate map, inverse of R_rw of eq. 4; inertia rotated to W by yaw
// only) and the foot positions relative to the CoM ([p_Bc]x of eq. 11); w x Iw is neglected.
// All functions are real-time safe (fixed-size Eigen, no allocation).
#include <Eigen/Dense>

#include "control/mpc/mpc_settings.h"

namespace strider::mpc {

using StateMatrix = Eigen::Matrix<double, kStateDim, kStateDim>;
using InputMatrix = Eigen::Matrix<double, kStateDim, kInputDim>;

/// Maps w_WB_W to ZYX Euler-angle rates (inverse of R_rw, eq. 4). |cos(pitch)| is floored at 1e-3.
Eigen::Matrix3d euler_rate_from_angular_velocity(double pitch_rad, double yaw_rad);

/// Rotational inertia in W: Rz(yaw) diag(I_B) Rz(yaw)^T (kg m^2).
Eigen::Matrix3d inertia_world(const Eigen::Vector3d& inertia_diag_B_kgm2, double yaw_rad);

/// Continuous-time SRB dynamics x_dot = A_c x + B_c u. r_BF_W[i] = foot i minus CoM, in W (m).
/// stance[i] false zeroes foot i's input columns (a swing foot exerts no wrench).
void srb_continuous(const MpcSettings& s, double pitch_rad, double yaw_rad,
                    const Eigen::Vector3d r_BF_W[2], const bool stance[2], StateMatrix& A_c,
                    InputMatrix& B_c);

/// Zero-order-hold discretisation (eq. 12). A_c is nilpotent (A_c^3 = 0), so the truncated
/// series A = I + A_c dt + A_c^2 dt^2/2, B = (I dt + A_c dt^2/2 + A_c^2 dt^3/6) B_c is exact; its
/// first-order part is the paper's forward-Euler A_k, B_k.
void srb_discretize(const StateMatrix& A_c, const InputMatrix& B_c, double dt_s, StateMatrix& A,
                    InputMatrix& B);

}  // namespace strider::mpc
