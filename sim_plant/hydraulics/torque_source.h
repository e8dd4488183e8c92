#pragma once
// Lagged torque source: the `ideal` hydraulic actuator option (URDF effort limit,
// first-order lag from the YAML) and the ankle foot motor (plus a speed limit).
// Real-time safe, header-only.
#include <algorithm>
#include <cmath>
#include <limits>

namespace strider::plant {

/// tau follows clamp(tau_cmd, +-limit) with time constant T; above |qd| > velocity_limit
/// the motor gives no torque that would drive it faster.
class LaggedTorqueSource {
 public:
  LaggedTorqueSource() = default;
  LaggedTorqueSource(double limit_Nm, double time_constant_s,
                     double velocity_limit_rad_s = std::numeric_limits<double>::infinity())
      : limit_Nm_(limit_Nm), time_constant_s_(time_constant_s), velocity_limit_rad_s_(velocity_limit_rad_s) {}

  void reset(double torque_Nm = 0.0) { torque_Nm_ = std::clamp(torque_Nm, -limit_Nm_, limit_Nm_); }

  /// Advance by dt_s (exact discretisation of the lag); returns the applied torque, N m.
  double step(double tau_cmd_Nm, double qd_rad_s, double dt_s) {
    double target = std::isfinite(tau_cmd_Nm) ? std::clamp(tau_cmd_Nm, -limit_Nm_, limit_Nm_) : 0.0;
    if (std::abs(qd_rad_s) > velocity_limit_rad_s_ && target * qd_rad_s > 0.0) target = 0.0;
    torque_Nm_ += (1.0 - std::exp(-dt_s / time_constant_s_)) * (target - torque_Nm_);
    return torque_Nm_;
  }
  double torque_Nm() const { return torque_Nm_; }

 private:
  double limit_Nm_ = 0.0;
  double time_constant_s_ = 1e-3;
  double velocity_limit_rad_s_ = std::numeric_limits<double>::infinity();
  double torque_Nm_ = 0.0;
};

}  // namespace strider::plant
