#include "estimator_run.h"

#include <algorithm>
#include <cmath>

namespace strider::estimation::test {

RunStats run_estimator(StateEstimator& est, const SyntheticWalk& walk, const SensorNoise& noise, const RunOptions& o) {
  SensorSynth sensors(noise, o.seed);
  const double dt = 1e-3;
  const int steps = static_cast<int>(std::lround(o.duration_s / dt));
  RunStats st;
  double sv = 0.0, sz = 0.0;
  int n = 0;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const Truth x = walk.truth(t);
    const FeetKinematics feet = sensors.feet(x);
    const EstimatorStatus s = est.update(sensors.imu(x, t), feet, dt);
    if (k == 0 && o.start_at_truth) est.reset_base(x.p_WB + o.p_offset, x.v_WB_W + o.v_offset, feet);
    if (k > 0 && s != EstimatorStatus::kOk) ++st.non_ok_ticks;
    const BaseState& e = est.state();
    st.p_err_final = e.p_WB - x.p_WB;
    if (t < o.settle_s) continue;
    const Eigen::Vector3d dv = e.v_WB_W - x.v_WB_W;
    sv += dv.squaredNorm();
    st.v_mean_err += dv;
    sz += std::pow(e.p_WB.z() - x.p_WB.z(), 2);
    st.p_xy_err_max_m = std::max(st.p_xy_err_max_m, (st.p_err_final - o.p_offset).head<2>().norm());
    ++n;
  }
  st.v_rms_mps = std::sqrt(sv / n);
  st.v_mean_err /= n;
  st.z_rms_m = std::sqrt(sz / n);
  st.accel_bias_final = est.state().accel_bias_B;
  return st;
}

}  // namespace strider::estimation::test
