#pragma once
// Thin adapter from the whole-body model to the estimators' plain inputs: per
// foot (0 = left "l_", 1 = right "r_") the leg kinematics p_BF_B, v_BF_B of the
// ankle-centre frame "<side>_ankle_pitch" (docs/model.md: the contact point of
// the strip foot), the eq. 10 block J_ca' (4 x 4, world-aligned, rows the leg's
// hip_yaw, hip_roll, hip_pitch, knee) and h_a (the same rows of h: the
// quasi-static tau_model of ContactForceEstimator). Construction resolves names
// and allocates the model workspace; compute() is real-time safe.
#include "control/estimation/foot_kinematics.h"
#include "control/model/data.h"
#include "control/model/model.h"

#include <Eigen/Core>

#include <array>

namespace strider::estimation {

/// Everything compute() produces for one tick.
struct LegMeasurements {
  FeetKinematics feet;                              ///< p_BF_B, v_BF_B; stance_probability untouched
  std::array<Eigen::Matrix4d, kNumFeet> J_ca_T;     ///< eq. 10 J_ca' per leg (joint rows x f_c columns)
  std::array<Eigen::Vector4d, kNumFeet> h_a_Nm;     ///< h (Coriolis, centrifugal, gravity) on the leg's joints, N m
};

class LegKinematicsAdapter {
 public:
  /// Throws std::invalid_argument naming the model file and the missing frame or joint.
  explicit LegKinematicsAdapter(const model::Model& model);

  /// q_a, qdot_a: n_a (model order). R_WB, w_WB_W, v_WB_W: the estimated base state (for world-aligned
  /// J_c and the velocity terms of h). Result in `out`. Real-time safe.
  void compute(const Eigen::VectorXd& q_a, const Eigen::VectorXd& qdot_a, const Eigen::Matrix3d& R_WB,
               const Eigen::Vector3d& w_WB_W, const Eigen::Vector3d& v_WB_W, LegMeasurements& out);

  /// Height of the foot point above the sole plane when the foot is flat (ankle over sole at the zero
  /// pose), m: use ground height + this as BaseKalmanFilterSettings::ground_height_m.
  double foot_point_height_m() const { return foot_point_height_m_; }

 private:
  const model::Model& model_;
  model::Data data_;
  std::array<int, kNumFeet> frame_{};
  std::array<std::array<int, 4>, kNumFeet> joint_{};  ///< q_a indices of hip_yaw, hip_roll, hip_pitch, knee
  double foot_point_height_m_ = 0.0;
  Eigen::VectorXd q_, u_;
  Eigen::MatrixXd J6_, Jc_;
};

}  // namespace strider::estimation
