#pragma once
// Every tunable of the cascade controller in one place (loaded from
// config/controller/*.yaml by load_controller_settings). Units SI.
#include <Eigen/Core>

#include "control/controller/posture_integral.h"
#include "control/controller/supply_pressure_estimator.h"
#include "control/estimation/contact_force_estimator.h"
#include "control/estimation/state_estimator.h"
#include "control/gait/foot_placement.h"
#include "control/gait/gait_settings.h"
#include "control/gait/landing_reference.h"
#include "control/gait/stance_ramp.h"
#include "control/gait/swing_trajectory.h"
#include "control/mpc/mpc_settings.h"
#include "control/thoc/thoc_settings.h"

namespace strider::controller {

/// Which lower layer maps the MPC wrenches to joint torques.
enum class LowerLayer { kThoc, kJacobianTranspose };  ///< mpc_thoc | lmpc (the paper's LMPC baseline)

/// LMPC baseline: stance tau = -J_ca' f_mpc + h_a, swing leg PD in task space (docs/controller.md).
struct LmpcSettings {
  Eigen::Vector3d kp_swing{900.0, 900.0, 900.0};   ///< task-space stiffness per unit mass, 1/s^2
  Eigen::Vector3d kd_swing{60.0, 60.0, 60.0};      ///< 1/s
  double swing_effective_mass_kg = 3.0;            ///< scales the task PD into a force, kg
};

/// Foot-pitch motor: keeps the strip foot level in swing, limp in stance.
struct AnkleMotorSettings {
  double kp_Nm_per_rad = 15.0;
  double kd_Nm_s_per_rad = 0.4;
  double max_torque_Nm = 10.0;
  double stance_damping_Nm_s_per_rad = 0.0;  ///< "limp" in stance: viscous only, no stiffness
};

struct ControllerSettings {
  ControllerSettings() {
    estimator.base.ground_height_m = sole_height_m;  // stance anchor: ankle over the sole
    // Friction pyramid inside the ground's cone (mu = 0.6): |f_y| <= mu_plan f_z and |f_x| <=
    // fore_aft_mu_scale mu_plan f_z; its corner, sqrt(0.449^2 + 0.284^2) = 0.53, stays inside the
    // cone. The search below gave the lateral rows more friction than the fore-aft ones: wide
    // lateral steps after a side push need |f_y| / f_z up to the step's offset over the height.
    //
    // The rest of this block is the hydraulic robot's tuning, found by hill climbs over these keys
    // in lockstep SIL with the plant's hydraulic actuators and the Kalman filter
    // (tools/tune/search_gains.py, docs/controller.md "Tuning"); the servo-law gains of
    // config/robot/strider.yaml were searched with it. Session 6 re-searched it on the CAN
    // cycle's latency chain (docs/controller.md "Latency chain": commands applied at the next
    // SYNC, THOC and MPC outputs handed on a tick / a release later, values through the CAN
    // codecs), on which the session-5 values fell in case A at 12.5-13.9 s: kept is the candidate
    // that meets the paper's case A and case B thresholds on sensor seeds 1-5 and steps and walks
    // without a fall (swing task twice as stiff: the delayed servo doubled the swing foot's lag).
    // Single results are sensitive to small changes (docs/controller.md "Status"), so the values
    // are kept as measured. Component defaults stay at the paper's values
    // where it gives them.
    // The paper's p2 lands the foot at ~1.9 m/s; with the hydraulic legs that bounced the foot for
    // ~50 ms after every touchdown (2-3 kN impacts): swing.touchdown_speed_mps bounds it.
    // The swing starts toward a planned foothold (plan_next_while_swinging) with its x-y part at
    // rest (swing.start_at_rest). A foot within ground_contact_clearance_m of the stance foot's
    // height counts as down from early_touchdown_phase on (kinematic touchdown; flat ground).
    // f_z max above section 6's 600 N: in single support the 150 N downward push alone needs 590 N.
    mpc.mu = thoc.mu = 0.44921488432290074;
    mpc.fore_aft_mu_scale = thoc.fore_aft_mu_scale = 0.6321234536809845;  // |f_x| <= scale mu f_z (more lateral than fore-aft friction)
    // Section 6: 600 N (the -z push needs more). Not searched (session 11; it was, to 1149 N): the
    // knee's 300 N m effort limit holds a vertical foot force at the nominal stance (base 0.75 m,
    // the ankle 0.61 m under the hip pitch axis, thigh = shank = 0.38 m: the knee 0.227 m out) to
    // 300 / 0.227 = 1324 N (docs/controller.md "Normal-force bound").
    mpc.fz_max_N = thoc.fz_max_N = 1320.0;
    gait.swing_duration_s = gait.stance_duration_s = 0.2136853437155385;  // section 6: at most 0.25 s
    gait.contact_on_N = 137.2023030679331;
    gait.contact_off_N = 68.60115153396654;
    gait.early_touchdown_phase = 0.6160864286365965;
    gait.expected_touchdown_phase = 0.9521356870851558;
    gait.late_touchdown_max_s = 0.10575461538306921;
    foot_placement.k_raibert_s = 0.17826127541588122;
    foot_placement.k_raibert_lateral_s = 0.22063999129338863;
    foot_placement.k_integral = 0.08044763555778944;
    foot_placement.max_step_m = 0.2323068182244167;
    foot_placement.max_lateral_step_m = 0.20471219975611538;
    foot_placement.max_speed_deficit_mps = 0.5;  // not searched: docs/controller.md "Push recovery"
    foot_placement.centripetal_lip = true;       // not searched: docs/controller.md "Turning"
    foot_placement.hip_inset_m = 0.05;             // chosen on training seeds 1-5: docs/controller.md "Step width"
    foot_placement.hip_inset_full_speed_mps = 2.5;
    swing.touchdown_speed_mps = 0.5315719611674382;
    swing.step_height_m = 0.08;  // section 6: 0.15 m
    swing.replan_freeze_phase = 0.6106574045226286;
    swing.start_at_rest = true;
    swing.xy_end_phase = 0.9738670970113142;
    stance_trust.ramp_in_s = 0.016945420213279497;
    stance_trust.ramp_out_s = 0.015465247242508324;
    thoc.kp_posture = {59.65678845775723, 59.65678845775723, 133.79570518099734};
    thoc.kd_posture = {9.971984610722435, 9.971984610722435, 14.9338832246782};
    thoc.kp_height = 577.5806601512267;
    thoc.kd_height = 24.03290785883445;
    thoc.kp_swing = {581.5525477484925, 581.5525477484925, 145.38813693712314, 193.85084924949751};
    thoc.kd_swing = {57.852837603018635, 57.852837603018635, 28.926418801509318, 33.40135136348651};
    estimator.base.kin_velocity_sigma_mps = 0.11099902739834255;
    contact_force.momentum_observer_gain_per_s = 41.54453681959991;
    min_step_width_m = 0.0876220877436395;
    touchdown_clearance_m = 0.021768861375336453;
    ground_contact_clearance_m = 0.011732433509198278;
    stance_trust_from_contact_force = false;
    plan_next_while_swinging = true;
    posture_integral.ki_per_s3 = {0.0, 0.0, 2.4930477816820082};
    // Not searched: docs/controller.md "Supply pressure estimate" (converges in ~1 s; a nominal
    // pump reads 0.3 % high, inside the deadband, so the servo keeps the configured pressure).
    supply_pressure.gain = 0.002;
    supply_pressure.deadband_ratio = 0.03;
  }

  LowerLayer lower_layer = LowerLayer::kThoc;
  double servo_period_s = 0.001;   ///< servo + estimation, 1 kHz
  int thoc_divider = 2;            ///< THOC every 2 servo ticks: 500 Hz
  int mpc_divider = 10;            ///< MPC every 10 servo ticks: 100 Hz
  double height_m = 0.75;          ///< default desired base height
  double sole_height_m = 0.06;     ///< ankle axis above the sole (contact point above the ground)
  double max_yaw_lead_rad = 1.0;   ///< desired yaw kept within this of the estimate (anti wind-up)
  /// m, >= 0: the height reference of the MPC and of THOC's height task is the commanded height
  /// clamped to the estimated base height +- this (at the planner's 100 Hz), so a large height
  /// error asks for a bounded correction; 0: the commanded height. Why (docs/controller.md
  /// "Height reference bound"): after a 112 N s downward push the legs' full force on a 70 mm
  /// error rebounded the base at ~0.9 m/s, the feet left the ground and it landed pitched.
  double max_height_error_m = 0.0;
  double min_step_width_m = 0.08;   ///< lateral distance kept between the feet (heading frame)
  double touchdown_clearance_m = 0.02606276185751543;  ///< swing contact accepted only this close to the stance foot's height
  /// m, a swing foot whose lower sole point is at most this far above the stance foot's counts as
  /// touched down (kinematic contact evidence, with the force estimate); negative: only a foot
  /// that far below it; -1: off in practice
  double ground_contact_clearance_m = -1.0;
  /// The filter's stance weight of a foot is also scaled by its force-based contact probability
  /// (contact_force.contact_off_N..contact_on_N -> 0..1): a "stance" foot carrying no load is no
  /// velocity reference. Meant with the momentum observer (a quasi-static estimate is unreliable).
  bool stance_trust_from_contact_force = false;
  /// The joint torque measurement takes the actuators' modelled seal friction off the pressure
  /// force (robot config friction); false: tau = r (p_A A_A - p_B A_B), the seals' share included
  bool subtract_seal_friction = false;
  /// Fraction (0..1) of the actuators' modelled seal friction at the measured piston velocity
  /// added to the force set-point of a swing leg's joints (the robot config's
  /// servo_law.friction_compensation stays for stance legs). Why (docs/controller.md "Swing-leg
  /// seal friction"): a swing leg needs 0-30 N m, and the seals' 80 N + 500 N s/m through a 5 cm
  /// arm take 4-16 N m of it, so uncompensated the foot rose 4-12 mm against a 42 mm reference.
  double swing_friction_compensation = 0.0;
  /// Share (0..1) of a swing leg's joint velocity that the servo's flow compensation takes from
  /// the swing reference (TorqueCommand::qd_ref_rad_s) instead of the measured motion: the valve
  /// opens for the motion the swing asks for, not the one the leg has. 0: measured only. Why
  /// (docs/controller.md "Swing tracking"): under the force loop alone the swing foot lagged its
  /// reference by 12-30 ms and dove onto the ground at ~1 m/s to catch up.
  double swing_flow_reference = 0.0;
  /// s, >= 0: a swing foot's yaw target leads the desired heading by the desired yaw rate times
  /// this (psi_des + w_des lead), so that in a turn the foot lands turned toward where the heading
  /// will be during its stance instead of where it is; 0: the present desired heading (eq. 26).
  double swing_yaw_lead_s = 0.0;
  /// Share, 0..1, of mu g (the MPC's mu: 4.41 m/s^2 with the defaults), the horizontal acceleration
  /// no contact force within the planned friction can exceed, at which the walking command the
  /// planner tracks follows the operator's, per heading-frame axis (command_slew.h); 0: the
  /// command as given (section 4).
  double command_accel_share = 1.0;
  /// Leg odometry with the foot rolling on its sole about its long axis (the ankle moves at
  /// w_roll x sole_height_m over the contact line); false: the ankle is at rest in stance
  bool rolling_foot_odometry = true;
  /// In single support, plan eq. 17 for the stance leg too, so its swing starts toward a foothold
  /// (false: it starts toward its own stance position and the first replan, up to one MPC period
  /// later, moves the target by a whole step with the foot's velocity kept at 0)
  bool plan_next_while_swinging = false;
  bool foot_placement_predict_touchdown = true;  ///< eq. 17 at the base position predicted for touchdown
  double walk_start_s = 0.05;      ///< stand (double support) this long after reset before stepping
  mpc::MpcSettings mpc;
  gait::GaitSettings gait;
  gait::FootPlacementSettings foot_placement;
  gait::SwingSettings swing;
  gait::LandingSettings landing;  ///< foot reference while landing (gait.landing_max_s > 0)
  gait::StanceRampSettings stance_trust;  ///< gait timing -> estimator stance weight
  thoc::ThocSettings thoc;
  PostureIntegralSettings posture_integral;  ///< roll/pitch/yaw integral into THOC's eq. 24 (mpc_thoc only)
  LmpcSettings lmpc;
  AnkleMotorSettings ankle;
  estimation::StateEstimatorSettings estimator;
  estimation::ContactForceSettings contact_force;
  /// Online supply pressure estimate for the servo's flow compensation and pressure prediction
  /// (supply_pressure_estimator.h); gain 0: the robot config's supply pressure. Why
  /// (docs/controller.md "Supply pressure estimate"): with the pump 15 % low the flow
  /// compensation opened the valves for the nominal pressure drop and case A fell at 11 s.
  SupplyPressureEstimatorSettings supply_pressure;
};

}  // namespace strider::controller
