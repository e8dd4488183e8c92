#include "control/estimation/leg_kinematics_adapter.h"

#include "control/model/algorithms.h"
#include "control/model/split.h"

#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

namespace strider::estimation {
namespace {

constexpr const char* kSide[kNumFeet] = {"l_", "r_"};
constexpr const char* kLegJoints[4] = {"hip_yaw", "hip_roll", "hip_pitch", "knee"};

int require_frame(const model::Model& m, const std::string& name) {
  const int id = m.frame_id(name);
  if (id < 0) throw std::invalid_argument(m.source + ": LegKinematicsAdapter needs frame '" + name + "'");
  return id;
}

}  // namespace

LegKinematicsAdapter::LegKinematicsAdapter(const model::Model& model)
    : model_(model), data_(model), q_(model.nq), u_(model.nv), J6_(6, model.nv), Jc_(4, model.nv) {
  for (int i = 0; i < kNumFeet; ++i) {
    frame_[i] = require_frame(model, std::string(kSide[i]) + "ankle_pitch");
    for (int j = 0; j < 4; ++j) {
      const std::string name = std::string(kSide[i]) + kLegJoints[j];
      joint_[i][j] = model.joint_id(name);
      if (joint_[i][j] < 0) {
        throw std::invalid_argument(model.source + ": LegKinematicsAdapter needs actuated joint '" + name + "'");
      }
    }
  }
  // Foot-point height above the sole at the zero pose (both feet alike; the left one is used).
  const int sole = require_frame(model, "l_sole");
  q_.setZero();
  q_(3) = 1.0;  // identity quaternion (w, x, y, z)
  u_.setZero();
  model::forward_kinematics(model_, data_, q_, u_);
  foot_point_height_m_ = model::frame_pose(model_, data_, frame_[0]).translation().z() -
                         model::frame_pose(model_, data_, sole).translation().z();
}

void LegKinematicsAdapter::compute(const Eigen::VectorXd& q_a, const Eigen::VectorXd& qdot_a,
                                   const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_W,
                                   const Eigen::Vector3d& v_WB_W, LegMeasurements& out) {
  // Base at the origin with the estimated orientation and twist: frame positions are R_WB p_BF_B.
  const Eigen::Quaterniond quat(R_WB);
  q_.head<3>().setZero();
  q_.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  q_.tail(model_.n_a) = q_a;
  u_.head<3>() = w_WB_W;
  u_.segment<3>(3) = v_WB_W;
  u_.tail(model_.n_a) = qdot_a;
  model::forward_kinematics(model_, data_, q_, u_);
  model::nonlinear_effects(model_, data_);

  const Eigen::Matrix3d R_BW = R_WB.transpose();
  for (int i = 0; i < kNumFeet; ++i) {
    // Leg kinematics: p_BF_B, and v_BF_B = R_BW (J_lin,a qdot_a) from joint rates only.
    model::frame_jacobian(model_, data_, frame_[i], J6_);
    FootKinematics& f = out.feet[i];
    f.p_BF_B = R_BW * model::frame_pose(model_, data_, frame_[i]).translation();
    f.v_BF_B = R_BW * (J6_.bottomRows<3>().rightCols(model_.n_a) * qdot_a);
    // Eq. 10 actuated block of the strip-foot contact Jacobian and the bias torques.
    model::contact_jacobian(model_, data_, frame_[i], Jc_);
    for (int j = 0; j < 4; ++j) {
      const int col = model::kBaseDofs + joint_[i][j];
      out.J_ca_T[i].row(j) = Jc_.col(col).transpose();
      out.h_a_Nm[i](j) = data_.h(col);
    }
  }
}

}  // namespace strider::estimation
