#pragma once
// Contact-wrench constraints of one strip foot, f = [tau_yaw_Nm, f_x_N, f_y_N, f_z_N] in W:
// friction pyramid (eq. 14b; the fore-aft bound optionally scaled: MpcSettings::fore_aft_mu_scale)
// and the yaw-moment cone (eq. 14c) as 8 one-sided rows l <= C f <= u; the normal-force bounds of
// eq. 14a are variable bounds. Eq. 14b-c hold in the foot's frame (x along the strip, toe ahead):
// the rows take the foot's yaw about W z and rotate the world tangential force into it. The paper
// walks along W x, where the two frames agree; a turned robot's foot does not. Real-time safe.
#include <Eigen/Dense>

#include "control/mpc/mpc_settings.h"

namespace strider::mpc {

/// Number of rows add_strip_foot_cone_rows writes per foot.
inline constexpr int kConeRowsPerFoot = 8;

/// Writes the 8 rows of eq. 14b-c for the wrench (in W) of a foot at yaw yaw_WF_rad, at columns
/// [col, col+4), into C rows [row, row+8) and the matching l, u entries (other columns of those
/// rows are left untouched).
void add_strip_foot_cone_rows(const MpcSettings& s, double yaw_WF_rad, int row, int col, Eigen::Ref<Eigen::MatrixXd> C,
                              Eigen::Ref<Eigen::VectorXd> l, Eigen::Ref<Eigen::VectorXd> u);

/// Largest signed residual (N) of eq. 14a-c at the foot wrench f (in W) of a foot at yaw
/// yaw_WF_rad: max over rows of value - bound. <= 0 when all hold (then minus it is the smallest
/// slack), > 0 is the worst violation.
double strip_foot_cone_residual(const MpcSettings& s, const Eigen::Vector4d& f, double yaw_WF_rad);

}  // namespace strider::mpc
