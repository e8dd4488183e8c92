#pragma once
// Estimation at the servo rate (1 kHz): joint torques from chamber pressures,
// leg kinematics with the controller model, contact wrenches from the measured
// torques (eq. 10), then the IMU + leg-kinematics state estimator. Uses only
// what the robot's sensors report. Construct once; update() is real-time safe.
#include <array>
#include <string>

#include "control/controller/controller_settings.h"
#include "control/controller/stage_types.h"
#include "control/estimation/contact_force_estimator.h"
#include "control/estimation/momentum_observer.h"
#include "control/estimation/state_estimator.h"
#include "control/model/data.h"
#include "control/model/model.h"
#include "control/robot/robot_config.h"

namespace strider::controller {

/// Contact-point frame names of the controller model (left, right): the ankle centres.
inline constexpr std::array<const char*, kNumFeet> kContactFrames = {"l_ankle_pitch", "r_ankle_pitch"};

class EstimationStage {
 public:
  /// `model` is the controller model (ankles locked); its joint order must match the
  /// robot config's hydraulic joints. Throws std::invalid_argument otherwise.
  EstimationStage(const model::Model& model, const robot::RobotConfig& robot, const ControllerSettings& settings);

  /// Start-up: base at the given height over the feet (no motion). Real-time safe.
  void reset(const SensorFrame& s, double base_height_m);

  /// One servo tick of dt_s. Real-time safe; writes and returns state().
  /// `stance_trust`: per foot, how far the filter may take it to be at rest, in [0, 1]
  /// (gait::stance_ramp of the THOC stage's gait with settings.stance_trust; 0 in swing).
  /// `base_override` (debugging in simulation only, never on the robot): use this base
  /// state instead of the filter's; the filter still runs.
  const EstimatedState& update(const SensorFrame& s, double dt_s, const std::array<double, kNumFeet>& stance_trust,
                               const estimation::BaseState* base_override = nullptr);

  const EstimatedState& state() const { return state_; }
  int bad_ticks() const { return bad_ticks_; }

 private:
  void kinematics(const SensorFrame& s, estimation::FeetKinematics& feet, double dt_s);

  const model::Model& model_;
  const robot::RobotConfig& robot_;
  model::Data data_;
  estimation::StateEstimator estimator_;
  std::array<estimation::ContactForceEstimator, kNumFeet> contact_;
  // Inertia-compensated tau_model (settings.contact_force.momentum_observer_gain_per_s > 0).
  bool use_observer_ = false;
  std::array<estimation::LegMomentumObserver, kNumFeet> observer_;
  double touchdown_clearance_m_;
  bool stance_trust_from_contact_force_;
  bool subtract_seal_friction_;
  bool rolling_foot_odometry_;
  double sole_height_m_, l_toe_m_, l_heel_m_;  ///< sole below the ankle, toe / heel ahead of / behind it (m)
  std::array<double, kNumFeet> z_sole_low_B_m_{};  ///< lower of toe and heel relative to the base, W-aligned
  std::array<double, kNumFeet> stance_trust_{1.0, 1.0};
  std::array<int, kNumFeet> frame_{};
  Eigen::VectorXd q_, u_;
  Eigen::MatrixXd Jc_;
  Eigen::MatrixXd J_frame_;  ///< 6 x nv frame Jacobian of a foot (rolling odometry)
  EstimatedState state_;
  int bad_ticks_ = 0;
};

}  // namespace strider::controller
