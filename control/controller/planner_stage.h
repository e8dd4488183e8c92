#pragma once
// The 100 Hz layer: desired state from the operator command (velocity
// integration, section 4, of the command reached at a bounded acceleration), Raibert foot placement for the swing / next swing
// leg (eq. 17), and the single-rigid-body MPC wrenches (eq. 11-16).
// Construct once; update() is real-time safe.
#include <array>

#include "control/controller/command_slew.h"
#include "control/controller/controller_settings.h"
#include "control/controller/stage_types.h"
#include "control/gait/gait_scheduler.h"
#include "control/model/data.h"
#include "control/model/model.h"
#include "control/mpc/srb_mpc.h"

namespace strider::controller {

class PlannerStage {
 public:
  PlannerStage(const model::Model& model, const ControllerSettings& settings);

  /// Re-anchor the desired yaw/position at the current estimate (start-up, mode change).
  void reset(const EstimatedState& est);

  /// One MPC period. `gait` is the scheduler's latest state (from the THOC stage).
  const MpcPlan& update(const EstimatedState& est, const gait::GaitScheduler& gait, const MotionCommand& cmd);

  const MpcPlan& plan() const { return plan_; }
  const mpc::SrbMpc& mpc() const { return mpc_; }

 private:
  const model::Model& model_;
  ControllerSettings settings_;
  model::Data data_;
  mpc::SrbMpc mpc_;
  mpc::MpcInput in_;
  std::array<Eigen::Vector3d, kNumFeet> p_BH_B_{};   ///< hip (pitch axis) in B
  Eigen::VectorXd q_, u_;
  double yaw_des_ = 0.0;
  MpcPlan plan_;
  gait::VelocityErrorIntegral v_error_integral_;  ///< integral term of the foothold (foot_placement.h)
  CommandSlewSettings slew_settings_;             ///< from command_accel_share and the MPC's pyramid
  CommandSlew command_slew_;                      ///< the walking command tracked (heading frame)
};

}  // namespace strider::controller
