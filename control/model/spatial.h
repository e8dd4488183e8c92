#pragma once
// Spatial-vector products (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2)
// for 6-vectors [angular; linear] about one fixed point. Header-only, real-time safe.
#include <Eigen/Core>

namespace strider::model {

/// Motion cross product V x M (crm(V) M): rate of change of motion vector M carried by velocity V.
inline Eigen::Matrix<double, 6, 1> cross_motion(const Eigen::Matrix<double, 6, 1>& V,
                                                const Eigen::Matrix<double, 6, 1>& M) {
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = V.head<3>().cross(M.head<3>());
  out.tail<3>() = V.head<3>().cross(M.tail<3>()) + V.tail<3>().cross(M.head<3>());
  return out;
}

/// Force cross product V x* F (crf(V) F): rate of change of force/momentum F carried by velocity V.
inline Eigen::Matrix<double, 6, 1> cross_force(const Eigen::Matrix<double, 6, 1>& V,
                                               const Eigen::Matrix<double, 6, 1>& F) {
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = V.head<3>().cross(F.head<3>()) + V.tail<3>().cross(F.tail<3>());
  out.tail<3>() = V.head<3>().cross(F.tail<3>());
  return out;
}

/// Spatial inertia times motion, I V, for a body of mass m, CoM at r (from the
/// reference point) and rotational inertia I_com about the CoM (same axes).
inline Eigen::Matrix<double, 6, 1> inertia_times(double m, const Eigen::Vector3d& r, const Eigen::Matrix3d& I_com,
                                                 const Eigen::Matrix<double, 6, 1>& V) {
  Eigen::Matrix<double, 6, 1> out;
  out.tail<3>() = m * (V.tail<3>() + V.head<3>().cross(r));      // linear momentum m v_com
  out.head<3>() = I_com * V.head<3>() + r.cross(out.tail<3>());  // angular momentum about the point
  return out;
}

}  // namespace strider::model
