#include "control/estimation/contact_force_estimator.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::estimation {
namespace {

void require(bool ok, const char* field, const char* expected) {
  if (!ok) throw std::invalid_argument(std::string("ContactForceSettings.") + field + ": expected " + expected);
}

}  // namespace

void validate(const ContactForceSettings& s) {
  require(std::isfinite(s.damping_ratio) && s.damping_ratio >= 0.0, "damping_ratio", "a finite number >= 0");
  require(std::isfinite(s.contact_on_N), "contact_on_N", "a finite number");
  require(std::isfinite(s.contact_off_N) && s.contact_off_N < s.contact_on_N, "contact_off_N",
          "a finite number < contact_on_N");
  require(std::isfinite(s.filter_time_constant_s) && s.filter_time_constant_s >= 0.0, "filter_time_constant_s",
          "a finite number >= 0");
  require(std::isfinite(s.momentum_observer_gain_per_s) && s.momentum_observer_gain_per_s >= 0.0 &&
              s.momentum_observer_gain_per_s <= 1000.0,
          "momentum_observer_gain_per_s", "a number in [0, 1000] 1/s");
  require(std::isfinite(s.max_dt_s) && s.max_dt_s > 0.0, "max_dt_s", "a finite number > 0");
}

double damped_solve(const Eigen::Matrix4d& J_T, const Eigen::Vector4d& b, double damping_ratio, Eigen::Vector4d& f) {
  // J_T = U S V'  =>  f = V diag(s / (s^2 + lambda^2)) U' b (the Tikhonov solution).
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(J_T, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector4d& s = svd.singularValues();
  const double lambda = damping_ratio * s(0);
  Eigen::Vector4d w;
  for (int i = 0; i < 4; ++i) {
    const double den = s(i) * s(i) + lambda * lambda;
    w(i) = den > 0.0 ? s(i) / den : 0.0;
  }
  f = svd.matrixV() * w.asDiagonal() * (svd.matrixU().transpose() * b);
  return s(3);
}

ContactForceEstimator::ContactForceEstimator(ContactForceSettings settings) : settings_(settings) {
  validate(settings_);
}

void ContactForceEstimator::reset() {
  estimate_ = ContactForceEstimate{};
  have_previous_ = false;
}

const ContactForceEstimate& ContactForceEstimator::update(const Eigen::Matrix4d& J_ca_T,
                                                          const Eigen::Vector4d& tau_meas_Nm,
                                                          const Eigen::Vector4d& tau_model_Nm, double dt_s) {
  estimate_.touchdown = estimate_.liftoff = false;
  if (!J_ca_T.allFinite() || !tau_meas_Nm.allFinite() || !tau_model_Nm.allFinite() || !std::isfinite(dt_s) ||
      dt_s <= 0.0 || dt_s > settings_.max_dt_s) {
    ++bad_input_count_;
    estimate_.status = EstimatorStatus::kBadInput;
    return estimate_;
  }

  // Eq. 10, actuated rows: J_ca' f_c = (M_a udot + h_a) - tau_meas.
  Eigen::Vector4d f_raw;
  const double sigma_min = damped_solve(J_ca_T, tau_model_Nm - tau_meas_Nm, settings_.damping_ratio, f_raw);
  if (!f_raw.allFinite()) {
    ++bad_input_count_;
    estimate_.status = EstimatorStatus::kBadInput;
    return estimate_;
  }

  // Optional first-order low-pass (exact discretisation), then the hysteresis flag on f_z.
  const bool first = !have_previous_;
  if (first || settings_.filter_time_constant_s <= 0.0) {
    estimate_.f_c = f_raw;
  } else {
    const double alpha = 1.0 - std::exp(-dt_s / settings_.filter_time_constant_s);
    estimate_.f_c += alpha * (f_raw - estimate_.f_c);
  }
  have_previous_ = true;
  const double fz = estimate_.f_c(3);
  const bool was = estimate_.in_contact;
  if (!was && fz >= settings_.contact_on_N) estimate_.in_contact = true;
  if (was && fz <= settings_.contact_off_N) estimate_.in_contact = false;
  estimate_.touchdown = !was && estimate_.in_contact;
  estimate_.liftoff = was && !estimate_.in_contact;
  estimate_.probability = std::clamp((fz - settings_.contact_off_N) / (settings_.contact_on_N - settings_.contact_off_N),
                                     0.0, 1.0);
  estimate_.sigma_min = sigma_min;
  estimate_.status = first ? EstimatorStatus::kInitialized : EstimatorStatus::kOk;
  return estimate_;
}

}  // namespace strider::estimation
