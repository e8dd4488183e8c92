#pragma once
// Closed-loop metrics for report.json, computed from the plant's ground truth
// (never from the estimator). Definitions in docs/scenarios.md.
#include <Eigen/Core>

#include <optional>
#include <vector>

#include "tools/scenario/gait_quality.h"
#include "tools/scenario/scenario.h"

namespace strider::scenario {

/// One ground-truth sample of the base (from the plant).
struct TruthSample {
  double t_s = 0.0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();   ///< base origin in world, m
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  ///< ZYX Euler angles of R_WB: roll, pitch, yaw
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();  ///< base origin velocity in world, m/s
};

struct DisturbanceOutcome {
  Disturbance disturbance;
  bool survived = false;                 ///< no fall before t1 + 3 s (or the end of the run)
  std::optional<double> recovery_s;      ///< time after t1 until the 0.5 s mean velocity (window after t1) is within 0.15 m/s
};

struct Metrics {
  double duration_s = 0.0;               ///< simulated time completed
  bool fell = false;                     ///< base below 0.45 m or |roll| or |pitch| > 0.8 rad
  std::optional<double> fall_time_s;
  double vx_cmd_final_mps = 0.0;
  double vx_mean_last2s_mps = 0.0;       ///< true forward speed (heading frame), mean over the last 2 s
  double vx_rms_error_mps = 0.0;         ///< after the first 2 s, heading-frame forward speed vs command
  double max_tracked_speed_mps = 0.0;    ///< see docs/scenarios.md
  double height_mean_m = 0.0, height_min_m = 0.0, height_max_m = 0.0;  ///< after the first 2 s
  double roll_abs_max_rad = 0.0, pitch_abs_max_rad = 0.0, yaw_abs_max_rad = 0.0;  ///< after 2 s; yaw vs commanded heading
  double lateral_drift_m = 0.0;          ///< final offset from the commanded path, perpendicular to the heading
  int settled_samples = 0;               ///< samples after the first 2 s (0: the run ended before; the
                                         ///< after-2 s metrics are then undefined and reported as null)
  std::vector<DisturbanceOutcome> disturbances;
  GaitQuality gait;                      ///< filled by the runner (GaitQualityMeter at the truth rate), until a fall
};

/// Fall criterion used everywhere (metrics and the runner's early stop).
bool is_fallen(const TruthSample& s);

/// Compute every metric. `samples` in time order at a fixed rate (>= 100 Hz).
Metrics compute_metrics(const Scenario& scenario, const std::vector<TruthSample>& samples);

}  // namespace strider::scenario
