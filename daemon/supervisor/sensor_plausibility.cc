#include "daemon/supervisor/sensor_plausibility.h"

#include <algorithm>
#include <cmath>

namespace strider::daemon {

double equal_reading_probability(double noise_std, double lsb) {
  if (!(noise_std > 0.0) || !(lsb > 0.0)) return 1.0;
  // d = difference of the two noise samples in LSB, d ~ N(0, s^2), s = sqrt(2) sigma / lsb; with
  // the true value uniform within a step both land in one step with probability max(0, 1 - |d|):
  // p = 2 Phi(1/s) - 1 - 2 s / sqrt(2 pi) (1 - exp(-1 / (2 s^2))).
  const double s = std::sqrt(2.0) * noise_std / lsb;
  const double phi = 0.5 * (1.0 + std::erf(1.0 / (s * std::sqrt(2.0))));
  return 2.0 * phi - 1.0 - 2.0 * s / std::sqrt(2.0 * M_PI) * (1.0 - std::exp(-1.0 / (2.0 * s * s)));
}

int stuck_sample_count(double noise_std_Pa, double lsb_Pa, double rate_Hz, int channels, double false_alarm_h) {
  const double p = equal_reading_probability(noise_std_Pa, lsb_Pa);
  if (!(p < 0.5)) return 0;  // too little noise to tell a frozen reading from a quiet one
  const double samples = channels * rate_Hz * false_alarm_h * 3600.0;
  // (p^2)^(N-1) x samples < 1  <=>  N - 1 > ln(samples) / (-2 ln p)
  return 1 + static_cast<int>(std::floor(std::log(samples) / (-2.0 * std::log(p)))) + 1;
}

PressurePlausibility::PressurePlausibility(const robot::RobotConfig& robot, const PressureCheckSettings& settings) {
  const robot::PressureSensorSpec& p = robot.sensors.pressure;
  // Below: cavitation legitimately reads ~0, below the return pressure; what no intact
  // transducer reads is more than its noise below its range (a 4-20 mA open wire does).
  for (int j = 0; j < robot::kNumHydraulicJoints; ++j) {
    lo_Pa_[j] = std::max(robot.actuators[j].return_pressure_Pa - settings.margin_Pa, p.min_Pa - 3.0 * p.noise_std_Pa);
    hi_Pa_[j] = robot.actuators[j].supply_pressure_Pa + settings.margin_Pa;
  }
  sensor_min_Pa_ = p.min_Pa;
  sensor_max_Pa_ = p.max_Pa;
  stuck_samples_ = stuck_sample_count(p.noise_std_Pa, std::max(p.resolution_Pa, settings.lsb_Pa), p.rate_Hz,
                                      robot::kNumHydraulicJoints, settings.stuck_false_alarm_h);
}

void PressurePlausibility::reset() {
  same_.fill(0);
  have_.fill(false);
}

const PressureFinding& PressurePlausibility::update(const controller::SensorFrame& s,
                                                    const std::array<bool, robot::kNumHydraulicJoints>& fresh) {
  out_ = PressureFinding{};
  for (int j = 0; j < robot::kNumHydraulicJoints; ++j) {
    const double a = s.p_A_Pa[j], b = s.p_B_Pa[j];
    if (out_.out_of_range_joint < 0) {
      const bool a_ok = a >= lo_Pa_[j] && a <= hi_Pa_[j], b_ok = b >= lo_Pa_[j] && b <= hi_Pa_[j];  // NaN fails
      if (!a_ok || !b_ok) {
        out_.out_of_range_joint = j;
        out_.out_of_range_Pa = a_ok ? b : a;
      }
    }
    if (!fresh[j] || stuck_samples_ <= 0) continue;
    // A reading at the transducer's range limit repeats legitimately (clamped): not counted.
    const bool clamped = a <= sensor_min_Pa_ || a >= sensor_max_Pa_ || b <= sensor_min_Pa_ || b >= sensor_max_Pa_;
    same_[j] = have_[j] && !clamped && a == last_A_[j] && b == last_B_[j] ? same_[j] + 1 : 0;
    last_A_[j] = a;
    last_B_[j] = b;
    have_[j] = true;
    if (same_[j] + 1 >= stuck_samples_ && out_.stuck_joint < 0) out_.stuck_joint = j;
  }
  return out_;
}

}  // namespace strider::daemon
