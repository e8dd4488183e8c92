#pragma once
// Runs the StateEstimator over a SyntheticWalk at 1 kHz and collects error statistics
// against the truth (shared by the filter tests).
#include "control/estimation/state_estimator.h"
#include "synthetic_walk.h"

namespace strider::estimation::test {

struct RunOptions {
  double duration_s = 20.0;
  double settle_s = 1.0;                 ///< errors are accumulated after this time
  unsigned seed = 1;
  bool start_at_truth = true;            ///< reset_base to the true p, v after the first tick
  Eigen::Vector3d p_offset = Eigen::Vector3d::Zero();  ///< added to the start position
  Eigen::Vector3d v_offset = Eigen::Vector3d::Zero();  ///< added to the start velocity
};

struct RunStats {
  double v_rms_mps = 0.0;        ///< RMS of |v_est - v_true| (3-D) after settle_s
  Eigen::Vector3d v_mean_err = Eigen::Vector3d::Zero();  ///< mean of v_est - v_true after settle_s
  double z_rms_m = 0.0;          ///< RMS base-height error after settle_s
  Eigen::Vector3d p_err_final = Eigen::Vector3d::Zero(); ///< p_est - p_true at the end
  double p_xy_err_max_m = 0.0;   ///< max horizontal error after settle_s (offset removed)
  Eigen::Vector3d accel_bias_final = Eigen::Vector3d::Zero();
  int non_ok_ticks = 0;          ///< ticks whose status was not kOk (after the first)
};

RunStats run_estimator(StateEstimator& est, const SyntheticWalk& walk, const SensorNoise& noise, const RunOptions& o);

}  // namespace strider::estimation::test
