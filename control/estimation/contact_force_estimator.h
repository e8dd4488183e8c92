#pragma once
// Contact wrench of one foot from measured joint torques, and a contact flag
// with hysteresis (docs/estimation.md §3). From the actuated rows of eq. 10,
//   M_a udot + h_a = tau + J_ca' f_c   =>   J_ca' f_c = (M_a udot + h_a) - tau_meas,
// with f_c = [tau_yaw, f_x, f_y, f_z] (eq. 9, exerted by the ground on the foot,
// world-aligned) and J_ca' the 4 x 4 block of J_c' for the leg's four actuated
// joints. The caller supplies tau_model = M_a udot + h_a (quasi-static: the
// gravity and velocity torques h_a only; or tau_meas + the residual of a
// LegMomentumObserver, which includes the inertia: momentum_observer_gain_per_s). Solved by a damped (Tikhonov) pseudo-inverse through the
// SVD so a near-singular leg (stretched knee) gives a bounded estimate.
// Lifecycle: construct (validates settings, may throw), update() per servo tick:
// real-time safe (fixed-size 4 x 4 SVD, no allocation, no throw).
#include "control/estimation/estimator_status.h"

#include <Eigen/Core>

#include <cstdint>

namespace strider::estimation {

/// Settings with documented defaults (45 kg robot: body weight ~441 N).
struct ContactForceSettings {
  double damping_ratio = 1e-3;     ///< Tikhonov lambda = damping_ratio * sigma_max(J_ca'), dimensionless, >= 0
  double contact_on_N = 80.0;      ///< f_z at or above which the flag turns on (~18 % of body weight), N
  double contact_off_N = 40.0;     ///< f_z at or below which the flag turns off, N; < contact_on_N
  double filter_time_constant_s = 0.0;  ///< first-order low-pass on f_c before the flag, s; 0: off
  /// Bandwidth K of the leg momentum observer that supplies M_a udot (1/s), in [0, 1000]; 0: off,
  /// the quasi-static tau_model = h_a. Used by the caller (controller::EstimationStage).
  double momentum_observer_gain_per_s = 0.0;
  double max_dt_s = 0.1;           ///< larger or non-positive dt is rejected as bad input, s
};

/// Throws std::invalid_argument naming the field and the expected range.
void validate(const ContactForceSettings& s);

/// Result of one update.
struct ContactForceEstimate {
  Eigen::Vector4d f_c = Eigen::Vector4d::Zero();  ///< [tau_yaw Nm, f_x N, f_y N, f_z N], world-aligned (filtered)
  double probability = 0.0;   ///< clamp((f_z - off) / (on - off), 0, 1): a stance weight for the base filter
  bool in_contact = false;    ///< hysteresis flag: on at f_z >= contact_on_N, off at f_z <= contact_off_N
  bool touchdown = false;     ///< flag switched on in this update
  bool liftoff = false;       ///< flag switched off in this update
  double sigma_min = 0.0;     ///< smallest singular value of J_ca' (conditioning of the estimate)
  EstimatorStatus status = EstimatorStatus::kInitialized;
};

class ContactForceEstimator {
 public:
  explicit ContactForceEstimator(ContactForceSettings settings = {});

  /// J_ca_T: 4 x 4 block of J_c' (rows: the leg's actuated joints, cols: f_c components), tau in Nm.
  /// Real-time safe; on bad input the previous estimate is kept and status is kBadInput.
  const ContactForceEstimate& update(const Eigen::Matrix4d& J_ca_T, const Eigen::Vector4d& tau_meas_Nm,
                                     const Eigen::Vector4d& tau_model_Nm, double dt_s);
  /// Forget the filter state and the flag (no contact). Real-time safe.
  void reset();

  const ContactForceEstimate& estimate() const { return estimate_; }
  std::uint64_t bad_input_count() const { return bad_input_count_; }
  const ContactForceSettings& settings() const { return settings_; }

 private:
  ContactForceSettings settings_;
  ContactForceEstimate estimate_;
  bool have_previous_ = false;
  std::uint64_t bad_input_count_ = 0;
};

/// Damped least squares: argmin |J_T f - b|^2 + lambda^2 |f|^2, lambda = damping_ratio sigma_max, via
/// the SVD. Writes f and returns sigma_min of J_T. Real-time safe (exposed for tests and the adapter).
double damped_solve(const Eigen::Matrix4d& J_T, const Eigen::Vector4d& b, double damping_ratio, Eigen::Vector4d& f);

}  // namespace strider::estimation
