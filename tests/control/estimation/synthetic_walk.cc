#include "synthetic_walk.h"

#include <cmath>

namespace strider::estimation::test {

void SyntheticWalk::base(double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) const {
  // Surge and bob at the step frequency, sway at the stride frequency (half of it).
  const double w = 2.0 * M_PI / p_.step_period_s, ws = 0.5 * w;
  const double vx = p_.walking ? p_.vx_mps : 0.0;
  p = {vx * t + p_.surge_m * std::sin(w * t), p_.sway_m * std::sin(ws * t), p_.height_m + p_.bob_m * std::cos(w * t)};
  v = {vx + p_.surge_m * w * std::cos(w * t), p_.sway_m * ws * std::cos(ws * t), -p_.bob_m * w * std::sin(w * t)};
  a = {-p_.surge_m * w * w * std::sin(w * t), -p_.sway_m * ws * ws * std::sin(ws * t),
       -p_.bob_m * w * w * std::cos(w * t)};
}

void SyntheticWalk::euler(double t, Eigen::Vector3d& e, Eigen::Vector3d& ed) const {
  const double w = 2.0 * M_PI / p_.step_period_s, ws = 0.5 * w;
  e = {p_.roll_rad * std::sin(ws * t), p_.pitch_rad * std::sin(w * t + 0.3), p_.yaw_rad * std::sin(ws * t + 1.0)};
  ed = {p_.roll_rad * ws * std::cos(ws * t), p_.pitch_rad * w * std::cos(w * t + 0.3),
        p_.yaw_rad * ws * std::cos(ws * t + 1.0)};
}

Eigen::Vector3d SyntheticWalk::foothold(int foot, double swing_start_s) const {
  // Foothold under the base path at the middle of the stance that follows this swing.
  const double t_mid = swing_start_s + p_.swing_s + 0.5 * (2.0 * p_.step_period_s - p_.swing_s);
  Eigen::Vector3d p, v, a;
  base(p_.walking ? t_mid : 0.0, p, v, a);
  const double side = foot == 0 ? 1.0 : -1.0;  // foot 0 = left (+y)
  return {p.x(), side * p_.half_width_m, 0.0};
}

Truth SyntheticWalk::truth(double t) const {
  Truth x;
  base(t, x.p_WB, x.v_WB_W, x.a_WB_W);
  Eigen::Vector3d e, ed;
  euler(t, e, ed);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(e.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitX()).toRotationMatrix();
  x.R_WB = Rz * Ry * Rx;
  // ZYX Euler rates to world angular velocity: w = yaw' ez + pitch' Rz ey + roll' Rz Ry ex.
  x.w_WB_W = ed.z() * Eigen::Vector3d::UnitZ() + ed.y() * (Rz * Eigen::Vector3d::UnitY()) +
             ed.x() * (Rz * Ry * Eigen::Vector3d::UnitX());

  const double T = p_.step_period_s, Ts = p_.swing_s;
  for (int i = 0; i < kNumFeet; ++i) {
    if (!p_.walking) {
      x.p_WF[i] = foothold(i, 0.0);
      x.v_WF_W[i].setZero();
      x.stance[i] = true;
      continue;
    }
    // Foot i swings during [(2k + i) T, (2k + i) T + Ts).
    const double k = std::floor((t - i * T) / (2.0 * T));
    const double t0 = (2.0 * k + i) * T, tau = t - t0;
    const Eigen::Vector3d to = foothold(i, t0);
    if (tau >= Ts) {
      x.p_WF[i] = to;
      x.v_WF_W[i].setZero();
      x.stance[i] = true;
      continue;
    }
    const Eigen::Vector3d from = foothold(i, t0 - 2.0 * T);
    const double s = 0.5 * (1.0 - std::cos(M_PI * tau / Ts)), sd = 0.5 * M_PI / Ts * std::sin(M_PI * tau / Ts);
    x.p_WF[i] = from + s * (to - from);
    x.v_WF_W[i] = sd * (to - from);
    x.p_WF[i].z() += p_.step_height_m * std::sin(M_PI * s);
    x.v_WF_W[i].z() += p_.step_height_m * M_PI * std::cos(M_PI * s) * sd;
    x.stance[i] = false;
  }
  return x;
}

Eigen::Vector3d SensorSynth::gauss3(double sigma) {
  return {sigma * normal_(rng_), sigma * normal_(rng_), sigma * normal_(rng_)};
}

Eigen::Quaterniond SensorSynth::drifted(const Truth& x, double t) const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(n_.yaw_drift_radps * t, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            x.R_WB);
}

ImuSample SensorSynth::imu(const Truth& x, double t) {
  ImuSample s;
  const Eigen::Matrix3d RT = x.R_WB.transpose();
  s.f_B_mps2 = RT * (x.a_WB_W - kGravity_W) + n_.accel_bias_B + gauss3(n_.accel_sigma_mps2);
  s.gyro_B_radps = RT * x.w_WB_W + n_.gyro_bias_B + gauss3(n_.gyro_sigma_radps);
  const Eigen::Vector3d dq = gauss3(n_.quat_sigma_rad);
  s.quat_WB = drifted(x, t) * Eigen::Quaterniond(Eigen::AngleAxisd(dq.norm(), dq.normalized()));
  if (dq.norm() == 0.0) s.quat_WB = drifted(x, t);
  return s;
}

FeetKinematics SensorSynth::feet(const Truth& x) {
  FeetKinematics out;
  const Eigen::Matrix3d RT = x.R_WB.transpose();
  for (int i = 0; i < kNumFeet; ++i) {
    const Eigen::Vector3d r_W = x.p_WF[i] - x.p_WB;
    out[i].p_BF_B = RT * r_W + gauss3(n_.kin_pos_sigma_m);
    // p_WF = p_WB + R p_BF_B  =>  R v_BF_B = v_WF - v_WB - w x r.
    out[i].v_BF_B = RT * (x.v_WF_W[i] - x.v_WB_W - x.w_WB_W.cross(r_W)) + gauss3(n_.kin_vel_sigma_mps);
    out[i].stance_probability = x.stance[i] ? 1.0 : 0.0;
  }
  return out;
}

}  // namespace strider::estimation::test
