#include "tools/scenario/metrics.h"

#include <algorithm>
#include <cmath>

namespace strider::scenario {
namespace {

constexpr double kSettleTime_s = 2.0;      // transients at start-up are not judged
constexpr double kTrackWindow_s = 1.0;     // moving-average window for tracking
constexpr double kTrackTol_mps = 0.15;     // tracking tolerance
constexpr double kRecoveryHorizon_s = 3.0;
constexpr double kRecoveryWindow_s = 0.5;  // one stride: averages the in-step speed oscillation

double wrap_pi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Commanded heading and path, integrated from the command profile at the sample times.
struct CommandTrace {
  std::vector<double> vx, vy, yaw, x, y;
};

CommandTrace integrate_command(const Scenario& sc, const std::vector<TruthSample>& s) {
  CommandTrace c;
  const std::size_t n = s.size();
  c.vx.resize(n); c.vy.resize(n); c.yaw.resize(n); c.x.resize(n); c.y.resize(n);
  double yaw = s.empty() ? 0.0 : s.front().rpy_rad.z();
  double x = s.empty() ? 0.0 : s.front().p_WB.x();
  double y = s.empty() ? 0.0 : s.front().p_WB.y();
  for (std::size_t i = 0; i < n; ++i) {
    const VelocityCommand v = sc.command.at(s[i].t_s);
    if (i > 0) {
      const double dt = s[i].t_s - s[i - 1].t_s;
      x += dt * (std::cos(yaw) * v.vx_mps - std::sin(yaw) * v.vy_mps);
      y += dt * (std::sin(yaw) * v.vx_mps + std::cos(yaw) * v.vy_mps);
      yaw += dt * v.wz_radps;
    }
    c.vx[i] = v.vx_mps; c.vy[i] = v.vy_mps; c.yaw[i] = yaw; c.x[i] = x; c.y[i] = y;
  }
  return c;
}

// Trailing moving average over `window_s` of a series sampled at s[i].t_s.
std::vector<double> moving_average(const std::vector<TruthSample>& s, const std::vector<double>& v,
                                   double window_s = kTrackWindow_s) {
  std::vector<double> out(v.size());
  double sum = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    while (s[i].t_s - s[j].t_s > window_s) sum -= v[j++];
    out[i] = sum / static_cast<double>(i - j + 1);
  }
  return out;
}

}  // namespace

bool is_fallen(const TruthSample& s) {
  return s.p_WB.z() < 0.45 || std::abs(s.rpy_rad.x()) > 0.8 || std::abs(s.rpy_rad.y()) > 0.8;
}

Metrics compute_metrics(const Scenario& sc, const std::vector<TruthSample>& s) {
  Metrics m;
  if (s.empty()) return m;
  const std::size_t n = s.size();
  m.duration_s = s.back().t_s;
  const CommandTrace cmd = integrate_command(sc, s);

  // True velocity in the commanded heading frame.
  std::vector<double> vx(n), vy(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double c = std::cos(cmd.yaw[i]), sn = std::sin(cmd.yaw[i]);
    vx[i] = c * s[i].v_WB_W.x() + sn * s[i].v_WB_W.y();
    vy[i] = -sn * s[i].v_WB_W.x() + c * s[i].v_WB_W.y();
  }
  std::size_t end = n;  // samples judged: up to the fall
  for (std::size_t i = 0; i < n; ++i) {
    if (is_fallen(s[i])) {
      m.fell = true;
      m.fall_time_s = s[i].t_s;
      end = i + 1;
      break;
    }
  }

  m.vx_cmd_final_mps = cmd.vx[end - 1];
  // Mean forward speed over the last 2 s of what was run.
  {
    double sum = 0.0;
    int cnt = 0;
    for (std::size_t i = 0; i < end; ++i)
      if (s[i].t_s >= s[end - 1].t_s - 2.0) { sum += vx[i]; ++cnt; }
    m.vx_mean_last2s_mps = cnt ? sum / cnt : 0.0;
  }

  // Errors, height and attitude after the settling time.
  double err2 = 0.0, hsum = 0.0;
  int cnt = 0;
  m.height_min_m = 1e9;
  m.height_max_m = -1e9;
  for (std::size_t i = 0; i < end; ++i) {
    if (s[i].t_s < kSettleTime_s) continue;
    err2 += (vx[i] - cmd.vx[i]) * (vx[i] - cmd.vx[i]);
    hsum += s[i].p_WB.z();
    m.height_min_m = std::min(m.height_min_m, s[i].p_WB.z());
    m.height_max_m = std::max(m.height_max_m, s[i].p_WB.z());
    m.roll_abs_max_rad = std::max(m.roll_abs_max_rad, std::abs(s[i].rpy_rad.x()));
    m.pitch_abs_max_rad = std::max(m.pitch_abs_max_rad, std::abs(s[i].rpy_rad.y()));
    m.yaw_abs_max_rad = std::max(m.yaw_abs_max_rad, std::abs(wrap_pi(s[i].rpy_rad.z() - cmd.yaw[i])));
    ++cnt;
  }
  m.settled_samples = cnt;
  if (cnt) {
    m.vx_rms_error_mps = std::sqrt(err2 / cnt);
    m.height_mean_m = hsum / cnt;
  } else {
    m.height_min_m = m.height_max_m = s[end - 1].p_WB.z();
  }

  // Max tracked speed: the highest commanded forward speed reached while the 1 s
  // mean of the true speed stayed within tolerance of the 1 s mean of the command
  // at every instant so far (after the first window), and the robot was up.
  const std::vector<double> vx_ma = moving_average(s, vx);
  const std::vector<double> vy_ma = moving_average(s, vy);
  const std::vector<double> cx_ma = moving_average(s, cmd.vx);
  const std::vector<double> cy_ma = moving_average(s, cmd.vy);
  for (std::size_t i = 0; i < end; ++i) {
    if (s[i].t_s < kTrackWindow_s) continue;
    if (std::abs(vx_ma[i] - cx_ma[i]) > kTrackTol_mps) break;
    if (m.fell && i + 1 == end) break;
    m.max_tracked_speed_mps = std::max(m.max_tracked_speed_mps, cmd.vx[i]);
  }

  // Lateral drift: final offset from the commanded path, perpendicular to the heading.
  {
    const std::size_t i = end - 1;
    const double ex = s[i].p_WB.x() - cmd.x[i], ey = s[i].p_WB.y() - cmd.y[i];
    m.lateral_drift_m = -std::sin(cmd.yaw[i]) * ex + std::cos(cmd.yaw[i]) * ey;
  }

  // Recovery: the first instant whose whole (one-stride) averaging window lies
  // after the end of the push and whose mean velocity error is within tolerance.
  const std::vector<double> vx_rw = moving_average(s, vx, kRecoveryWindow_s);
  const std::vector<double> vy_rw = moving_average(s, vy, kRecoveryWindow_s);
  const std::vector<double> cx_rw = moving_average(s, cmd.vx, kRecoveryWindow_s);
  const std::vector<double> cy_rw = moving_average(s, cmd.vy, kRecoveryWindow_s);
  for (const Disturbance& d : sc.disturbances) {
    DisturbanceOutcome o;
    o.disturbance = d;
    const double horizon = std::min(d.t1_s + kRecoveryHorizon_s, s.back().t_s);
    o.survived = d.t0_s <= s.back().t_s && !(m.fell && *m.fall_time_s <= horizon);
    for (std::size_t i = 0; i < end; ++i) {
      if (s[i].t_s < d.t1_s + kRecoveryWindow_s) continue;
      if (std::abs(vx_rw[i] - cx_rw[i]) <= kTrackTol_mps && std::abs(vy_rw[i] - cy_rw[i]) <= kTrackTol_mps) {
        o.recovery_s = s[i].t_s - d.t1_s;
        break;
      }
    }
    m.disturbances.push_back(o);
  }
  return m;
}

}  // namespace strider::scenario
