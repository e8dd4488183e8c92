#pragma once
// The servo thread's estimator (1 kHz): OrientationFilter (IMU -> R_WB, w_WB)
// followed by BaseKalmanFilter (IMU acceleration + leg kinematics -> p_WB, v_WB_W,
// feet). Contact forces come from ContactForceEstimator, run by the caller per leg,
// whose probability becomes FootKinematics::stance_probability. Real-time safe.
#include "control/estimation/base_kalman_filter.h"
#include "control/estimation/estimator_status.h"
#include "control/estimation/foot_kinematics.h"
#include "control/estimation/imu_sample.h"
#include "control/estimation/orientation_filter.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>

namespace strider::estimation {

struct StateEstimatorSettings {
  OrientationFilterSettings orientation;
  BaseKalmanFilterSettings base;
};

/// Estimated floating-base state, written by StateEstimator::update (stage "estimate").
struct BaseState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();        ///< base origin in W, m
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();      ///< base origin velocity in W, m/s
  Eigen::Quaterniond quat_WB{1.0, 0.0, 0.0, 0.0};        ///< base orientation
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();     ///< ZYX Euler [roll, pitch, yaw] of R_WB, rad
  Eigen::Vector3d w_WB_W = Eigen::Vector3d::Zero();      ///< base angular velocity in W, rad/s
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();      ///< same in B, rad/s
  Eigen::Vector3d a_WB_W = Eigen::Vector3d::Zero();      ///< bias-corrected linear acceleration in W, m/s^2
  std::array<Eigen::Vector3d, kNumFeet> p_WF{};          ///< estimated foot positions in W, m
  Eigen::Vector3d accel_bias_B = Eigen::Vector3d::Zero();  ///< m/s^2
  Eigen::Vector3d gyro_bias_B = Eigen::Vector3d::Zero();   ///< rad/s
  BaseKalmanFilter::StateVector covariance_diagonal = BaseKalmanFilter::StateVector::Zero();  ///< x order, SI^2
  bool valid = false;                                    ///< both filters initialised
};

class StateEstimator {
 public:
  /// Validates the settings (throws std::invalid_argument naming the field).
  explicit StateEstimator(StateEstimatorSettings settings = {});

  /// One servo tick. Returns the worse of the two filters' statuses (kReset > kBadInput > kInitialized > kOk).
  /// Real-time safe.
  EstimatorStatus update(const ImuSample& imu, const FeetKinematics& feet, double dt_s);
  /// Put the base at p_WB with velocity v_WB_W using the current orientation (e.g. from a known start pose).
  void reset_base(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const FeetKinematics& feet);

  const BaseState& state() const { return state_; }
  const OrientationFilter& orientation() const { return orientation_; }
  const BaseKalmanFilter& base_filter() const { return base_; }

 private:
  void publish();

  OrientationFilter orientation_;
  BaseKalmanFilter base_;
  BaseState state_;
};

}  // namespace strider::estimation
