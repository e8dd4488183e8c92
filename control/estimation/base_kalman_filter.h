#pragma once
// Base position and velocity by a linear Kalman filter fusing IMU acceleration
// with stance-leg kinematics (paper section 4, Fig. 3; docs/estimation.md §2).
//
//   state x (15) = [p_WB (3), v_WB_W (3), p_WF0 (3), p_WF1 (3), b_a_B (3)]
//   process     a_W = R_WB (f_B - b_a_B) + g_W;  p += v dt + a dt^2/2;  v += a dt;
//               feet and accel bias are random walks (swing feet: inflated noise, they float)
//   measurements, every foot:    p_WF - p_WB = R_WB p_BF_B                 (leg kinematics)
//                 stance feet:   v_WB_W = -R_WB (w_WB_B x p_BF_B + v_BF_B) (foot at rest)
//                                p_WF.z = ground_height_m                  (soft height anchor)
//   slip gate: a stance foot whose velocity innovation fails a chi-square test against the
//               IMU prediction is taken as moving for that tick (no velocity row, no anchor,
//               swing random walk): a slipping or rocking foot does not drag the base along.
// R_WB and w_WB_B come from the OrientationFilter, so the model is linear in x
// (time-varying F through R_WB). Covariance update in Joseph form.
// Lifecycle: construct (validates settings, may throw), update() at 1 kHz: real
// time safe (fixed-size Eigen, no allocation, no throw, status codes).
#include "control/estimation/estimator_status.h"
#include "control/estimation/foot_kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <cstdint>

namespace strider::estimation {

/// Noise and behaviour of the filter. Densities are continuous-time (per sqrt(Hz)); defaults in docs/estimation.md.
struct BaseKalmanFilterSettings {
  double accel_noise_mps2_rtHz = 0.3;       ///< acceleration process noise density (sensor + vibration), m/s^2/sqrt(Hz)
  double accel_bias_rw_mps3_rtHz = 1e-3;    ///< accel-bias random walk, m/s^3/sqrt(Hz); used if estimate_accel_bias
  double foot_stance_rw_mps_rtHz = 2e-3;    ///< stance-foot drift (micro-slip, rolling), m/s/sqrt(Hz)
  double foot_swing_rw_mps_rtHz = 2.0;      ///< swing-foot random walk (makes it float), m/s/sqrt(Hz)
  double kin_position_sigma_m = 0.005;      ///< leg-kinematics position noise per sample (encoders, link lengths), m
  double kin_velocity_sigma_mps = 0.05;     ///< stance foot-velocity noise per sample (encoder rates, gyro x lever), m/s
  double foot_height_sigma_m = 0.02;        ///< soft ground-height anchor of stance feet, per sample, m; <= 0: off
  double ground_height_m = 0.0;             ///< height of the ground plane the anchor pulls stance feet to, m
  double stance_threshold = 0.5;            ///< stance_probability at or above which a foot is in stance
  double velocity_gate_chi2 = 16.3;         ///< chi-square (3 dof) bound on a stance foot's velocity innovation
                                            ///< (16.3: 0.1 % false alarms); above: slipping this tick; <= 0: off
  int max_gated_ticks = 50;                 ///< when no stance foot passes the gate, a foot gated this many ticks
                                            ///< in a row is accepted (the prior is then the suspect), >= 1
  bool estimate_accel_bias = true;          ///< false: b_a stays 0 (its covariance is 0)
  double initial_position_sigma_m = 0.01;   ///< initial std of p_WB and of the feet, m
  double initial_velocity_sigma_mps = 0.5;  ///< initial std of v_WB_W, m/s
  double initial_accel_bias_sigma_mps2 = 0.3;  ///< initial std of b_a (~30 mg, MEMS offset spec), m/s^2
  double initial_height_m = 0.75;           ///< base height used at initialisation when no foot is in stance, m
  double max_dt_s = 0.1;                    ///< larger or non-positive dt is rejected as bad input, s
  double max_specific_force_mps2 = 160.0;   ///< |f_B| per axis above this (16 g, a MEMS range) is bad input
  double max_foot_distance_m = 2.0;         ///< |p_BF_B| above this (beyond any leg) is bad input
  double max_foot_speed_mps = 30.0;         ///< |v_BF_B| above this is bad input
  int max_consecutive_bad_inputs = 20;      ///< after this many skipped ticks in a row the filter re-initialises
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};  ///< m/s^2
};

/// Throws std::invalid_argument naming the field and the expected range.
void validate(const BaseKalmanFilterSettings& s);

class BaseKalmanFilter {
 public:
  static constexpr int kDim = 15;
  static constexpr int kMaxMeas = kNumFeet * 7;  ///< 3 position + 3 velocity + 1 height per foot
  using StateVector = Eigen::Matrix<double, kDim, 1>;
  using StateMatrix = Eigen::Matrix<double, kDim, kDim>;
  /// Indices of the blocks in x.
  static constexpr int kP = 0, kV = 3, kFoot0 = 6, kBias = 12;
  static constexpr int foot_index(int i) { return kFoot0 + 3 * i; }

  explicit BaseKalmanFilter(BaseKalmanFilterSettings settings = {});

  /// Set the state: p_WB, v_WB_W, feet at p_WB + R_WB p_BF_B, zero accel bias, initial covariance. Real-time safe.
  void reset(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const Eigen::Matrix3d& R_WB,
             const FeetKinematics& feet);

  /// One 1 kHz tick: predict with the IMU specific force f_B (m/s^2, in B) over dt, then correct with
  /// the feet. R_WB, w_WB_B from the OrientationFilter. Uninitialised: initialises from the feet
  /// (stance feet on the ground, x-y kept) and returns kInitialized. Real-time safe.
  EstimatorStatus update(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B, const Eigen::Vector3d& f_B_mps2,
                         const FeetKinematics& feet, double dt_s);

  bool initialized() const { return initialized_; }
  Eigen::Vector3d p_WB() const { return x_.segment<3>(kP); }          ///< m
  Eigen::Vector3d v_WB_W() const { return x_.segment<3>(kV); }        ///< m/s
  Eigen::Vector3d p_WF(int foot) const { return x_.segment<3>(foot_index(foot)); }  ///< m
  Eigen::Vector3d accel_bias_B() const { return x_.segment<3>(kBias); }  ///< m/s^2
  const StateVector& x() const { return x_; }
  const StateMatrix& P() const { return P_; }
  StateVector covariance_diagonal() const { return P_.diagonal(); }
  /// Linear acceleration of the base used in the last prediction, a_W = R (f - b) + g, m/s^2.
  const Eigen::Vector3d& a_WB_W() const { return a_WB_W_; }
  int last_measurement_count() const { return last_meas_count_; }
  /// Foot taken as at rest in the last update (in stance and through the slip gate).
  bool foot_at_rest(int foot) const { return at_rest_[foot]; }
  /// Stance-foot ticks rejected by the slip gate since construction.
  std::uint64_t gated_count() const { return gated_count_; }
  std::uint64_t bad_input_count() const { return bad_input_count_; }
  std::uint64_t reset_count() const { return reset_count_; }
  const BaseKalmanFilterSettings& settings() const { return settings_; }

 private:
  using MeasMatrix = Eigen::Matrix<double, Eigen::Dynamic, kDim, Eigen::ColMajor, kMaxMeas, kDim>;
  using MeasVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxMeas, 1>;
  using InnovMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxMeas, kMaxMeas>;
  using GainMatrix = Eigen::Matrix<double, kDim, Eigen::Dynamic, Eigen::ColMajor, kDim, kMaxMeas>;

  bool input_ok(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B, const Eigen::Vector3d& f_B,
                const FeetKinematics& feet, double dt_s) const;
  void initialize_from_feet(const Eigen::Matrix3d& R_WB, const FeetKinematics& feet);
  void classify_feet(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B, const FeetKinematics& feet,
                     double dt_s);
  Eigen::Vector3d kinematic_velocity(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B,
                                     const FootKinematics& f) const;
  void predict(const Eigen::Matrix3d& R_WB, double dt_s);
  void correct(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_WB_B, const FeetKinematics& feet);
  StateMatrix initial_covariance() const;

  BaseKalmanFilterSettings settings_;
  bool initialized_ = false;
  StateVector x_ = StateVector::Zero();
  StateMatrix P_ = StateMatrix::Zero();
  StateVector x_good_ = StateVector::Zero();  ///< last finite state, restored on a numerical fault
  Eigen::Vector3d a_WB_W_ = Eigen::Vector3d::Zero();
  int consecutive_bad_ = 0;
  int last_meas_count_ = 0;
  std::array<bool, kNumFeet> at_rest_{};
  std::array<int, kNumFeet> gated_ticks_{};
  std::uint64_t gated_count_ = 0;
  std::uint64_t bad_input_count_ = 0;
  std::uint64_t reset_count_ = 0;

  // Workspace (fixed maximum sizes: no heap).
  StateMatrix F_, Q_, A_;
  MeasMatrix H_;
  MeasVector z_, r_;
  InnovMatrix S_;
  GainMatrix K_, PHt_;
  Eigen::LDLT<InnovMatrix> ldlt_;
};

}  // namespace strider::estimation
