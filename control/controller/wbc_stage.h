#pragma once
// The 500 Hz layer: gait state machine on the estimated contact forces, swing
// trajectory (eq. 18) towards the planner's foothold, then the lower layer:
// THOC (eq. 19-32) or the LMPC baseline (J' mapping + swing PD).
// Construct once; update() is real-time safe.
#include <array>

#include "control/controller/controller_settings.h"
#include "control/controller/posture_integral.h"
#include "control/controller/stage_types.h"
#include "control/gait/gait_scheduler.h"
#include "control/gait/swing_trajectory.h"
#include "control/model/data.h"
#include "control/model/model.h"
#include "control/thoc/thoc.h"

namespace strider::controller {

class WbcStage {
 public:
  WbcStage(const model::Model& model, const ControllerSettings& settings);

  /// Standing, both feet in stance. Real-time safe.
  void reset();

  /// One THOC period of dt_s. Real-time safe.
  const TorqueCommand& update(const EstimatedState& est, const MpcPlan& plan, const MotionCommand& cmd, double dt_s);

  const gait::GaitScheduler& gait() const { return gait_; }
  const TorqueCommand& command() const { return out_; }
  const thoc::ThocOutput& thoc_output() const { return thoc_.output(); }
  const std::array<gait::SwingTrajectory, kNumFeet>& swing() const { return swing_; }
  /// The lower layer's last input (stance roles, swing and landing references).
  const thoc::ThocInput& thoc_input() const { return in_; }
  /// Latest swing reference of foot f (eq. 18 point), W; stale while the foot is in stance.
  const Eigen::Vector3d& swing_target(int f) const { return in_.swing[f].p_W_des; }

 private:
  void jacobian_transpose(const thoc::ThocInput& in);
  /// TorqueCommand::qd_ref_rad_s (stage_types.h) of every leg whose role's share is above 0
  /// (stance: settings.stance_flow_reference, with `plan`'s base twist; swing, in_.stance false:
  /// settings.swing_flow_reference, from in_.swing), with the model at the estimate (after
  /// compute_all); none for a role whose share is 0 (the servo's only use of it).
  void leg_joint_velocities(const MpcPlan& plan);
  /// |det| (m^3: three rows of m/s per rad/s, the yaw row unitless) of a leg's 4 x 4 contact
  /// Jacobian below which leg_joint_velocities counts the leg as singular.
  static constexpr double kMinLegJacobianDeterminant = 1e-4;

  const model::Model& model_;
  ControllerSettings settings_;
  model::Data data_;
  gait::GaitScheduler gait_;
  std::array<gait::SwingTrajectory, kNumFeet> swing_;
  std::array<double, kNumFeet> z_land_target_W_m_{};  ///< landing target height (ground less touchdown depth)
  thoc::Thoc thoc_;
  PostureIntegral posture_integral_;
  thoc::ThocInput in_;
  std::array<int, kNumFeet> frame_{};
  Eigen::VectorXd q_, u_;
  Eigen::MatrixXd Jc_;
  TorqueCommand out_;
};

}  // namespace strider::controller
