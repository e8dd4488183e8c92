#pragma once
// Base orientation R_WB and angular velocity from the IMU (docs/estimation.md §1).
// A complementary (Mahony-type) filter: the bias-corrected gyro is integrated on
// SO(3) and pulled toward the IMU's own quaternion with gain kp; the gyro bias
// is learnt from the same error with gain ki. Below ~kp/(2 pi) Hz the estimate
// follows the IMU quaternion (so its slow yaw drift passes through: yaw is not
// observable without a heading reference), above it follows the gyro, which
// removes the quaternion's sample noise. kp <= 0 selects pure passthrough.
// Lifecycle: construct (validates settings, may throw), then update() at 1 kHz
// (real-time safe: no allocation, no throw).
#include "control/estimation/estimator_status.h"
#include "control/estimation/imu_sample.h"

#include <Eigen/Geometry>

#include <cstdint>

namespace strider::estimation {

/// Gains of the complementary filter; defaults tuned for a 1 kHz MEMS IMU.
struct OrientationFilterSettings {
  double kp_per_s = 1.0;         ///< pull toward the IMU quaternion, 1/s (crossover ~0.16 Hz); <= 0: passthrough
  double ki_per_s2 = 0.25;       ///< gyro-bias learning gain, 1/s^2 (kp^2/4: critically damped, settles in ~8 s); 0: off
  Eigen::Vector3d initial_gyro_bias_B = Eigen::Vector3d::Zero();  ///< e.g. from a standstill calibration, rad/s
  double max_gyro_bias_radps = 0.1;  ///< |bias| clamp per axis, rad/s (~6 deg/s, beyond any MEMS spec)
  double max_gyro_radps = 35.0;  ///< |gyro| per axis above this (2000 deg/s, a MEMS range) is bad input
  double max_dt_s = 0.1;         ///< larger or non-positive dt is rejected as bad input
};

/// Throws std::invalid_argument naming the field and the expected range.
void validate(const OrientationFilterSettings& s);

class OrientationFilter {
 public:
  explicit OrientationFilter(OrientationFilterSettings settings = {});

  /// One IMU tick. The first valid sample initialises (returns kInitialized). Real-time safe.
  EstimatorStatus update(const ImuSample& imu, double dt_s);
  /// Forget the state; the next valid sample re-initialises. Real-time safe.
  void reset();

  bool initialized() const { return initialized_; }
  const Eigen::Quaterniond& quat_WB() const { return quat_WB_; }   ///< unit, w >= 0
  Eigen::Matrix3d R_WB() const { return quat_WB_.toRotationMatrix(); }
  const Eigen::Vector3d& w_WB_B() const { return w_WB_B_; }       ///< bias-corrected gyro, in B, rad/s
  Eigen::Vector3d w_WB_W() const { return quat_WB_ * w_WB_B_; }   ///< same, in W, rad/s
  const Eigen::Vector3d& gyro_bias_B() const { return gyro_bias_B_; }  ///< estimated gyro bias, in B, rad/s
  std::uint64_t bad_input_count() const { return bad_input_count_; }
  const OrientationFilterSettings& settings() const { return settings_; }

 private:
  OrientationFilterSettings settings_;
  bool initialized_ = false;
  Eigen::Quaterniond quat_WB_{1.0, 0.0, 0.0, 0.0};
  Eigen::Vector3d w_WB_B_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_B_ = Eigen::Vector3d::Zero();
  std::uint64_t bad_input_count_ = 0;
};

}  // namespace strider::estimation
