#include "sim_plant/plant/sensor_suite.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strider::plant {

SensorSuite::SensorSuite(const robot::SensorSpecs& specs, std::uint64_t seed, bool noise,
                         const Eigen::Quaterniond& imu_mount_BI)
    : spec_(specs),
      seed_(seed),
      noise_(noise),
      mount_BI_(imu_mount_BI.normalized()),
      enc_("joint_encoder", specs.joint_encoder.rate_Hz, specs.joint_encoder.latency_s),
      ankle_("ankle_encoder", specs.ankle_encoder.rate_Hz, specs.ankle_encoder.latency_s),
      pres_("pressure", specs.pressure.rate_Hz, specs.pressure.latency_s),
      gyro_("imu.gyro", specs.imu.gyro.rate_Hz, specs.imu.gyro.latency_s),
      accel_("imu.accel", specs.imu.accel.rate_Hz, specs.imu.accel.latency_s),
      orient_("imu.orientation", specs.imu.orientation.rate_Hz, specs.imu.orientation.latency_s) {}

double SensorSuite::gauss(double std) { return noise_ && std > 0.0 ? std * normal_(rng_) : 0.0; }

double SensorSuite::quantise(double q_rad, double counts_per_rev) const {
  const double lsb = 2.0 * std::numbers::pi / counts_per_rev;
  return std::round(q_rad / lsb) * lsb;
}

double SensorSuite::pressure(double p_Pa) {
  const auto& s = spec_.pressure;
  const double v = std::clamp(p_Pa + gauss(s.noise_std_Pa), s.min_Pa, s.max_Pa);
  return std::round(v / s.resolution_Pa) * s.resolution_Pa;
}

template <std::size_t N>
SensorSuite::EncoderSet<N> SensorSuite::sample_encoder_set(const std::array<double, N>& q_true, EncoderSet<N>& last,
                                                           double counts_per_rev, double period_s) const {
  EncoderSet<N> e;
  for (std::size_t i = 0; i < N; ++i) {
    e.q[i] = quantise(q_true[i], counts_per_rev);
    e.qd[i] = (e.q[i] - last.q[i]) / period_s;
  }
  last = e;
  return e;
}

SensorSuite::Pressures SensorSuite::sample_pressures(const TrueSignals& s) {
  Pressures p;
  for (int i = 0; i < kNumHydraulic; ++i) {
    p.pA[i] = pressure(s.p_A_Pa[i]);
    p.pB[i] = pressure(s.p_B_Pa[i]);
  }
  return p;
}

Eigen::Vector3d SensorSuite::white(const robot::ImuChannelSpec& c) {
  const double sd = c.noise_density * std::sqrt(c.rate_Hz);
  const double x = gauss(sd), y = gauss(sd), z = gauss(sd);
  return {x, y, z};
}

Eigen::Quaterniond SensorSuite::sample_orientation(const TrueSignals& s, double t_s) {
  // Left-multiplied heading drift (about W z) and a right-multiplied small rotation noise.
  const auto& o = spec_.imu.orientation;
  const double yaw = noise_ ? o.yaw_drift_rad_s * t_s : 0.0;
  const double x = gauss(o.noise_std_rad), y = gauss(o.noise_std_rad), z = gauss(o.noise_std_rad);
  const Eigen::Vector3d n(x, y, z);
  const Eigen::Quaterniond dn = n.norm() > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(n.norm(), n / n.norm()))
                                               : Eigen::Quaterniond::Identity();
  return (Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * s.quat_WB * mount_BI_ * dn)
      .normalized();
}

// Rates and specific force in the IMU's axes (R_BI^T times the value in B), then bias and noise.
Eigen::Vector3d SensorSuite::sample_gyro(const TrueSignals& s) {
  return mount_BI_.conjugate() * s.w_WB_B + gyro_bias_ + white(spec_.imu.gyro);
}
Eigen::Vector3d SensorSuite::sample_accel(const TrueSignals& s) {
  return mount_BI_.conjugate() * s.f_B + accel_bias_ + white(spec_.imu.accel);
}

void SensorSuite::reset(const TrueSignals& s, double t_s) {
  rng_.seed(seed_);
  normal_.reset();
  for (int k = 0; k < 3; ++k) {
    gyro_bias_[k] = gauss(spec_.imu.gyro.bias_std);
    accel_bias_[k] = gauss(spec_.imu.accel.bias_std);
  }
  // Robot at rest before t_s: previous encoder sample = present one (zero velocity),
  // every channel primed so readings are valid before the first latency elapses.
  sample_encoder_set(s.q_rad, last_enc_, spec_.joint_encoder.counts_per_rev, enc_.period_s());
  sample_encoder_set(s.ankle_q_rad, last_ankle_, spec_.ankle_encoder.counts_per_rev, ankle_.period_s());
  enc_.reset(t_s);
  ankle_.reset(t_s);
  pres_.reset(t_s);
  gyro_.reset(t_s);
  accel_.reset(t_s);
  orient_.reset(t_s);
  enc_.prime(t_s, sample_encoder_set(s.q_rad, last_enc_, spec_.joint_encoder.counts_per_rev, enc_.period_s()));
  ankle_.prime(t_s, sample_encoder_set(s.ankle_q_rad, last_ankle_, spec_.ankle_encoder.counts_per_rev, ankle_.period_s()));
  pres_.prime(t_s, sample_pressures(s));
  gyro_.prime(t_s, sample_gyro(s));
  accel_.prime(t_s, sample_accel(s));
  orient_.prime(t_s, sample_orientation(s, t_s));
  publish(t_s);
}

void SensorSuite::update(const TrueSignals& s, double t_s) {
  // Sample whatever is due, then release what has waited out its latency.
  if (enc_.due(t_s))
    enc_.push(t_s, sample_encoder_set(s.q_rad, last_enc_, spec_.joint_encoder.counts_per_rev, enc_.period_s()));
  if (ankle_.due(t_s))
    ankle_.push(t_s, sample_encoder_set(s.ankle_q_rad, last_ankle_, spec_.ankle_encoder.counts_per_rev, ankle_.period_s()));
  if (pres_.due(t_s)) pres_.push(t_s, sample_pressures(s));
  if (gyro_.due(t_s)) gyro_.push(t_s, sample_gyro(s));
  if (accel_.due(t_s)) accel_.push(t_s, sample_accel(s));
  if (orient_.due(t_s)) orient_.push(t_s, sample_orientation(s, t_s));
  enc_.release(t_s);
  ankle_.release(t_s);
  pres_.release(t_s);
  gyro_.release(t_s);
  accel_.release(t_s);
  orient_.release(t_s);
  publish(t_s);
}

void SensorSuite::publish(double t_s) {
  out_.t_s = t_s;
  out_.q_rad = enc_.value().q;
  out_.qd_rad_s = enc_.value().qd;
  out_.encoder_stamp_s = enc_.stamp_s();
  out_.ankle_q_rad = ankle_.value().q;
  out_.ankle_qd_rad_s = ankle_.value().qd;
  out_.p_A_Pa = pres_.value().pA;
  out_.p_B_Pa = pres_.value().pB;
  out_.pressure_stamp_s = pres_.stamp_s();
  out_.gyro_B_radps = gyro_.value();
  out_.gyro_stamp_s = gyro_.stamp_s();
  out_.f_B_mps2 = accel_.value();
  out_.accel_stamp_s = accel_.stamp_s();
  out_.quat_WB = orient_.value();
  out_.orientation_stamp_s = orient_.stamp_s();
}

}  // namespace strider::plant
