#include "control/estimation/state_estimator.h"

#include "control/model/configuration.h"

#include <limits>

namespace strider::estimation {
namespace {

int severity(EstimatorStatus s) {
  switch (s) {
    case EstimatorStatus::kOk: return 0;
    case EstimatorStatus::kInitialized: return 1;
    case EstimatorStatus::kBadInput: return 2;
    case EstimatorStatus::kReset: return 3;
  }
  return 3;
}

}  // namespace

StateEstimator::StateEstimator(StateEstimatorSettings settings)
    : orientation_(settings.orientation), base_(settings.base) {}

EstimatorStatus StateEstimator::update(const ImuSample& imu, const FeetKinematics& feet, double dt_s) {
  // Orientation first: the base filter rotates the IMU force and the leg vectors with it.
  const EstimatorStatus so = orientation_.update(imu, dt_s);
  if (so == EstimatorStatus::kBadInput || !orientation_.initialized()) {
    // The base filter sees the bad tick too (its consecutive-bad counter may reset it).
    const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    const EstimatorStatus sb = base_.update(Eigen::Matrix3d::Identity(), nan3, nan3, feet, dt_s);
    publish();
    return severity(sb) > severity(so) ? sb : so;
  }
  const EstimatorStatus sb = base_.update(orientation_.R_WB(), orientation_.w_WB_B(), imu.f_B_mps2, feet, dt_s);
  publish();
  return severity(sb) > severity(so) ? sb : so;
}

void StateEstimator::reset_base(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W,
                                const FeetKinematics& feet) {
  base_.reset(p_WB, v_WB_W, orientation_.R_WB(), feet);
  publish();
}

void StateEstimator::publish() {
  state_.quat_WB = orientation_.quat_WB();
  state_.R_WB = orientation_.R_WB();
  state_.rpy_rad = model::euler_zyx(state_.R_WB);
  state_.w_WB_B = orientation_.w_WB_B();
  state_.w_WB_W = orientation_.w_WB_W();
  state_.gyro_bias_B = orientation_.gyro_bias_B();
  state_.p_WB = base_.p_WB();
  state_.v_WB_W = base_.v_WB_W();
  state_.a_WB_W = base_.a_WB_W();
  for (int i = 0; i < kNumFeet; ++i) state_.p_WF[i] = base_.p_WF(i);
  state_.accel_bias_B = base_.accel_bias_B();
  state_.covariance_diagonal = base_.covariance_diagonal();
  state_.valid = orientation_.initialized() && base_.initialized();
}

}  // namespace strider::estimation
