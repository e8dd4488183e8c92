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
    // The hydraulic robot's tuning: tools/tune/robust_center.json (docs/controller.md "A climb
    // that keeps case A's speed"), a hill climb (tools/tune/hill_climb.py --gait-score
    // --require-tracking 1.0) over these keys in lockstep SIL with the plant's hydraulic actuators,
    // the Kalman filter and the CAN cycle's latency chain, on suite locomotion_robust and sensor
    // seeds 1, 2 (case A and B, the 3 m/s ramp, the turn, the stops, pushes, plant variations),
    // with k_raibert_lateral_s then set on those seeds; the servo-law gains of
    // config/robot/strider.yaml were searched with it. Rounded to four significant digits; the
    // held-out figures (docs/results.md) are measured on these rounded values. Component defaults
    // stay at the paper's values where it gives them and no key here overrides them.
    // Friction pyramid inside the ground's cone (mu = 0.6): |f_y| <= mu_plan f_z and |f_x| <=
    // fore_aft_mu_scale mu_plan f_z; its corner, 0.433 sqrt(1 + 0.916^2) = 0.587, stays inside it.
    mpc.mu = thoc.mu = 0.4330;
    mpc.fore_aft_mu_scale = thoc.fore_aft_mu_scale = 0.9159;  // |f_x| <= scale mu f_z
    // Section 6: 600 N (in single support the 150 N downward push alone needs 590 N). The knee's
    // 300 N m effort limit holds 300 / 0.227 = 1324 N at the nominal stance (docs/controller.md
    // "Normal-force bound"); the climb's 1400 N is at its range's end, and THOC's torque limits
    // bound what a bent knee is asked for.
    mpc.fz_max_N = thoc.fz_max_N = 1400.0;
    gait.swing_duration_s = gait.stance_duration_s = 0.1715;  // section 6: at most 0.25 s
    gait.contact_on_N = 186.4;
    gait.contact_off_N = 93.18;
    // A foot within ground_contact_clearance_m of the stance foot's height counts as down from
    // early_touchdown_phase on (kinematic touchdown; flat ground); such a touchdown lands for at
    // most landing_max_s at no more than landing.max_speed_mps (docs/controller.md "Touchdown force at speed").
    gait.early_touchdown_phase = 0.7086;
    gait.expected_touchdown_phase = 0.9897;
    gait.late_touchdown_max_s = 0.03381;
    gait.landing_max_s = 0.01539;
    landing.max_speed_mps = 0.9766;
    foot_placement.k_raibert_s = 0.2029;
    foot_placement.k_raibert_lateral_s = 0.1;  // set on training seeds 1, 2 (the climb's 0.022 walked 0.5 m/s at 0.34)
    foot_placement.k_integral = 0.1238;
    // Sized for the top commanded speed (3 m/s, striderd's command.max_vx_mps): at the 0.1 m
    // clamp every seed held 2.90 m/s with the integral pinned there; 0.12 m holds 2.97-2.98 on
    // training seeds 1-5 (0.13 / 0.15 m: 2 of 5 overshoot past 3 m/s and fall). docs/controller.md
    // "Velocity integral clamp (session 19)".
    foot_placement.max_integral_offset_m = 0.12;
    foot_placement.max_step_m = 0.2463;
    foot_placement.max_lateral_step_m = 0.1820;
    foot_placement.max_speed_deficit_mps = 0.5;  // not searched: docs/controller.md "Push recovery"
    foot_placement.centripetal_lip = true;       // not searched: docs/controller.md "Turning"
    foot_placement.hip_inset_m = 0.05;             // chosen on training seeds 1-5: docs/controller.md "Step width"
    foot_placement.hip_inset_full_speed_mps = 2.5;
    // The paper's p2 lands the foot at ~1.9 m/s; with the hydraulic legs that bounced the foot for
    // ~50 ms after every touchdown (2-3 kN impacts): swing.touchdown_speed_mps bounds it. The swing
    // starts toward a planned foothold (plan_next_while_swinging) with its x-y part at rest.
    swing.touchdown_speed_mps = 0.3017;
    swing.step_height_m = 0.1051;  // section 6: 0.15 m
    swing.replan_freeze_phase = 0.6049;
    swing.start_at_rest = true;
    swing.xy_end_phase = 0.9724;
    stance_trust.ramp_in_s = 0.008921;
    stance_trust.ramp_out_s = 0.0008704;
    // PD pairs from a stiffness and a damping ratio: kd = 2 zeta sqrt(kp) (posture zeta 0.942,
    // height 0.503, swing 1.2 with z 2.23x as stiff as x, y).
    thoc.kp_posture = {146.2, 146.2, 126.0};
    thoc.kd_posture = {22.79, 22.79, 21.16};
    thoc.kp_height = 396.7;
    thoc.kd_height = 20.03;
    thoc.kp_swing = {1318.0, 1318.0, 2934.0, 439.2};
    thoc.kd_swing = {87.11, 87.11, 130.0, 50.30};
    posture_integral.ki_per_s3 = {36.97, 36.97, 50.54};
    estimator.base.kin_velocity_sigma_mps = 0.1849;
    contact_force.momentum_observer_gain_per_s = 204.0;
    min_step_width_m = 0.1017;
    touchdown_clearance_m = 0.06;
    ground_contact_clearance_m = 0.001405;
    stance_trust_from_contact_force = false;
    plan_next_while_swinging = true;
    swing_friction_compensation = 0.3401;
    swing_flow_reference = 0.2219;
    swing_yaw_lead_s = 0.3276;
    max_height_error_m = 0.01813;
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
  /// Share (0..1) of a stance leg's joint velocity that the servo's flow compensation takes from
  /// the plan (TorqueCommand::qd_ref_rad_s: the joint velocities that hold the stance foot still
  /// under the planned base twist) instead of the measured motion; 0: measured only. Why and what
  /// it costs (docs/results.md "Session 20: the stance legs' flow compensation"): the flow
  /// compensation cancels the oil column's damping with the encoder velocity, one period late on
  /// a robot whose encoders lag 1 ms more than the model's, and the servo chatters; from the plan
  /// (1.0) the robot keeps stepping in place with 1 ms more latency on every sensor and walks with
  /// it on the joint encoders, but the stiffer stance leg loses push recovery (case B under base
  /// mass x0.85 and friction 0.45; at 0.6, 15-55 % of the 1 m/s lateral and backward envelope). For a
  /// robot whose encoder path is slower than it is meant to be, not for the defaults.
  double stance_flow_reference = 0.0;
  /// s, >= 0: a swing foot's yaw target leads the desired heading by the desired yaw rate times
  /// this (psi_des + w_des lead), so that in a turn the foot lands turned toward where the heading
  /// will be during its stance instead of where it is; 0: the present desired heading (eq. 26).
  double swing_yaw_lead_s = 0.0;
  /// Share, 0..1, of mu g (the MPC's mu: 4.25 m/s^2 with the defaults), the horizontal acceleration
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
