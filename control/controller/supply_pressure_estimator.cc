#include "control/controller/supply_pressure_estimator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "control/controller/chamber_pressure_prediction.h"

namespace strider::controller {

SupplyPressureEstimator::SupplyPressureEstimator(
    const std::array<robot::HydraulicActuatorParams, kNumJoints>& actuators,
    const SupplyPressureEstimatorSettings& settings)
    : actuators_(actuators), settings_(settings) {
  nominal_Pa_ = actuators.front().supply_pressure_Pa;
  for (const auto& a : actuators)
    if (a.supply_pressure_Pa != nominal_Pa_)
      throw std::invalid_argument("SupplyPressureEstimator: actuator " + a.joint + " supply_pressure_Pa " +
                                  std::to_string(a.supply_pressure_Pa) + " differs from " + actuators.front().joint +
                                  "'s " + std::to_string(nominal_Pa_) + " (one supply for all joints expected)");
  if (!(settings.gain >= 0.0 && settings.gain <= 1.0) || !(settings.min_ratio > 0.0) ||
      !(settings.max_ratio >= settings.min_ratio) || !(settings.deadband_ratio >= 0.0 && settings.deadband_ratio < 1.0))
    throw std::invalid_argument(
        "SupplyPressureEstimator: expected 0 <= gain <= 1, 0 < min_ratio <= max_ratio and 0 <= deadband_ratio < 1");
  reset();
}

void SupplyPressureEstimator::reset() {
  p_s_Pa_ = nominal_Pa_;
  engaged_ = settings_.deadband_ratio == 0.0;
  have_prev_ = false;
  spool_.setZero();
  spool_rate_1_s_.setZero();
}

namespace {

// The spool over one period under a held command (the plant's valve model: 1st order implicit
// Euler, 2nd order semi-implicit Euler, stopped at +-1), 0.1 ms substeps; returns the period's
// mean spool and advances the state.
double advance_spool(const robot::ServoValveParams& v, double cmd, double dt_s, double& x, double& xd) {
  const double w = 2.0 * std::numbers::pi * v.bandwidth_Hz;
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / 1e-4 - 1e-9)));
  const double h = dt_s / n;
  cmd = std::clamp(cmd, -1.0, 1.0);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x0 = x;
    if (v.order == 1) {
      x = (x + h * w * cmd) / (1.0 + h * w);
      xd = 0.0;
    } else {
      xd += h * (w * w * (cmd - x) - 2.0 * v.damping_ratio * w * xd);
      x += h * xd;
    }
    if (std::abs(x) > 1.0) {
      x = std::clamp(x, -1.0, 1.0);
      xd = 0.0;
    }
    sum += 0.5 * (x0 + x);
  }
  return sum / n;
}

}  // namespace

double SupplyPressureEstimator::update(const SensorFrame& s, const JointVector& spool_in_effect, double dt_s) {
  // A sample that does not follow the previous one by dt_s (a gap while the servo did not run,
  // a repeated frame) only re-seeds the previous sample.
  const bool consecutive = have_prev_ && dt_s > 0.0 && std::abs(s.t_s - t_prev_s_ - dt_s) <= 0.5 * dt_s;
  if (settings_.gain > 0.0 && consecutive) {
    constexpr double kStep_Pa = 1.0e5;  // finite-difference step of the sensitivity
    double num = 0.0, den = 0.0;
    for (int j = 0; j < kNumJoints; ++j) {
      if (!std::isfinite(spool_in_effect[j])) continue;
      const auto& a = actuators_[j];
      const double spool = advance_spool(a.valve, spool_in_effect[j], dt_s, spool_[j], spool_rate_1_s_[j]);
      const double qd_mean = (s.q_rad[j] - q_prev_rad_[j]) / dt_s;  // the period's mean velocity
      if (!std::isfinite(qd_mean) || !std::isfinite(s.p_A_Pa[j]) || !std::isfinite(s.p_B_Pa[j])) continue;
      const ChamberPressures p0 = predict_chamber_pressures_at_supply(a, p_s_Pa_, p_A_prev_Pa_[j], p_B_prev_Pa_[j],
                                                                      spool, q_prev_rad_[j], qd_mean, dt_s);
      const ChamberPressures p1 = predict_chamber_pressures_at_supply(a, p_s_Pa_ + kStep_Pa, p_A_prev_Pa_[j],
                                                                      p_B_prev_Pa_[j], spool, q_prev_rad_[j], qd_mean,
                                                                      dt_s);
      // A chamber predicted at a clamp (cavitation at 0, relief at the supply) is out of the
      // equations' range: its residual would be one-sided.
      if (std::min(p0.p_A_Pa, p0.p_B_Pa) <= 0.0 || std::max(p0.p_A_Pa, p0.p_B_Pa) >= p_s_Pa_) continue;
      const double sA = (p1.p_A_Pa - p0.p_A_Pa) / kStep_Pa, sB = (p1.p_B_Pa - p0.p_B_Pa) / kStep_Pa;
      num += sA * (s.p_A_Pa[j] - p0.p_A_Pa) + sB * (s.p_B_Pa[j] - p0.p_B_Pa);
      den += sA * sA + sB * sB;
    }
    // eps: a pressure change of 1 % of the supply per 100 % of supply error, i.e. a valve barely open.
    const double eps = 1e-4;
    // One period moves the estimate by at most gain x the configured pressure (0.2 % at the
    // default gain): a single wrong sample (a stale node's frame) cannot throw it far.
    const double step_Pa = std::clamp(settings_.gain * num / (den + eps), -settings_.gain * nominal_Pa_,
                                      settings_.gain * nominal_Pa_);
    p_s_Pa_ = std::clamp(p_s_Pa_ + step_Pa, settings_.min_ratio * nominal_Pa_, settings_.max_ratio * nominal_Pa_);
  }
  const double off = std::abs(p_s_Pa_ / nominal_Pa_ - 1.0);
  if (settings_.deadband_ratio == 0.0 || off > settings_.deadband_ratio)
    engaged_ = true;
  else if (off < 0.5 * settings_.deadband_ratio)
    engaged_ = false;
  t_prev_s_ = s.t_s;
  q_prev_rad_ = s.q_rad;
  p_A_prev_Pa_ = s.p_A_Pa;
  p_B_prev_Pa_ = s.p_B_Pa;
  have_prev_ = true;
  return supply_pressure_Pa();
}

}  // namespace strider::controller
