#pragma once
// Sensor models of the robot (config/robot/strider.yaml `sensors`): joint and
// ankle encoders (quantised by counts/rev, velocity by differencing), chamber
// pressure transducers (range, resolution, noise), IMU at the base origin with
// axes = B: orientation (noise + constant yaw drift), gyro and accelerometer
// (white noise std = density sqrt(rate), constant bias drawn per run). Each at
// its own rate and latency, seeded RNG. Real-time safe after construction.
#include <Eigen/Geometry>
#include <random>

#include "control/robot/robot_config.h"
#include "sim_plant/plant/plant_types.h"
#include "sim_plant/plant/sampled_channel.h"

namespace strider::plant {

/// Exact signals the sensors measure at one physics step.
struct TrueSignals {
  std::array<double, kNumHydraulic> q_rad{}, p_A_Pa{}, p_B_Pa{};
  std::array<double, kNumAnkles> ankle_q_rad{};
  Eigen::Quaterniond quat_WB{1, 0, 0, 0};
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();   ///< rad/s in B
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();      ///< specific force at the base origin in B, m/s^2
};

class SensorSuite {
 public:
  /// Setup (allocates nothing later). noise=false keeps quantisation and latency only.
  /// imu_mount_BI: the IMU's axes in B (a mounting error; identity = aligned). The IMU reports
  /// in its own axes whether or not noise is on (PlantVariation::imu_mount_BI).
  SensorSuite(const robot::SensorSpecs& specs, std::uint64_t seed, bool noise,
              const Eigen::Quaterniond& imu_mount_BI = Eigen::Quaterniond::Identity());

  /// New run at time t_s: redraw biases from the seed, clear histories, sample `s` once.
  void reset(const TrueSignals& s, double t_s);
  /// Offer the state after a physics step ending at t_s. Real-time safe.
  void update(const TrueSignals& s, double t_s);
  /// Latest released readings. Real-time safe.
  const SensorReadings& readings() const { return out_; }

  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }

 private:
  template <std::size_t N>
  struct EncoderSet {
    std::array<double, N> q{}, qd{};
  };
  using Encoders = EncoderSet<kNumHydraulic>;
  using Ankles = EncoderSet<kNumAnkles>;
  struct Pressures {
    std::array<double, kNumHydraulic> pA{}, pB{};
  };
  double gauss(double std);
  /// Quantise `q_true`, difference against `last` over `period_s`, update `last`.
  template <std::size_t N>
  EncoderSet<N> sample_encoder_set(const std::array<double, N>& q_true, EncoderSet<N>& last,
                                   double counts_per_rev, double period_s) const;
  Pressures sample_pressures(const TrueSignals& s);
  Eigen::Vector3d white(const robot::ImuChannelSpec& c);
  Eigen::Quaterniond sample_orientation(const TrueSignals& s, double t_s);
  Eigen::Vector3d sample_gyro(const TrueSignals& s);
  Eigen::Vector3d sample_accel(const TrueSignals& s);
  void publish(double t_s);
  double quantise(double q_rad, double counts_per_rev) const;
  double pressure(double p_Pa);

  robot::SensorSpecs spec_;
  std::uint64_t seed_;
  bool noise_;
  Eigen::Quaterniond mount_BI_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero(), accel_bias_ = Eigen::Vector3d::Zero();
  SampledChannel<Encoders> enc_;
  SampledChannel<Ankles> ankle_;
  SampledChannel<Pressures> pres_;
  SampledChannel<Eigen::Vector3d> gyro_, accel_;
  SampledChannel<Eigen::Quaterniond> orient_;
  Encoders last_enc_;   ///< previous quantised sample, for differencing
  Ankles last_ankle_;
  SensorReadings out_;
};

}  // namespace strider::plant
