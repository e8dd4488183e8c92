#pragma once
// Third-order Bezier swing-foot trajectory (paper eq. 18) in world W:
//   x(m) = (1-m)^3 p0 + 3m(1-m)^2 p1 + 3m^2(1-m) p2 + m^3 p_d,   m = t / T_swing in [0, 1]
//   p1 = [mid(p0, p_d)_xy, p0_z + H],  p2 = [p_d_xy, p0_z + H]
//   (p2_z optionally lowered to bound the touchdown speed: SwingSettings::touchdown_speed_mps;
//   p1_xy optionally at p0_xy so the x-y reference starts at rest: SwingSettings::start_at_rest).
// The x-y part may run on its own, faster clock: x_xy(m) = Bezier_xy(min(m / e, 1)) with
// e = SwingSettings::xy_end_phase, so the foot is over its target from m = e on and the rest of
// the swing is the descent (an addition to eq. 18; e = 1: one clock, the paper's curve).
// Velocity and acceleration by the chain rule (d/dt = 1/T d/dm). With p_d_z = p0_z the apex
// is p0_z + 0.75 H at m = 1/2. Replanning p_d during swing keeps position and velocity
// continuous (C1) at the replanning phase: see replan(). Past m = 1 (late touchdown) the
// foot keeps extending straight down at a constant speed. Real-time safe (no allocation).
#include <Eigen/Dense>

namespace strider::gait {

struct SwingSettings {
  double step_height_m = 0.15;          ///< H (m), section 6
  double replan_freeze_phase = 0.9;     ///< replan() is ignored from this phase on, in [0, 1)
  double late_extension_speed_mps = 0.3;///< downward speed past the nominal end (m/s), >= 0
  /// Largest downward foot speed at touchdown (m/s), >= 0; 0: the paper's p2 (p2_z = p0_z + H,
  /// which lands at 3 (H + depth) / T_sw, about 1.9 m/s). Otherwise p2_z is lowered to at most
  /// p_d_z + v T_sw / 3 (the end slope of eq. 18 is 3 (p_d - p2) / T_sw): fast lift, slow landing.
  double touchdown_speed_mps = 0.0;
  /// p1_xy = p0_xy instead of the midpoint (an addition to eq. 18). The paper's p1 makes the x-y
  /// reference start at its peak, 1.5 D / T_sw for a step of length D, from a foot that is at rest
  /// in W at lift-off; with p1_xy = p0_xy the x-y part is 3m^2 - 2m^3: it starts at rest, peaks
  /// at 1.5 D / T_sw at m = 1/2 and lands at rest, with at most 6 D / T_sw^2 of acceleration.
  bool start_at_rest = false;
  /// Swing phase e in (0, 1] at which the x-y motion ends (x-y runs on phase min(m / e, 1));
  /// 1: eq. 18 on one clock. Below 1 the foot has no horizontal speed when it lands early,
  /// at the cost of 1/e times the x-y speed and 1/e^2 times the x-y acceleration.
  double xy_end_phase = 1.0;
};

/// Desired foot point in W: position (m), velocity (m/s), acceleration (m/s^2).
struct SwingPoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
};

class SwingTrajectory {
 public:
  /// Throws std::invalid_argument (naming the field) on invalid settings.
  explicit SwingTrajectory(const SwingSettings& settings = {});

  /// New swing at lift-off from p0_W to p_d_W lasting duration_s (> 0). Real-time safe.
  void start(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& p_d_W, double duration_s);

  /// Move the target to p_d_W at phase m. The curve becomes the new Bezier plus a correction
  /// (d0 + d1 (m' - m)) b(s), s = (m' - m)/(1 - m), b = 1 - 3s^2 + 2s^3, where d0, d1 are the
  /// position and d/dm differences old - new at m: position and velocity stay continuous at m
  /// and the correction vanishes (with its slope) at touchdown, so x(1) = p_d_W exactly.
  /// Acceleration may jump at m; phases before m then read the new Bezier (no history kept).
  /// With xy_end_phase e < 1 the x-y part is corrected the same way at its own phase m / e.
  /// Ignored (returns false) once m / e >= replan_freeze_phase (m >= replan_freeze_phase for e = 1).
  bool replan(const Eigen::Vector3d& p_d_W, double m);

  /// Point at phase m (clamped to [0, 1]). Real-time safe.
  SwingPoint evaluate(double m) const;
  /// Point late_s seconds past the nominal end: p_d lowered at late_extension_speed_mps.
  SwingPoint evaluate_late(double late_s) const;

  const Eigen::Vector3d& p0() const { return p0_; }
  const Eigen::Vector3d& p1() const { return p1_; }
  const Eigen::Vector3d& p2() const { return p2_; }
  const Eigen::Vector3d& p_d() const { return pd_; }
  double duration_s() const { return duration_s_; }

 private:
  /// Bezier only (no correction): position, d/dm, d2/dm2.
  void bezier(double m, Eigen::Vector3d& x, Eigen::Vector3d& dx, Eigen::Vector3d& ddx) const;
  /// Bezier plus the replanning correction of the components in `mask` (1 or 0 each), all at
  /// shape phase u, the correction starting at m_r: position, d/du, d2/du2 (masked components).
  void shape(double u, double m_r, const Eigen::Vector3d& mask, Eigen::Vector3d& x, Eigen::Vector3d& dx,
             Eigen::Vector3d& ddx) const;
  /// Shape phase of the x-y part at swing phase m, and d u / d m.
  double xy_phase(double m) const;
  double xy_rate(double m) const;
  void set_control_points(const Eigen::Vector3d& p_d_W);

  SwingSettings settings_;
  Eigen::Vector3d p0_ = Eigen::Vector3d::Zero(), p1_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2_ = Eigen::Vector3d::Zero(), pd_ = Eigen::Vector3d::Zero();
  double duration_s_ = 0.25;
  // Replanning correction (zero until the first replan); its start in each part's phase.
  double m_replan_ = 0.0, u_replan_xy_ = 0.0;
  Eigen::Vector3d d0_ = Eigen::Vector3d::Zero(), d1_ = Eigen::Vector3d::Zero();
};

}  // namespace strider::gait
