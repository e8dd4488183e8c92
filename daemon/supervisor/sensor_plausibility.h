#pragma once
// Plausibility of the chamber-pressure readings, checked each servo tick (docs/safety.md):
//  - stuck sensor: both chamber pressures of a joint bit-identical for stuck_samples()
//    consecutive fresh samples while the transducer has noise of several LSB (the node
//    still sends, its counter advancing; a frozen ADC or a firmware hang);
//  - out of range: a chamber pressure above the supply pressure of config/robot/<robot>.yaml
//    by more than a margin (overpressure, transducer offset), or below the return pressure
//    by more than the margin and below the transducer's range by more than 3 noise sigma
//    (cavitation reads ~0 legitimately; a 4-20 mA transducer on an open wire reads below range).
// Construction is set-up; update() is real-time safe (fixed-size state).
#include <array>

#include "control/controller/stage_types.h"
#include "control/robot/robot_config.h"

namespace strider::daemon {

struct PressureCheckSettings {
  double margin_Pa = 2.0e6;             ///< safety.pressure_margin_Pa: beyond [return, supply] by more than this
  double stuck_false_alarm_h = 1000.0;  ///< safety.stuck_false_alarm_h: expected hours between false stuck alarms
  double lsb_Pa = 0.0;                  ///< reading step: max(transducer resolution, CAN field scale)
};

/// Probability that two readings of a constant pressure are equal: Gaussian noise of
/// noise_std (same unit as lsb) quantised to lsb, the true value uniform within a step.
double equal_reading_probability(double noise_std, double lsb);
/// The smallest N with (p^2)^(N-1) x channels x rate x false-alarm interval < 1 (p from
/// equal_reading_probability; both chambers of a joint must repeat); 0 (check off) without noise.
int stuck_sample_count(double noise_std_Pa, double lsb_Pa, double rate_Hz, int channels, double false_alarm_h);

struct PressureFinding {
  int stuck_joint = -1;       ///< joint whose pressures repeated stuck_samples() times
  int out_of_range_joint = -1;
  double out_of_range_Pa = 0.0;  ///< that reading
};

class PressurePlausibility {
 public:
  PressurePlausibility(const robot::RobotConfig& robot, const PressureCheckSettings& settings);

  /// One tick: `fresh[j]` when joint j's node answered this cycle (a missing node keeps its
  /// old values, which is the node-silent check's business). Real-time safe.
  const PressureFinding& update(const controller::SensorFrame& s, const std::array<bool, robot::kNumHydraulicJoints>& fresh);
  /// Forget the repeat counts (nodes restarted).
  void reset();

  int stuck_samples() const { return stuck_samples_; }

 private:
  std::array<double, robot::kNumHydraulicJoints> lo_Pa_{}, hi_Pa_{};
  double sensor_min_Pa_ = 0.0, sensor_max_Pa_ = 0.0;
  int stuck_samples_ = 0;
  std::array<int, robot::kNumHydraulicJoints> same_{};  ///< consecutive fresh samples equal to the previous one
  std::array<double, robot::kNumHydraulicJoints> last_A_{}, last_B_{};
  std::array<bool, robot::kNumHydraulicJoints> have_{};
  PressureFinding out_;
};

}  // namespace strider::daemon
