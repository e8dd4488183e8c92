#pragma once
// Preallocated workspace of the whole-body algorithms (STYLE.md 1-2): every
// intermediate and result lives here, sized once from the Model. Construction
// allocates; the algorithms in algorithms.h never do.
//
// Spatial vectors (6) are [angular; linear], world-aligned, and taken about the
// world-fixed point that coincides with the base origin p_WB at the current
// instant (Featherstone's algebra about a fixed point; choosing p_WB keeps the
// numbers well conditioned wherever the robot walks). Per-body arrays are
// indexed like Model::bodies.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "control/model/model.h"

namespace strider::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct Data {
  explicit Data(const Model& model);

  // ---- inputs, copied by forward_kinematics ----
  Eigen::VectorXd q;                            ///< nq, see model.h
  Eigen::VectorXd u;                            ///< nv, see model.h

  // ---- kinematics (producer: forward_kinematics) ----
  std::vector<Eigen::Isometry3d> X_WBody;       ///< body frame in W
  std::vector<Eigen::Vector3d> w_W;             ///< body angular velocity in W, rad/s
  std::vector<Eigen::Vector3d> v_W;             ///< velocity of the body-frame origin in W, m/s
  std::vector<Vector6d> V;                      ///< body spatial velocity (about p_WB, world-aligned)
  std::vector<Vector6d> S;                      ///< joint motion subspace of each body's revolute joint (base: unused)
  std::vector<Vector6d> c_J;                    ///< V x (S qdot): velocity-product acceleration of each joint
  std::vector<Vector6d> a_bias;                 ///< body spatial acceleration with udot = 0, no gravity
  std::vector<Eigen::Vector3d> r_com_W;         ///< body CoM minus p_WB, in W, m
  std::vector<Eigen::Matrix3d> I_com_W;         ///< body inertia about its CoM, world axes, kg m^2

  // ---- dynamics (producers: crba, nonlinear_effects, rnea) ----
  Eigen::MatrixXd M;                            ///< nv x nv mass matrix (eq. 9), symmetric PD
  Eigen::VectorXd h;                            ///< nv: Coriolis + centrifugal + gravity (eq. 9)
  Eigen::VectorXd tau;                          ///< nv: M udot + h from rnea (base rows: wrench on the base)

  // ---- centre of mass (producer: center_of_mass) ----
  Eigen::Vector3d p_WCoM = Eigen::Vector3d::Zero();  ///< whole-robot CoM in W, m
  Eigen::MatrixXd J_com;                        ///< 3 x nv: v_WCoM_W = J_com u

  // ---- scratch ----
  std::vector<Vector6d> A;                      ///< body spatial accelerations (rnea)
  std::vector<Vector6d> f;                      ///< body spatial forces (rnea), about p_WB
  std::vector<double> m_sub;                    ///< subtree mass, kg (crba, center_of_mass)
  std::vector<Eigen::Vector3d> mc_sub;          ///< subtree first moment about p_WB, kg m
  std::vector<Eigen::Matrix3d> I_sub;           ///< subtree rotational inertia about p_WB, world axes, kg m^2
};

}  // namespace strider::model
