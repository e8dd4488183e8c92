#include "control/controller/load_controller_settings.h"

#include "control/gait/swing_trajectory.h"
#include "control/yaml/strict_yaml.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <span>
#include <variant>

namespace strider::controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// Binding table: key path -> field of one ControllerSettings, with its range and comment.

/// Allowed interval of a number (or of every element of a vector); NaN and inf never inside.
using Range = yaml::Range;

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  return std::string(buf, r.ptr);
}

/// "a finite number > 0", "an integer in [1, 20]", ...
std::string describe(const Range& r, const char* noun) {
  std::string s = std::string(noun);
  if (r.lo == -kInf && r.hi == kInf) return s;
  if (r.hi == kInf) return s + (r.lo_open ? " > " : " >= ") + number_text(r.lo);
  if (r.lo == -kInf) return s + (r.hi_open ? " < " : " <= ") + number_text(r.hi);
  return s + " in " + (r.lo_open ? "(" : "[") + number_text(r.lo) + ", " + number_text(r.hi) + (r.hi_open ? ")" : "]");
}

const Range kAny{};
const Range kPositive{0.0, kInf, true, false};
const Range kNonNegative{0.0, kInf, false, false};
const Range kUnit{0.0, 1.0, false, false};
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }

struct VectorTarget {
  double* data;
  int size;
};
using Target = std::variant<double*, int*, bool*, VectorTarget, LowerLayer*>;

struct Binding {
  std::string key;  ///< full key path, groups joined by '.'
  Target target;
  Range range;      ///< numbers and vector elements only
  std::string doc;  ///< one line: units, meaning, paper equation / section 6 source
};

Binding field(std::string key, double& v, Range r, std::string doc) { return {std::move(key), &v, r, std::move(doc)}; }
Binding field(std::string key, int& v, Range r, std::string doc) { return {std::move(key), &v, r, std::move(doc)}; }
Binding field(std::string key, bool& v, std::string doc) { return {std::move(key), &v, kAny, std::move(doc)}; }
Binding field(std::string key, LowerLayer& v, std::string doc) { return {std::move(key), &v, kAny, std::move(doc)}; }
template <int N>
Binding field(std::string key, Eigen::Matrix<double, N, 1>& v, Range r, std::string doc) {
  return {std::move(key), VectorTarget{v.data(), N}, r, std::move(doc)};
}

/// YAML names of LowerLayer.
const std::pair<LowerLayer, const char*> kLowerLayerNames[] = {
    {LowerLayer::kThoc, "mpc_thoc"}, {LowerLayer::kJacobianTranspose, "lmpc"}};

/// Comments printed above each group by the dump.
const std::map<std::string, std::string> kGroupDocs = {
    {"mpc", "Single-rigid-body MPC, paper section 5.1 (eq. 11-16), gains from section 6."},
    {"gait", "Gait scheduler: alternating single support (time-sharing control), section 6."},
    {"foot_placement", "Raibert foot placement, eq. 17."},
    {"swing", "Bezier swing trajectory, eq. 18."},
    {"landing", "Foot reference after a kinematic touchdown until force contact (gait.landing_max_s > 0; not in the paper)."},
    {"stance_trust", "Estimator trust in a stance foot being at rest, from the gait timing (docs/estimation.md)."},
    {"thoc", "Task-hierarchical whole-body QP (THOC), section 5.3 (eq. 19-32), gains section 6 / docs/thoc.md."},
    {"lmpc", "LMPC baseline lower layer (lower_layer: lmpc): stance tau = -J' f_mpc + h, swing task-space PD."},
    {"posture_integral", "Roll/pitch/yaw integral action into THOC's posture task (eq. 24), mpc_thoc only."},
    {"ankle", "Passive-ankle foot-pitch motor: keeps the strip foot level in swing, limp in stance."},
    {"estimator", "State estimator (section 4, docs/estimation.md)."},
    {"estimator.orientation", "Complementary orientation filter (IMU -> R_WB, gyro bias)."},
    {"estimator.base", "Linear Kalman filter for base position / velocity, feet and accel bias (section 4, Fig. 3)."},
    {"contact_force", "Contact wrench from joint torques (eq. 10 actuated rows) and contact flag with hysteresis."},
};

/// The table for one settings object. Order = YAML order of the dump; each group contiguous.
std::vector<Binding> bind(ControllerSettings& s) {
  auto& m = s.mpc;
  auto& g = s.gait;
  auto& fp = s.foot_placement;
  auto& sw = s.swing;
  auto& ld = s.landing;
  auto& st = s.stance_trust;
  auto& t = s.thoc;
  auto& l = s.lmpc;
  auto& a = s.ankle;
  auto& o = s.estimator.orientation;
  auto& b = s.estimator.base;
  auto& c = s.contact_force;
  return {
      field("lower_layer", s.lower_layer, "lower layer: mpc_thoc (THOC, section 5.3) | lmpc (J' f baseline, section 6)"),
      field("servo_period_s", s.servo_period_s, kPositive, "s, servo + estimation period (1 kHz)"),
      field("thoc_divider", s.thoc_divider, closed(1, 1000), "servo ticks per THOC update (2: 500 Hz)"),
      field("mpc_divider", s.mpc_divider, closed(1, 1000),
            "servo ticks per MPC update (10: 100 Hz); servo_period_s * mpc_divider must equal mpc.dt_s"),
      field("height_m", s.height_m, kPositive, "m, default desired base height (0.75 m nominal)"),
      field("sole_height_m", s.sole_height_m, kNonNegative,
            "m, ankle axis above the sole (estimator.base.ground_height_m is set separately)"),
      field("max_yaw_lead_rad", s.max_yaw_lead_rad, kPositive, "rad, desired yaw kept within this of the estimate"),
      field("max_height_error_m", s.max_height_error_m, kNonNegative,
            "m, MPC and THOC height reference = commanded height clamped to the estimate +- this; 0: the commanded height"),
      field("min_step_width_m", s.min_step_width_m, kNonNegative,
            "m, lateral distance kept between the feet in the heading frame (foothold clamp after eq. 17)"),
      field("touchdown_clearance_m", s.touchdown_clearance_m, kNonNegative,
            "m, swing contact accepted only this close to the stance foot's height"),
      field("ground_contact_clearance_m", s.ground_contact_clearance_m, closed(-1, 0.1),
            "m, a swing foot this close to the stance foot's height is touched down (kinematic evidence); negative: that far below; -1: off"),
      field("stance_trust_from_contact_force", s.stance_trust_from_contact_force,
            "scale the filter's stance weight by the force-based contact probability (with the momentum observer)"),
      field("subtract_seal_friction", s.subtract_seal_friction,
            "joint torque from pressures less the actuators' modelled seal friction; false: pressures only"),
      field("swing_friction_compensation", s.swing_friction_compensation, closed(0, 1),
            "fraction of the actuators' modelled seal friction added to a swing leg's force set-point (stance legs: the robot's servo_law.friction_compensation)"),
      field("swing_flow_reference", s.swing_flow_reference, closed(0, 1),
            "share of a swing joint's flow-compensation velocity taken from the swing reference (the rest: measured); 0: measured only"),
      field("stance_flow_reference", s.stance_flow_reference, closed(0, 1),
            "share of a stance joint's flow-compensation velocity taken from the plan (the foot held still under the planned base twist; the rest: measured); 0: measured only"),
      field("swing_yaw_lead_s", s.swing_yaw_lead_s, closed(0, 1),
            "s, a swing foot's yaw target leads the desired heading by the desired yaw rate times this; 0: the present desired heading"),
      field("command_accel_share", s.command_accel_share, closed(0, 1),
            "share of mu g (the MPC's mu), per heading-frame axis, at which the tracked walking command may follow the operator's; 0: the command as given"),
      field("rolling_foot_odometry", s.rolling_foot_odometry,
            "leg odometry: the foot rolls on its sole about its long axis, the ankle moving at w_roll x sole_height_m; false: ankle at rest in stance"),
      field("plan_next_while_swinging", s.plan_next_while_swinging,
            "plan eq. 17 for the stance leg during the other's swing, so its swing starts toward a foothold"),
      field("foot_placement_predict_touchdown", s.foot_placement_predict_touchdown,
            "eq. 17 at the base position predicted for the touchdown (p + v t_left); false: the present one (paper)"),
      field("walk_start_s", s.walk_start_s, kNonNegative, "s, double support after reset before the first step"),

      field("mpc.dt_s", m.dt_s, kPositive, "s, MPC step and period (eq. 12 discretisation), section 6: 0.01"),
      field("mpc.horizon_prediction", m.horizon_prediction, closed(1, mpc::kMaxHorizon),
            "steps, prediction horizon N_p (eq. 13), section 6: 3"),
      field("mpc.horizon_control", m.horizon_control, closed(1, mpc::kMaxHorizon),
            "moves, control horizon N_c <= N_p (eq. 13), section 6: 1"),
      field("mpc.mass_kg", m.mass_kg, kPositive, "kg, SRB mass m (eq. 11): the whole robot, the feet carry it"),
      field("mpc.inertia_diag_B_kgm2", m.inertia_diag_B_kgm2, kPositive,
            "kg m^2, SRB inertia diagonal about the CoM, yaw-aligned body frame (eq. 11), from the URDF"),
      field("mpc.gravity_mps2", m.gravity_mps2, kPositive, "m/s^2, gravity magnitude (13th state, eq. 12)"),
      field("mpc.q_diag", m.q_diag, kNonNegative,
            "state weights Q diagonal (eq. 13a) [rpy, p_WB, w_WB_W, v_WB_W, g], section 6"),
      field("mpc.r_diag", m.r_diag, kPositive,
            "input weights R diagonal (eq. 13a) [tau_yaw, f_x, f_y, f_z] left then right, section 6: 0.1"),
      field("mpc.r_about_weight_share", m.r_about_weight_share,
            "true: input cost ||u - u_weight||_R about the stance weight share; false: ||u||_R as in eq. 13a"),
      field("mpc.mu", m.mu, kPositive, "friction coefficient (eq. 14b-c), section 6: 0.6"),
      field("mpc.fore_aft_mu_scale", m.fore_aft_mu_scale, kPositive,
            "|f_x| <= scale mu f_z, lateral rows keep mu (rectangular pyramid; corner inside the ground cone if mu^2 (1 + scale^2) <= mu_g^2); 1: eq. 14b"),
      field("mpc.fz_min_N", m.fz_min_N, kNonNegative, "N, normal force lower bound (eq. 14a)"),
      field("mpc.fz_max_N", m.fz_max_N, kPositive, "N, normal force upper bound (eq. 14a), section 6: 600"),
      field("mpc.l_toe_m", m.l_toe_m, kPositive, "m, ankle projection to the toe contact (eq. 14c)"),
      field("mpc.l_heel_m", m.l_heel_m, kPositive, "m, ankle projection to the heel contact (eq. 14c)"),

      field("gait.swing_duration_s", g.swing_duration_s, open_closed(0.0, 0.25),
            "s, swing duration T_sw (eq. 18 phase m = t / T_sw), section 6: at most 0.25"),
      field("gait.stance_duration_s", g.stance_duration_s, kPositive,
            "s, stance duration of one leg, >= swing; double support (stance - swing) / 2 after touchdown"),
      field("gait.early_touchdown_phase", g.early_touchdown_phase, kUnit,
            "swing phase from which a contact ends the swing early (before: scuff, ignored)"),
      field("gait.expected_touchdown_phase", g.expected_touchdown_phase, open_closed(0.0, 1.0),
            "swing phase at which touchdown is expected (contact prediction, lift-off timing, eq. 17 timing; not in the paper); 1: the nominal end"),
      field("gait.late_touchdown_max_s", g.late_touchdown_max_s, kNonNegative,
            "s, longest wait for contact past the nominal swing end before stance is forced"),
      field("gait.contact_on_N", g.contact_on_N, kNonNegative, "N, estimated f_z above which a swing foot is in contact"),
      field("gait.contact_off_N", g.contact_off_N, kNonNegative, "N, f_z below which contact is released, < contact_on_N"),
      field("gait.landing_max_s", g.landing_max_s, kNonNegative,
            "s, landing after a kinematic touchdown (not in the paper): the foot comes down at a bounded speed (landing.*) instead of being loaded, until force contact or this long; 0: off"),
      field("gait.landing_holds_liftoff", g.landing_holds_liftoff,
            "the other leg stays in stance until the landing is confirmed; false: it lifts off at the kinematic touchdown"),
      field("gait.first_swing_leg", g.first_swing_leg, closed(0, 1), "leg that swings first: 0 left, 1 right"),

      field("foot_placement.k_raibert_s", fp.k_raibert_s, kNonNegative,
            "s, Raibert velocity-error gain k (eq. 17) along the heading"),
      field("foot_placement.k_raibert_lateral_s", fp.k_raibert_lateral_s, kNonNegative,
            "s, Raibert gain across the heading (not in the paper; = k_raibert_s: eq. 17's single k)"),
      field("foot_placement.touchdown_depth_m", fp.touchdown_depth_m, kNonNegative,
            "m, foothold target below the stance plane (eq. 17 z), paper: 10 mm"),
      field("foot_placement.max_step_m", fp.max_step_m, kPositive,
            "m, largest horizontal foothold distance from the hip's ground projection (along the heading)"),
      field("foot_placement.max_lateral_step_m", fp.max_lateral_step_m, kPositive,
            "m, largest foothold offset across the heading (step ellipse, not in the paper); = max_step_m: a circle"),
      field("foot_placement.gravity_mps2", fp.gravity_mps2, kPositive, "m/s^2, g in the sqrt(z / g) term of eq. 17"),
      field("foot_placement.k_integral", fp.k_integral, kNonNegative,
            "1/s, gain on the integral of the velocity error added to eq. 17 (not in the paper); 0: off"),
      field("foot_placement.max_integral_offset_m", fp.max_integral_offset_m, kNonNegative,
            "m, largest foothold offset of the integral term (anti wind-up)"),
      field("foot_placement.integral_reference_tau_s", fp.integral_reference_tau_s, kNonNegative,
            "s, lag of the reference velocity the integral term compares with (not in the paper); 0: the command itself"),
      field("foot_placement.max_speed_deficit_mps", fp.max_speed_deficit_mps, kNonNegative,
            "m/s, speed deficit along the command beyond which the Raibert term sees the bound and the integral pauses (not in the paper); 0: unbounded"),
      field("foot_placement.centripetal_lip", fp.centripetal_lip,
            "yaw term of eq. 17: true, the inverted pendulum's (z / g) v x w (not in the paper); false, eq. 17's 1/2 sqrt(z / g) v x w"),
      field("foot_placement.hip_inset_m", fp.hip_inset_m, kNonNegative,
            "m, nominal foothold inside the hip's projection across the heading (not in the paper; the step ellipse stays on the hip); 0: eq. 17's hip"),
      field("foot_placement.hip_inset_full_speed_mps", fp.hip_inset_full_speed_mps, kNonNegative,
            "m/s, commanded speed from which the whole hip_inset_m applies, scaled by the speed below it; 0: at every speed"),

      field("swing.step_height_m", sw.step_height_m, kNonNegative,
            "m, control-point height H (eq. 18; apex 0.75 H), section 6: 0.15"),
      field("swing.replan_freeze_phase", sw.replan_freeze_phase, closed_open(0.0, 1.0),
            "swing phase from which foothold replanning is ignored"),
      field("swing.late_extension_speed_mps", sw.late_extension_speed_mps, kNonNegative,
            "m/s, downward foot speed past the nominal swing end (late touchdown)"),
      field("swing.touchdown_speed_mps", sw.touchdown_speed_mps, kNonNegative,
            "m/s, largest downward foot speed at touchdown (lowers p2 of eq. 18); 0: the paper's p2"),
      field("swing.xy_end_phase", sw.xy_end_phase, open_closed(0.0, 1.0),
            "swing phase at which the x-y motion ends (x-y on phase min(m / e, 1), not in the paper); 1: eq. 18 on one clock"),
      field("swing.start_at_rest", sw.start_at_rest,
            "p1's x-y at p0 (x-y reference starts at rest, peaks mid-swing) instead of the paper's midpoint (starts at its peak)"),

      field("landing.max_speed_mps", ld.max_speed_mps, kPositive, "m/s, largest downward foot speed of a landing"),
      field("landing.approach_gain_per_s", ld.approach_gain_per_s, kPositive,
            "1/s, landing speed per m of height above the target (ground less foot_placement.touchdown_depth_m)"),
      field("landing.velocity_gain_per_s", ld.velocity_gain_per_s, kNonNegative,
            "1/s, landing velocity error to acceleration feedforward of THOC's swing task"),

      field("stance_trust.ramp_in_s", st.ramp_in_s, kNonNegative,
            "s, trust in a stance foot rises 0 -> 1 over this time after touchdown (impact, settling)"),
      field("stance_trust.ramp_out_s", st.ramp_out_s, kNonNegative,
            "s, and falls 1 -> 0 over this time before the nominal lift-off (unloading, toe roll)"),

      field("thoc.kp_posture", t.kp_posture, kNonNegative,
            "1/s^2, base roll/pitch/yaw stiffness (eq. 24), section 6: 20 diag(3, 3, 1)"),
      field("thoc.kd_posture", t.kd_posture, kNonNegative,
            "1/s, base roll/pitch/yaw damping (eq. 24), section 6: 2 diag(3, 3, 1)"),
      field("thoc.kp_height", t.kp_height, kNonNegative, "1/s^2, base height stiffness (eq. 24), section 6: 300"),
      field("thoc.kd_height", t.kd_height, kNonNegative, "1/s, base height damping (eq. 24), section 6: 30"),
      field("thoc.kp_swing", t.kp_swing, kNonNegative,
            "1/s^2, swing foot [x, y, z, yaw] stiffness (eq. 26); section 6: 5 diag(1, 1, 1, 7), stiffer here"),
      field("thoc.kd_swing", t.kd_swing, kNonNegative,
            "1/s, swing foot [x, y, z, yaw] damping (eq. 26); section 6: 0.5 diag(1, 1, 1, 7), stiffer here"),
      field("thoc.swing_yaw_with_base_yaw", t.swing_yaw_with_base_yaw,
            "swing foot yaw row in the base yaw level (below the swing foot's x, y, z) instead of the swing foot level"),
      field("thoc.mu", t.mu, open_closed(0.0, 2.0), "friction coefficient of the contact limits (eq. 31d, as eq. 14)"),
      field("thoc.fore_aft_mu_scale", t.fore_aft_mu_scale, kPositive, "|f_x| <= scale mu f_z in eq. 31d, as mpc.fore_aft_mu_scale"),
      field("thoc.fz_min_N", t.fz_min_N, kNonNegative, "N, normal force lower bound on f_mpc + delta_f (eq. 31d)"),
      field("thoc.fz_max_N", t.fz_max_N, kPositive, "N, normal force upper bound on f_mpc + delta_f (eq. 31d)"),
      field("thoc.l_toe_m", t.l_toe_m, kPositive, "m, ankle to toe contact (eq. 31d yaw-moment limit)"),
      field("thoc.l_heel_m", t.l_heel_m, kPositive, "m, ankle to heel contact (eq. 31d yaw-moment limit)"),
      field("thoc.torque_limit_fraction", t.torque_limit_fraction, open_closed(0.0, 1.0),
            "fraction of the URDF effort limit used as the torque bound (eq. 31c)"),
      field("thoc.regularization", t.regularization, kNonNegative,
            "Tikhonov weight added to every level's Hessian (keeps it positive definite)"),

      field("posture_integral.ki_per_s3", s.posture_integral.ki_per_s3, kNonNegative,
            "1/s^3, integral gains on the heading-frame roll, pitch and yaw error, fed forward into eq. 24 (not in the paper); 0: off"),
      field("posture_integral.max_wdot_radps2", s.posture_integral.max_wdot_radps2, kNonNegative,
            "rad/s^2, largest integral feedforward per axis (anti wind-up)"),

      field("lmpc.kp_swing", l.kp_swing, kNonNegative, "1/s^2, swing foot task-space stiffness per unit mass"),
      field("lmpc.kd_swing", l.kd_swing, kNonNegative, "1/s, swing foot task-space damping per unit mass"),
      field("lmpc.swing_effective_mass_kg", l.swing_effective_mass_kg, kPositive,
            "kg, mass that turns the task-space PD into a foot force"),

      field("ankle.kp_Nm_per_rad", a.kp_Nm_per_rad, kNonNegative, "Nm/rad, foot-pitch motor stiffness in swing"),
      field("ankle.kd_Nm_s_per_rad", a.kd_Nm_s_per_rad, kNonNegative, "Nm s/rad, foot-pitch motor damping in swing"),
      field("ankle.max_torque_Nm", a.max_torque_Nm, kNonNegative, "Nm, foot-pitch motor torque limit"),
      field("ankle.stance_damping_Nm_s_per_rad", a.stance_damping_Nm_s_per_rad, kNonNegative,
            "Nm s/rad, viscous ankle torque in stance (no stiffness: the ankle stays limp)"),

      field("estimator.orientation.kp_per_s", o.kp_per_s, kAny,
            "1/s, pull toward the IMU quaternion (crossover kp / 2 pi Hz); <= 0: passthrough"),
      field("estimator.orientation.ki_per_s2", o.ki_per_s2, kNonNegative,
            "1/s^2, gyro-bias learning gain (kp^2 / 4: critically damped); 0: off"),
      field("estimator.orientation.initial_gyro_bias_B", o.initial_gyro_bias_B, kAny,
            "rad/s, initial gyro bias in the IMU/base frame B (e.g. standstill calibration)"),
      field("estimator.orientation.max_gyro_bias_radps", o.max_gyro_bias_radps, kNonNegative,
            "rad/s, clamp on each gyro-bias component"),
      field("estimator.orientation.max_gyro_radps", o.max_gyro_radps, kPositive,
            "rad/s, gyro reading per axis above this is bad input (2000 deg/s MEMS range)"),
      field("estimator.orientation.max_dt_s", o.max_dt_s, kPositive, "s, larger or non-positive dt is bad input"),

      field("estimator.base.accel_noise_mps2_rtHz", b.accel_noise_mps2_rtHz, kPositive,
            "m/s^2/sqrt(Hz), acceleration process noise density"),
      field("estimator.base.accel_bias_rw_mps3_rtHz", b.accel_bias_rw_mps3_rtHz, kNonNegative,
            "m/s^3/sqrt(Hz), accelerometer-bias random walk"),
      field("estimator.base.foot_stance_rw_mps_rtHz", b.foot_stance_rw_mps_rtHz, kPositive,
            "m/s/sqrt(Hz), stance-foot drift (micro-slip)"),
      field("estimator.base.foot_swing_rw_mps_rtHz", b.foot_swing_rw_mps_rtHz, kPositive,
            "m/s/sqrt(Hz), swing-foot random walk (lets it float)"),
      field("estimator.base.kin_position_sigma_m", b.kin_position_sigma_m, kPositive,
            "m, leg-kinematics foot position noise per sample"),
      field("estimator.base.kin_velocity_sigma_mps", b.kin_velocity_sigma_mps, kPositive,
            "m/s, stance foot-velocity noise per sample"),
      field("estimator.base.foot_height_sigma_m", b.foot_height_sigma_m, kAny,
            "m, soft ground-height anchor of stance feet per sample; <= 0: off"),
      field("estimator.base.ground_height_m", b.ground_height_m, kAny,
            "m, height the stance anchor pulls feet to (ankle over the sole: sole_height_m)"),
      field("estimator.base.stance_threshold", b.stance_threshold, open_closed(0.0, 1.0),
            "stance probability from which a foot is in stance"),
      field("estimator.base.velocity_gate_chi2", b.velocity_gate_chi2, kAny,
            "chi-square (3 dof) bound on a stance foot's velocity innovation: above, the foot slips this tick; <= 0: off"),
      field("estimator.base.max_gated_ticks", b.max_gated_ticks, closed(1, 1e6),
            "ticks a stance foot is gated in a row, with no other foot passing, before it is accepted"),
      field("estimator.base.estimate_accel_bias", b.estimate_accel_bias, "estimate the accelerometer bias (false: 0)"),
      field("estimator.base.initial_position_sigma_m", b.initial_position_sigma_m, kPositive,
            "m, initial std of p_WB and of the feet"),
      field("estimator.base.initial_velocity_sigma_mps", b.initial_velocity_sigma_mps, kPositive,
            "m/s, initial std of v_WB_W"),
      field("estimator.base.initial_accel_bias_sigma_mps2", b.initial_accel_bias_sigma_mps2, kNonNegative,
            "m/s^2, initial std of the accelerometer bias (~30 mg)"),
      field("estimator.base.initial_height_m", b.initial_height_m, kAny,
            "m, base height at initialisation when no foot is in stance"),
      field("estimator.base.max_dt_s", b.max_dt_s, kPositive, "s, larger or non-positive dt is bad input"),
      field("estimator.base.max_specific_force_mps2", b.max_specific_force_mps2, kPositive,
            "m/s^2, specific force per axis above this (16 g) is bad input"),
      field("estimator.base.max_foot_distance_m", b.max_foot_distance_m, kPositive,
            "m, |p_BF_B| above this (beyond any leg) is bad input"),
      field("estimator.base.max_foot_speed_mps", b.max_foot_speed_mps, kPositive,
            "m/s, |v_BF_B| above this is bad input"),
      field("estimator.base.max_consecutive_bad_inputs", b.max_consecutive_bad_inputs, closed(1, 1e6),
            "skipped ticks in a row after which the filter re-initialises"),
      field("estimator.base.gravity_W", b.gravity_W, kAny, "m/s^2, gravity vector in W"),

      field("contact_force.damping_ratio", c.damping_ratio, kNonNegative,
            "Tikhonov lambda / sigma_max(J_ca') of the damped pseudo-inverse"),
      field("contact_force.contact_on_N", c.contact_on_N, kAny, "N, f_z at or above which the contact flag turns on"),
      field("contact_force.contact_off_N", c.contact_off_N, kAny,
            "N, f_z at or below which the contact flag turns off, < contact_on_N"),
      field("contact_force.filter_time_constant_s", c.filter_time_constant_s, kNonNegative,
            "s, first-order low-pass on f_c before the flag; 0: off"),
      field("contact_force.momentum_observer_gain_per_s", c.momentum_observer_gain_per_s, closed(0, 1000),
            "1/s, bandwidth of the leg momentum observer (inertia-compensated estimate); 0: quasi-static"),
      field("contact_force.max_dt_s", c.max_dt_s, kPositive, "s, larger or non-positive dt is bad input"),

      field("supply_pressure.gain", s.supply_pressure.gain, closed(0, 1),
            "NLMS step per servo period of the online supply pressure estimate (servo flow compensation and "
            "pressure prediction); 0: the robot config's supply_pressure_Pa"),
      field("supply_pressure.min_ratio", s.supply_pressure.min_ratio, kPositive,
            "lowest estimate, as a share of the robot config's supply pressure"),
      field("supply_pressure.max_ratio", s.supply_pressure.max_ratio, kPositive,
            "highest estimate, as a share of the robot config's supply pressure (>= min_ratio)"),
      field("supply_pressure.deadband_ratio", s.supply_pressure.deadband_ratio, closed(0, 0.5),
            "the estimate replaces the configured pressure once off it by more than this share (until back within "
            "half of it); 0: always"),
  };
}

std::string parent_of(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}
std::string join(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}
/// "estimator.base" -> {"estimator", "base"}; "" -> {}.
std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  for (std::size_t pos = 0; pos < key.size();) {
    const std::size_t dot = std::min(key.find('.', pos), key.size());
    parts.push_back(key.substr(pos, dot - pos));
    pos = dot + 1;
  }
  return parts;
}

// ---------------------------------------------------------------------------
// Parsing.

/// The field of `b` from key `leaf` of `r` when present (an override), else left as it is.
void assign(yaml::MapReader& r, const std::string& leaf, const Binding& b) {
  const std::string expected = describe(b.range, "a finite number");
  if (auto* d = std::get_if<double*>(&b.target)) {
    **d = r.optional_number(leaf, b.range, expected, **d);
  } else if (auto* i = std::get_if<int*>(&b.target)) {
    // Integer fields are bound with closed, finite ranges (closed(lo, hi)).
    **i = r.optional_integer(leaf, static_cast<int>(b.range.lo), static_cast<int>(b.range.hi), **i);
  } else if (auto* f = std::get_if<bool*>(&b.target)) {
    **f = r.optional_boolean(leaf, **f);
  } else if (auto* vec = std::get_if<VectorTarget>(&b.target)) {
    r.optional_numbers(leaf, std::span<double>(vec->data, static_cast<std::size_t>(vec->size)), b.range, expected);
  } else if (auto* layer = std::get_if<LowerLayer*>(&b.target)) {
    std::vector<std::string> names;
    std::string current;
    for (const auto& [value, name] : kLowerLayerNames) {
      names.emplace_back(name);
      if (value == **layer) current = name;
    }
    const std::string chosen = r.optional_one_of(leaf, names, current);
    for (const auto& [value, name] : kLowerLayerNames)
      if (chosen == name) **layer = value;
  }
}

/// Reads the keys of group `group` ("" = top level) from `r` into the table's fields: every
/// key is an override (absent keeps the field's value), then the nested groups, then
/// finish() rejects the rest.
void read_group(yaml::MapReader& r, const std::string& group, const std::vector<Binding>& table) {
  std::vector<std::string> subgroups;  // direct child groups, in table order
  for (const Binding& b : table) {
    if (!group.empty() && b.key.compare(0, group.size() + 1, group + ".") != 0) continue;
    const std::string rest = group.empty() ? b.key : b.key.substr(group.size() + 1);
    const std::size_t dot = rest.find('.');
    if (dot == std::string::npos) {
      assign(r, rest, b);
    } else if (std::find(subgroups.begin(), subgroups.end(), rest.substr(0, dot)) == subgroups.end()) {
      subgroups.push_back(rest.substr(0, dot));
    }
  }
  for (const std::string& sub : subgroups) {
    yaml::MapReader child = r.optional_map(sub);
    read_group(child, join(group, sub), table);
  }
  r.finish();
}

/// Runs one of the settings' own validate() functions; std::invalid_argument -> error naming the file.
template <class F>
void validated(const std::string& source, const char* group, F&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(source + ": " + group + ": " + e.what());
  }
}

void validate_all(const std::string& source, const ControllerSettings& s) {
  validated(source, "mpc", [&] { mpc::validate(s.mpc); });
  validated(source, "gait", [&] { gait::validate(s.gait); });
  validated(source, "swing", [&] { gait::SwingTrajectory check(s.swing); });  // its constructor validates
  validated(source, "landing", [&] { gait::validate(s.landing); });
  validated(source, "stance_trust", [&] { gait::validate(s.stance_trust); });
  validated(source, "thoc", [&] { thoc::validate(s.thoc); });
  validated(source, "estimator.orientation", [&] { estimation::validate(s.estimator.orientation); });
  validated(source, "estimator.base", [&] { estimation::validate(s.estimator.base); });
  validated(source, "contact_force", [&] { estimation::validate(s.contact_force); });
  if (s.supply_pressure.max_ratio < s.supply_pressure.min_ratio)
    throw std::runtime_error(source + ": supply_pressure.max_ratio: expected >= supply_pressure.min_ratio (" +
                             number_text(s.supply_pressure.min_ratio) + "), got " +
                             number_text(s.supply_pressure.max_ratio));
  // The MPC step is also its period (mpc_settings.h): it must match the servo rate group.
  const double mpc_period_s = s.servo_period_s * s.mpc_divider;
  if (std::abs(mpc_period_s - s.mpc.dt_s) > 1e-9 * mpc_period_s)
    throw std::runtime_error(source + ": mpc.dt_s: expected servo_period_s * mpc_divider = " +
                             number_text(mpc_period_s) + " s (the MPC step is its period), got " +
                             number_text(s.mpc.dt_s));
}

/// The whole file: overrides on ControllerSettings{}, then the cross-field checks.
ControllerSettings read_settings(const yaml::YamlFile& file) {
  ControllerSettings s;
  yaml::MapReader root = file.root();
  read_group(root, "", bind(s));
  validate_all(file.source(), s);
  return s;
}

// ---------------------------------------------------------------------------
// Output.

std::string value_text(const Binding& b) {
  if (auto* d = std::get_if<double*>(&b.target)) return number_text(**d);
  if (auto* i = std::get_if<int*>(&b.target)) return std::to_string(**i);
  if (auto* f = std::get_if<bool*>(&b.target)) return **f ? "true" : "false";
  if (auto* vec = std::get_if<VectorTarget>(&b.target)) {
    std::string s = "[";
    for (int k = 0; k < vec->size; ++k) s += (k ? ", " : "") + number_text(vec->data[k]);
    return s + "]";
  }
  const LowerLayer v = *std::get<LowerLayer*>(b.target);
  for (const auto& [value, name] : kLowerLayerNames)
    if (value == v) return name;
  return "?";
}

}  // namespace

ControllerSettings parse_controller_settings(const std::string& yaml_text, const std::string& source) {
  return read_settings(yaml::YamlFile::parse(yaml_text, source));
}

ControllerSettings load_controller_settings(const std::string& path) {
  return read_settings(yaml::YamlFile::load(path));
}

std::string dump_controller_settings(const ControllerSettings& settings) {
  ControllerSettings copy = settings;
  std::string out =
      "# strider cascade-controller settings (docs/controller-config.md). Every key is optional: an absent\n"
      "# key keeps the compiled default. Regenerate this list of defaults with\n"
      "#   strider-controller-config --dump-defaults > config/controller/default.yaml\n\n";
  std::vector<std::string> open;  // group levels of the previous key, outermost first
  for (const Binding& b : bind(copy)) {
    const std::vector<std::string> levels = split_key(parent_of(b.key));
    // Open each group level of this key that the previous key was not in.
    std::size_t common = 0;
    while (common < open.size() && common < levels.size() && open[common] == levels[common]) ++common;
    std::string path;
    for (std::size_t d = 0; d < levels.size(); ++d) {
      path = join(path, levels[d]);
      if (d < common) continue;
      const std::string indent(2 * d, ' ');
      out += "\n";
      if (const auto doc = kGroupDocs.find(path); doc != kGroupDocs.end()) out += indent + "# " + doc->second + "\n";
      out += indent + levels[d] + ":\n";
    }
    open = levels;
    const std::string indent(2 * levels.size(), ' ');
    const std::string name = b.key.substr(b.key.rfind('.') + 1);  // npos + 1 == 0: top-level key
    out += indent + "# " + b.doc + "\n" + indent + name + ": " + value_text(b) + "\n";
  }
  return out;
}

std::vector<std::string> controller_setting_keys() {
  ControllerSettings s;
  std::vector<std::string> keys;
  for (const Binding& b : bind(s)) keys.push_back(b.key);
  return keys;
}

std::vector<BoundField> controller_setting_fields(const ControllerSettings& s) {
  // bind() only takes addresses; nothing is written through them here.
  std::vector<BoundField> fields;
  for (const Binding& b : bind(const_cast<ControllerSettings&>(s))) {
    const auto [address, bytes] = std::visit(
        [](auto target) -> std::pair<const void*, std::size_t> {
          if constexpr (std::is_same_v<decltype(target), VectorTarget>) {
            return {target.data, sizeof(double) * static_cast<std::size_t>(target.size)};
          } else {
            return {target, sizeof(*target)};
          }
        },
        b.target);
    fields.push_back({b.key, address, bytes});
  }
  return fields;
}

std::vector<std::string> differing_controller_settings(const ControllerSettings& a, const ControllerSettings& b) {
  ControllerSettings ca = a, cb = b;
  const std::vector<Binding> ta = bind(ca), tb = bind(cb);
  std::vector<std::string> diffs;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    if (const auto* va = std::get_if<VectorTarget>(&ta[i].target)) {
      const auto& vb = std::get<VectorTarget>(tb[i].target);
      for (int k = 0; k < va->size; ++k)
        if (va->data[k] != vb.data[k])
          diffs.push_back(ta[i].key + "[" + std::to_string(k) + "]: " + number_text(va->data[k]) + " vs " +
                          number_text(vb.data[k]));
    } else if (value_text(ta[i]) != value_text(tb[i])) {
      diffs.push_back(ta[i].key + ": " + value_text(ta[i]) + " vs " + value_text(tb[i]));
    }
  }
  return diffs;
}

}  // namespace strider::controller
