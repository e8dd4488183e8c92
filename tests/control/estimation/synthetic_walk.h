#pragma once
// Independent synthetic truth for the estimator tests: a base moving on an
// analytic trajectory (closed-form velocity, acceleration and angular velocity)
// over feet that alternate between fixed footholds (stance) and smooth swing
// arcs, plus sensor models with MEMS-IMU-sized noise and bias. Nothing here uses
// the estimator's code.
#include "control/estimation/foot_kinematics.h"
#include "control/estimation/imu_sample.h"

#include <Eigen/Geometry>

#include <array>
#include <random>

namespace strider::estimation::test {

/// Ground truth at one instant.
struct Truth {
  Eigen::Vector3d p_WB, v_WB_W, a_WB_W;
  Eigen::Matrix3d R_WB;
  Eigen::Vector3d w_WB_W;
  std::array<Eigen::Vector3d, kNumFeet> p_WF, v_WF_W;
  std::array<bool, kNumFeet> stance;
};

struct WalkParams {
  bool walking = true;        ///< false: both feet stay at their first footholds (standing, swaying)
  double vx_mps = 1.0;        ///< mean forward speed (ignored when standing)
  double height_m = 0.75;
  double step_period_s = 0.3; ///< one step; each foot swings once per 2 steps
  double swing_s = 0.25;      ///< paper: swing at most 0.25 s
  double step_height_m = 0.15;
  double half_width_m = 0.1;  ///< lateral foot offset from the base path
  // Body oscillation amplitudes (m, rad) at the step frequency, as in a real gait.
  double surge_m = 0.02, sway_m = 0.03, bob_m = 0.02;
  double roll_rad = 0.05, pitch_rad = 0.04, yaw_rad = 0.08;
};

class SyntheticWalk {
 public:
  explicit SyntheticWalk(WalkParams p = {}) : p_(p) {}
  Truth truth(double t) const;
  const WalkParams& params() const { return p_; }

 private:
  void base(double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) const;
  void euler(double t, Eigen::Vector3d& e, Eigen::Vector3d& ed) const;
  Eigen::Vector3d foothold(int foot, double swing_start_s) const;
  WalkParams p_;
};

/// Sensor noise: magnitudes of a calibrated industrial MEMS IMU (e.g. BMI088 / ADIS1647x class) at 1 kHz.
struct SensorNoise {
  double accel_sigma_mps2 = 0.05;   ///< per sample (~0.002 m/s^2/rtHz x sqrt(500 Hz), plus vibration)
  Eigen::Vector3d accel_bias_B{0.15, -0.10, 0.20};  ///< ~15-20 mg residual offset
  double gyro_sigma_radps = 0.005;  ///< per sample (~0.014 deg/s/rtHz x sqrt(500 Hz))
  Eigen::Vector3d gyro_bias_B{0.008, -0.006, 0.004};  ///< ~0.5 deg/s
  double quat_sigma_rad = 0.0035;   ///< AHRS attitude noise per axis (~0.2 deg)
  double yaw_drift_radps = 2.9e-4;  ///< ~1 deg/min heading drift of the AHRS
  double kin_pos_sigma_m = 0.002;   ///< foot position from encoders
  double kin_vel_sigma_mps = 0.03;  ///< foot velocity from differentiated encoders
};

class SensorSynth {
 public:
  SensorSynth(SensorNoise n, unsigned seed) : n_(n), rng_(seed) {}
  ImuSample imu(const Truth& x, double t);
  FeetKinematics feet(const Truth& x);
  /// IMU quaternion without noise (truth with the heading drift applied) at time t.
  Eigen::Quaterniond drifted(const Truth& x, double t) const;
  const SensorNoise& noise() const { return n_; }

 private:
  Eigen::Vector3d gauss3(double sigma);
  SensorNoise n_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// Gravity used by the synthetic world (same constant as the filter's default).
inline const Eigen::Vector3d kGravity_W{0.0, 0.0, -9.81};

}  // namespace strider::estimation::test
