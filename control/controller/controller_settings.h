#pragma once
// Every tunable of the cascade controller in one place (loaded from
// config/controller/*.yaml by load_controller_settings). Units SI.
#include <Eigen/Core>

#include "control/estimation/contact_force_estimator.h"
#include "control/estimation/state_estimator.h"
#include "control/gait/foot_placement.h"
#include "control/gait/gait_settings.h"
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
    // Friction pyramid inscribed in the ground's cone (mu = 0.6): |f_x|, |f_y| <= mu_plan f_z with
    // mu_plan <= 0.6 / sqrt(2) = 0.42, so even a corner of the pyramid (both components at the
    // limit, seen in SIL) stays inside the cone; the search below settled at 0.35.
    //
    // The rest of this block is the hydraulic robot's tuning, found by a search over these keys in
    // lockstep SIL with the plant's hydraulic actuators and the Kalman filter, sensor seeds 1-3
    // (tools/tune/search_gains.py, docs/controller.md "Tuning"): kept are the settings that step in
    // place, walk at 1 m/s and follow case A to 1.5 m/s without a fall on all three seeds, survive
    // case B's 30 N s push on all three, and track the highest speed in the full case A. Single
    // results are sensitive to small changes (docs/controller.md "Status"), so the values are kept
    // as measured. Component defaults stay at the paper's values where it gives them.
    // The paper's p2 lands the foot at ~1.9 m/s; with the hydraulic legs that bounced the foot for
    // ~50 ms after every touchdown (2-3 kN impacts): swing.touchdown_speed_mps bounds it.
    // The swing z gain is above x-y's (the foot trailed eq. 18's fast lift by ~2 cm), which needs
    // the momentum observer's inertia-free contact force (docs/controller.md "Touchdown detection").
    mpc.mu = thoc.mu = 0.36538242977433416;
    mpc.fz_max_N = thoc.fz_max_N = 600.0;  // section 6: 600 N
    gait.swing_duration_s = gait.stance_duration_s = 0.20015833798808905;  // section 6: at most 0.25 s
    gait.contact_on_N = 71.65905628344242;
    gait.contact_off_N = 35.82952814172121;
    gait.early_touchdown_phase = 0.5595637003709488;
    gait.late_touchdown_max_s = 0.08;
    foot_placement.k_raibert_s = foot_placement.k_raibert_lateral_s = 0.25;
    foot_placement.k_integral = 0.06118235942141696;
    foot_placement.max_step_m = 0.3921021300945548;
    swing.touchdown_speed_mps = 0.6545391213685551;
    swing.step_height_m = 0.10033406963222291;  // section 6: 0.15 m
    swing.replan_freeze_phase = 0.523533785474718;
    stance_trust.ramp_in_s = 0.07336957484083635;
    stance_trust.ramp_out_s = 0.05826431401947809;
    thoc.kp_posture = {56.880549654008064, 56.880549654008064, 128.3463349179738};
    thoc.kd_posture = {4.5251516964012275, 4.5251516964012275, 6.797402487014474};
    thoc.kp_height = 194.19528665147413;
    thoc.kd_height = 15.927213060062737;
    thoc.kp_swing = {376.0809140698722, 376.0809140698722, 745.4054159361609, 125.3603046899574};
    thoc.kd_swing = {33.553608015416565, 33.553608015416565, 47.23836436922531, 19.37218461998394};
    estimator.base.kin_velocity_sigma_mps = 0.10661099612937018;
    contact_force.momentum_observer_gain_per_s = 184.05692082311066;
    min_step_width_m = 0.09554752731566289;
    touchdown_clearance_m = 0.020171703848500068;
    ground_contact_clearance_m = -0.0033471696341654386;
    stance_trust_from_contact_force = false;
  }

  LowerLayer lower_layer = LowerLayer::kThoc;
  double servo_period_s = 0.001;   ///< servo + estimation, 1 kHz
  int thoc_divider = 2;            ///< THOC every 2 servo ticks: 500 Hz
  int mpc_divider = 10;            ///< MPC every 10 servo ticks: 100 Hz
  double height_m = 0.75;          ///< default desired base height
  double sole_height_m = 0.06;     ///< ankle axis above the sole (contact point above the ground)
  double max_yaw_lead_rad = 1.0;   ///< desired yaw kept within this of the estimate (anti wind-up)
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
  gait::StanceRampSettings stance_trust;  ///< gait timing -> estimator stance weight
  thoc::ThocSettings thoc;
  LmpcSettings lmpc;
  AnkleMotorSettings ankle;
  estimation::StateEstimatorSettings estimator;
  estimation::ContactForceSettings contact_force;
};

}  // namespace strider::controller
