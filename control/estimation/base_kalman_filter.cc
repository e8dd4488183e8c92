#include "control/estimation/base_kalman_filter.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace strider::estimation {
namespace {

void require(bool ok, const char* field, const char* expected) {
  if (!ok) {
    throw std::invalid_argument(std::string("BaseKalmanFilterSettings.") + field + ": expected " + expected);
  }
}

bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }
bool finite_pos(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

void validate(const BaseKalmanFilterSettings& s) {
  require(finite_pos(s.accel_noise_mps2_rtHz), "accel_noise_mps2_rtHz", "a finite number > 0");
  require(finite_nonneg(s.accel_bias_rw_mps3_rtHz), "accel_bias_rw_mps3_rtHz", "a finite number >= 0");
  require(finite_pos(s.foot_stance_rw_mps_rtHz), "foot_stance_rw_mps_rtHz", "a finite number > 0");
  require(finite_pos(s.foot_swing_rw_mps_rtHz), "foot_swing_rw_mps_rtHz", "a finite number > 0");
  require(finite_pos(s.kin_position_sigma_m), "kin_position_sigma_m", "a finite number > 0");
  require(finite_pos(s.kin_velocity_sigma_mps), "kin_velocity_sigma_mps", "a finite number > 0");
  require(std::isfinite(s.foot_height_sigma_m), "foot_height_sigma_m", "a finite number (<= 0 disables)");
  require(std::isfinite(s.ground_height_m), "ground_height_m", "a finite number");
  require(std::isfinite(s.stance_threshold) && s.stance_threshold > 0.0 && s.stance_threshold <= 1.0,
          "stance_threshold", "a number in (0, 1]");
  require(finite_pos(s.initial_position_sigma_m), "initial_position_sigma_m", "a finite number > 0");
  require(finite_pos(s.initial_velocity_sigma_mps), "initial_velocity_sigma_mps", "a finite number > 0");
  require(finite_nonneg(s.initial_accel_bias_sigma_mps2), "initial_accel_bias_sigma_mps2", "a finite number >= 0");
  require(std::isfinite(s.initial_height_m), "initial_height_m", "a finite number");
  require(finite_pos(s.max_dt_s), "max_dt_s", "a finite number > 0");
  require(finite_pos(s.max_specific_force_mps2), "max_specific_force_mps2", "a finite number > 0");
  require(finite_pos(s.max_foot_distance_m), "max_foot_distance_m", "a finite number > 0");
  require(finite_pos(s.max_foot_speed_mps), "max_foot_speed_mps", "a finite number > 0");
  require(std::isfinite(s.velocity_gate_chi2), "velocity_gate_chi2", "a finite number (<= 0 disables)");
  require(s.max_gated_ticks >= 1, "max_gated_ticks", "an integer >= 1");
  require(s.max_consecutive_bad_inputs >= 1, "max_consecutive_bad_inputs", "an integer >= 1");
  require(s.gravity_W.allFinite(), "gravity_W", "three finite numbers");
}

BaseKalmanFilter::BaseKalmanFilter(BaseKalmanFilterSettings settings) : settings_(settings) {
  validate(settings_);
  P_ = initial_covariance();
  F_.setIdentity();
  Q_.setZero();
  A_.setIdentity();
}

BaseKalmanFilter::StateMatrix BaseKalmanFilter::initial_covariance() const {
  StateVector d;
  const double sp = settings_.initial_position_sigma_m, sv = settings_.initial_velocity_sigma_mps;
  const double sb = settings_.estimate_accel_bias ? settings_.initial_accel_bias_sigma_mps2 : 0.0;
  d.segment<3>(kP).setConstant(sp * sp);
  d.segment<3>(kV).setConstant(sv * sv);
  for (int i = 0; i < kNumFeet; ++i) d.segment<3>(foot_index(i)).setConstant(sp * sp);
  d.segment<3>(kBias).setConstant(sb * sb);
  return d.asDiagonal();
}

void BaseKalmanFilter::reset(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const Eigen::Matrix3d& R_WB,
                             const FeetKinematics& feet) {
  x_.setZero();
  x_.segment<3>(kP) = p_WB;
  x_.segment<3>(kV) = v_WB_W;
  for (int i = 0; i < kNumFeet; ++i) x_.segment<3>(foot_index(i)) = p_WB + R_WB * feet[i].p_BF_B;
  P_ = initial_covariance();
  x_good_ = x_;
  consecutive_bad_ = 0;
  gated_ticks_ = {};
  for (int i = 0; i < kNumFeet; ++i) at_rest_[i] = feet[i].stance_probability >= settings_.stance_threshold;
  initialized_ = true;
}

void BaseKalmanFilter::initialize_from_feet(const Eigen::Matrix3d& R_WB, const FeetKinematics& feet) {
  // x-y is not observable: keep the current (or last good) one. z: stance feet on the ground.
  Eigen::Vector3d p_WB(x_good_(kP), x_good_(kP + 1), settings_.initial_height_m);
  double z_sum = 0.0;
  int n_stance = 0;
  for (const FootKinematics& f : feet) {
    if (f.stance_probability >= settings_.stance_threshold) {
      z_sum += settings_.ground_height_m - (R_WB * f.p_BF_B).z();
      ++n_stance;
    }
  }
  if (n_stance > 0) p_WB.z() = z_sum / n_stance;
  reset(p_WB, Eigen::Vector3d::Zero(), R_WB, feet);
}

bool BaseKalmanFilter::input_ok(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B,
                                const Eigen::Vector3d& f_B, const FeetKinematics& feet, double dt_s) const {
  if (!std::isfinite(dt_s) || dt_s <= 0.0 || dt_s > settings_.max_dt_s) return false;
  if (!R_WB.allFinite() || !w_WB_B.allFinite() || !f_B.allFinite()) return false;
  if (f_B.cwiseAbs().maxCoeff() > settings_.max_specific_force_mps2) return false;
  // R_WB must be a rotation (a NaN-free but garbage matrix would corrupt the filter silently).
  if ((R_WB.transpose() * R_WB - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6) return false;
  for (const FootKinematics& f : feet) {
    if (!f.p_BF_B.allFinite() || !f.v_BF_B.allFinite() || !std::isfinite(f.stance_probability)) return false;
    if (f.p_BF_B.norm() > settings_.max_foot_distance_m || f.v_BF_B.norm() > settings_.max_foot_speed_mps) return false;
  }
  return true;
}

EstimatorStatus BaseKalmanFilter::update(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B,
                                         const Eigen::Vector3d& f_B_mps2, const FeetKinematics& feet, double dt_s) {
  // 1. Input guard: skip the tick; too many in a row -> re-initialise on the next valid one.
  if (!input_ok(R_WB, w_WB_B, f_B_mps2, feet, dt_s)) {
    ++bad_input_count_;
    if (++consecutive_bad_ >= settings_.max_consecutive_bad_inputs && initialized_) {
      initialized_ = false;
      ++reset_count_;
      return EstimatorStatus::kReset;
    }
    return EstimatorStatus::kBadInput;
  }
  consecutive_bad_ = 0;
  if (!initialized_) {
    initialize_from_feet(R_WB, feet);
    return EstimatorStatus::kInitialized;
  }

  // 2. Which stance feet are at rest (slip gate), 3. predict with the IMU, 4. correct with the legs.
  a_WB_W_ = R_WB * (f_B_mps2 - x_.segment<3>(kBias)) + settings_.gravity_W;  // a_W = R_WB (f_B - b_a) + g_W
  classify_feet(R_WB, w_WB_B, feet, dt_s);
  predict(R_WB, dt_s);
  correct(R_WB, w_WB_B, feet);

  // 5. Numerical guard: restore the last finite state with the initial covariance.
  if (!x_.allFinite() || !P_.allFinite()) {
    x_ = x_good_;
    P_ = initial_covariance();
    ++reset_count_;
    return EstimatorStatus::kReset;
  }
  x_good_ = x_;
  return EstimatorStatus::kOk;
}

Eigen::Vector3d BaseKalmanFilter::kinematic_velocity(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B,
                                                    const FootKinematics& f) const {
  // Foot at rest: v_WB_W = -R_WB (w_WB_B x p_BF_B + v_BF_B).
  return -R_WB * (w_WB_B.cross(f.p_BF_B) + f.v_BF_B);
}

void BaseKalmanFilter::classify_feet(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B,
                                     const FeetKinematics& feet, double dt) {
  // Innovation of the foot-at-rest velocity against the IMU-predicted velocity, with its
  // covariance S = P_vv + Q_vv + R_v (the velocity row's H is the identity on v).
  const Eigen::Vector3d v_pred = x_.segment<3>(kV) + a_WB_W_ * dt;
  const double qa = settings_.accel_noise_mps2_rtHz * settings_.accel_noise_mps2_rtHz;
  const double rv = settings_.kin_velocity_sigma_mps * settings_.kin_velocity_sigma_mps;
  std::array<bool, kNumFeet> fails{};
  bool any_pass = false;
  for (int i = 0; i < kNumFeet; ++i) {
    const FootKinematics& f = feet[i];
    at_rest_[i] = f.stance_probability >= settings_.stance_threshold;
    if (!at_rest_[i] || settings_.velocity_gate_chi2 <= 0.0) {
      gated_ticks_[i] = 0;
      continue;
    }
    const Eigen::Vector3d nu = kinematic_velocity(R_WB, w_WB_B, f) - v_pred;
    Eigen::Matrix3d S = P_.block<3, 3>(kV, kV);
    S.diagonal().array() += qa * dt + rv / f.stance_probability;
    fails[i] = nu.dot(S.ldlt().solve(nu)) > settings_.velocity_gate_chi2;
    any_pass = any_pass || !fails[i];
  }
  // A failing foot is rejected while another stance foot confirms the prior; when none does, for at
  // most max_gated_ticks in a row: then the prior, not the feet, is taken to be wrong.
  for (int i = 0; i < kNumFeet; ++i) {
    if (!at_rest_[i] || settings_.velocity_gate_chi2 <= 0.0) continue;
    if (!fails[i]) {
      gated_ticks_[i] = 0;
    } else if (any_pass || gated_ticks_[i] < settings_.max_gated_ticks) {
      at_rest_[i] = false;
      ++gated_ticks_[i];
      ++gated_count_;
    }
  }
}

void BaseKalmanFilter::predict(const Eigen::Matrix3d& R_WB, double dt) {
  const double dt2 = dt * dt;
  // Constant-acceleration integration of a_WB_W_ (set by update()) over dt.
  x_.segment<3>(kP) += x_.segment<3>(kV) * dt + 0.5 * dt2 * a_WB_W_;
  x_.segment<3>(kV) += a_WB_W_ * dt;

  // Transition matrix F (identity plus the p-v and bias couplings).
  F_.setIdentity();
  F_.block<3, 3>(kP, kV).diagonal().setConstant(dt);
  F_.block<3, 3>(kP, kBias) = -0.5 * dt2 * R_WB;
  F_.block<3, 3>(kV, kBias) = -dt * R_WB;

  // Process noise: white acceleration (discretised exactly), random-walk feet and bias.
  const double qa = settings_.accel_noise_mps2_rtHz * settings_.accel_noise_mps2_rtHz;
  Q_.setZero();
  Q_.block<3, 3>(kP, kP).diagonal().setConstant(qa * dt2 * dt / 3.0);
  Q_.block<3, 3>(kP, kV).diagonal().setConstant(qa * dt2 / 2.0);
  Q_.block<3, 3>(kV, kP).diagonal().setConstant(qa * dt2 / 2.0);
  Q_.block<3, 3>(kV, kV).diagonal().setConstant(qa * dt);
  for (int i = 0; i < kNumFeet; ++i) {
    const double s = at_rest_[i] ? settings_.foot_stance_rw_mps_rtHz : settings_.foot_swing_rw_mps_rtHz;
    Q_.block<3, 3>(foot_index(i), foot_index(i)).diagonal().setConstant(s * s * dt);
  }
  if (settings_.estimate_accel_bias) {
    const double sb = settings_.accel_bias_rw_mps3_rtHz;
    Q_.block<3, 3>(kBias, kBias).diagonal().setConstant(sb * sb * dt);
  }

  const StateMatrix FP = F_ * P_;
  P_.noalias() = FP * F_.transpose();
  P_ += Q_;
}

void BaseKalmanFilter::correct(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B, const FeetKinematics& feet) {
  // Count the rows: 3 per foot (kinematics), +3 +1 per stance foot (velocity, height anchor).
  const bool anchor = settings_.foot_height_sigma_m > 0.0;
  int m = 0;
  for (int i = 0; i < kNumFeet; ++i) m += at_rest_[i] ? (anchor ? 7 : 6) : 3;
  H_.setZero(m, kDim);
  z_.resize(m);
  r_.resize(m);

  const double rp = settings_.kin_position_sigma_m * settings_.kin_position_sigma_m;
  const double rv = settings_.kin_velocity_sigma_mps * settings_.kin_velocity_sigma_mps;
  const double rh = settings_.foot_height_sigma_m * settings_.foot_height_sigma_m;
  int row = 0;
  for (int i = 0; i < kNumFeet; ++i) {
    const FootKinematics& f = feet[i];
    const int fi = foot_index(i);
    // Leg kinematics: p_WF - p_WB = R_WB p_BF_B.
    H_.block<3, 3>(row, kP) = -Eigen::Matrix3d::Identity();
    H_.block<3, 3>(row, fi) = Eigen::Matrix3d::Identity();
    z_.segment<3>(row) = R_WB * f.p_BF_B;
    r_.segment<3>(row).setConstant(rp);
    row += 3;
    if (!at_rest_[i]) continue;
    // Stance foot at rest: v_WB_W = -R_WB (w_WB_B x p_BF_B + v_BF_B); weight by the stance probability.
    H_.block<3, 3>(row, kV) = Eigen::Matrix3d::Identity();
    z_.segment<3>(row) = kinematic_velocity(R_WB, w_WB_B, f);
    r_.segment<3>(row).setConstant(rv / f.stance_probability);
    row += 3;
    if (anchor) {
      // Soft height anchor: the stance foot rests on the ground plane.
      H_(row, fi + 2) = 1.0;
      z_(row) = settings_.ground_height_m;
      r_(row) = rh;
      row += 1;
    }
  }
  last_meas_count_ = m;

  // Kalman gain K = P H' S^-1 with S = H P H' + R (S is SPD: LDLT).
  PHt_.noalias() = P_ * H_.transpose();
  S_.noalias() = H_ * PHt_;
  S_.diagonal() += r_;
  ldlt_.compute(S_);
  if (ldlt_.info() != Eigen::Success) {
    x_(0) = std::numeric_limits<double>::quiet_NaN();  // reported by the numerical guard in update()
    return;
  }
  K_.noalias() = ldlt_.solve(PHt_.transpose()).transpose();

  // State and Joseph-form covariance: P = (I - K H) P (I - K H)' + K R K'.
  z_.noalias() -= H_ * x_;  // innovation
  x_.noalias() += K_ * z_;
  A_.setIdentity();
  A_.noalias() -= K_ * H_;
  const StateMatrix AP = A_ * P_;
  P_.noalias() = AP * A_.transpose();
  P_.noalias() += K_ * r_.asDiagonal() * K_.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

}  // namespace strider::estimation
