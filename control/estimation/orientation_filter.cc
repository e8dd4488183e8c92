#include "control/estimation/orientation_filter.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::estimation {
namespace {

void require(bool ok, const char* field, const char* expected) {
  if (!ok) {
    throw std::invalid_argument(std::string("OrientationFilterSettings.") + field + ": expected " + expected);
  }
}

// Unit quaternion of the rotation vector theta (body frame increment), exact exponential map.
Eigen::Quaterniond quat_exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-12) {
    return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

// Rotation vector of a unit quaternion (shortest way round).
Eigen::Vector3d quat_log(Eigen::Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return 2.0 * std::atan2(s, q.w()) * q.vec() / s;
}

}  // namespace

void validate(const OrientationFilterSettings& s) {
  require(std::isfinite(s.kp_per_s), "kp_per_s", "a finite number (<= 0 selects passthrough)");
  require(std::isfinite(s.ki_per_s2) && s.ki_per_s2 >= 0.0, "ki_per_s2", "a finite number >= 0");
  require(std::isfinite(s.max_gyro_bias_radps) && s.max_gyro_bias_radps >= 0.0, "max_gyro_bias_radps",
          "a finite number >= 0");
  require(std::isfinite(s.max_dt_s) && s.max_dt_s > 0.0, "max_dt_s", "a finite number > 0");
  require(std::isfinite(s.max_gyro_radps) && s.max_gyro_radps > 0.0, "max_gyro_radps", "a finite number > 0");
  require(s.initial_gyro_bias_B.allFinite() &&
              s.initial_gyro_bias_B.cwiseAbs().maxCoeff() <= s.max_gyro_bias_radps,
          "initial_gyro_bias_B", "three finite numbers within max_gyro_bias_radps");
}

OrientationFilter::OrientationFilter(OrientationFilterSettings settings) : settings_(settings) {
  validate(settings_);
  gyro_bias_B_ = settings_.initial_gyro_bias_B;
}

void OrientationFilter::reset() {
  initialized_ = false;
  quat_WB_.setIdentity();
  w_WB_B_.setZero();
  gyro_bias_B_ = settings_.initial_gyro_bias_B;
}

EstimatorStatus OrientationFilter::update(const ImuSample& imu, double dt_s) {
  // Reject non-finite or degenerate input without touching the state.
  const double qnorm = imu.quat_WB.norm();
  if (!std::isfinite(qnorm) || qnorm < 0.5 || qnorm > 1.5 || !imu.gyro_B_radps.allFinite() ||
      imu.gyro_B_radps.cwiseAbs().maxCoeff() > settings_.max_gyro_radps ||
      !std::isfinite(dt_s) || dt_s <= 0.0 || dt_s > settings_.max_dt_s) {
    ++bad_input_count_;
    return EstimatorStatus::kBadInput;
  }
  Eigen::Quaterniond q_meas = imu.quat_WB.normalized();
  if (q_meas.w() < 0.0) q_meas.coeffs() = -q_meas.coeffs();

  if (!initialized_ || settings_.kp_per_s <= 0.0) {
    // Passthrough (or first sample): the IMU quaternion as is, gyro minus the learnt bias.
    const bool first = !initialized_;
    quat_WB_ = q_meas;
    w_WB_B_ = imu.gyro_B_radps - gyro_bias_B_;
    initialized_ = true;
    return first ? EstimatorStatus::kInitialized : EstimatorStatus::kOk;
  }

  // Error rotation from the estimate to the IMU's quaternion, in B.
  const Eigen::Vector3d e_B = quat_log(quat_WB_.conjugate() * q_meas);
  // Bias learning (integral term) and clamp.
  gyro_bias_B_ -= settings_.ki_per_s2 * e_B * dt_s;
  gyro_bias_B_ = gyro_bias_B_.cwiseMax(-settings_.max_gyro_bias_radps).cwiseMin(settings_.max_gyro_bias_radps);
  // Integrate the corrected rate on SO(3): q <- q exp((w - b + kp e) dt).
  w_WB_B_ = imu.gyro_B_radps - gyro_bias_B_;
  quat_WB_ = (quat_WB_ * quat_exp((w_WB_B_ + settings_.kp_per_s * e_B) * dt_s)).normalized();
  if (quat_WB_.w() < 0.0) quat_WB_.coeffs() = -quat_WB_.coeffs();
  return EstimatorStatus::kOk;
}

}  // namespace strider::estimation
