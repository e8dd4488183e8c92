#pragma once
// Swing-foot target (paper eq. 17), all vectors in world W (m, m/s):
//   p_f_des = p_com + R_WB p_B_hip + t_stance/2 v_b + k (v_b - v_b_des)
//             + 1/2 sqrt(z/g) v_b x w_z_des  [+ integral_offset_W] [+ inset toward the midline]
// (or (z/g) v_b x w_z_des for the yaw term, centripetal_lip; the inset: hip_inset_m)
// with v_b, v_b_des the horizontal parts of the CoM velocity (z component dropped), w_z_des
// = [0, 0, yaw rate]. The Raibert gain k may differ along and across the heading (an addition:
// k_raibert_s along, k_raibert_lateral_s across; equal, it is eq. 17's single k). The horizontal offset from the hip's projection (terms 3-5) is clamped
// to max_step_m (along the heading; max_lateral_step_m across it: an ellipse); z is the stance
// plane minus touchdown_depth_m (touch slightly early).
// p_com is taken where it will be at touchdown, p_com + v_b t_to_touchdown_s (an addition to
// the paper, whose p_com is the present position: a target frozen late in the swing then lands
// short by v_b times the time left, 0.1 m at 1.5 m/s, and the robot speeds up; 0 gives eq. 17).
// integral_offset_W is an addition to the paper: k_i times the integral of v_b - v_b_des,
// kept by the caller (VelocityErrorIntegral); it removes the steady-state speed error the
// proportional Raibert term leaves (in SIL 1 m/s commanded gave 0.59 m/s with k = 0.1 s).
// Pure function, real-time safe.
#include <Eigen/Dense>

namespace strider::gait {

struct FootPlacementSettings {
  /// Raibert velocity-error gain k (s), >= 0. Default 0.05 s: mid of the usual 0.03-0.1 s range,
  /// about a fifth of sqrt(z/g) = 0.28 s at 0.75 m, so the capture term cannot dominate.
  double k_raibert_s = 0.05;
  /// Raibert gain across the heading (s), >= 0: the heading-frame y part of k (v_b - v_b_des);
  /// k_raibert_s is then the x part. Equal to k_raibert_s: the paper's single gain.
  double k_raibert_lateral_s = 0.05;
  /// Touchdown target below the stance plane (m), paper: 10 mm.
  double touchdown_depth_m = 0.010;
  /// Largest horizontal distance of the foothold from the hip's ground projection (m). Default
  /// 0.40 m: a 0.76 m leg at 0.75 m base height reaches about 0.45 m, keep some margin.
  double max_step_m = 0.40;
  /// Largest offset across the heading (m), > 0 (an addition): the offset is clamped to the
  /// ellipse with semi-axes max_step_m along the heading and this across it (heading frame);
  /// equal to max_step_m: the circle of radius max_step_m.
  double max_lateral_step_m = 0.40;
  double gravity_mps2 = 9.81;
  /// Integral gain k_i (1/s): offset = k_i * integral of (v_b - v_b_des) dt, >= 0; 0: the paper's eq. 17.
  double k_integral = 0.0;
  /// Largest |integral offset| (m), >= 0 (anti wind-up).
  double max_integral_offset_m = 0.1;
  /// Time constant (s) of the reference the integral compares v_b with, >= 0 (an addition):
  /// v_ref follows v_b_des through a first-order lag, so the lag of a commanded speed change is
  /// not integrated as if it were a steady bias (which then overshoots: lateral 0.5 m/s walked
  /// at 0.55 m/s, docs/controller.md). 0: v_ref = v_b_des.
  double integral_reference_tau_s = 0.0;
  /// Largest speed deficit (m/s) the Raibert term and the integral act on, >= 0 (an addition;
  /// 0: unbounded, eq. 17). The deficit is how much slower than commanded the base moves along
  /// the command's direction, -(v_b - v_b_des) . v_b_des / |v_b_des|. Beyond the bound the
  /// Raibert term sees the bound (the error across the command is kept) and the velocity-error
  /// integral pauses (conditional integration). Why (docs/controller.md "Push recovery"): after a
  /// backward push the unbounded term stepped far behind the CoM to regain the speed, and the
  /// integral wound up over the deficit and kept the feet behind once the speed was back: the
  /// robot overshot to about 2 m/s and pitched over (the limp ankle leaves pitch to the contact
  /// forces, and |f_x| <= fore_aft_mu_scale mu f_z). A robot faster than commanded (a stop) is
  /// not bounded: bounding it slowed the commanded stop.
  double max_speed_deficit_mps = 0.0;
  /// Centripetal (yaw) term (an addition): false, eq. 17's 1/2 sqrt(z/g) v_b x w_z_des as written;
  /// true, the linear inverted pendulum's (z/g) v_b x w_z_des, the mid-stance offset of the foot
  /// from the CoM that gives the turn's centripetal acceleration v w (eq. 17's term has units of
  /// m/s, and at 0.75 m it steps 1.8 times as far: the robot turned its path faster than its
  /// heading and drifted to the inside, docs/controller.md "Turning").
  bool centripetal_lip = false;
  /// Nominal foothold inset toward the midline (m, >= 0; an addition): the step is planned
  /// this far inside the hip's projection across the heading, the step ellipse stays centred
  /// on the hip (reachability). 0: eq. 17's hip projection. Why (docs/controller.md "Step
  /// width"): the lateral sway force of a stance foot a distance w out from the CoM is about
  /// m g w / z, and the strip foot's yaw-moment cone (eq. 14c) is what that force leaves of
  /// mu f_z: with the feet under the hips (+-0.1 m) the swing leg's yaw momentum swung the
  /// base +-0.15 rad at 2.5 m/s.
  double hip_inset_m = 0.0;
  /// Commanded speed (m/s, >= 0) from which the whole hip_inset_m applies; below it the inset
  /// scales with |v_b_des| / this (the swing legs' yaw momentum grows with the speed, a lateral
  /// push is caught with a wide stance). 0: hip_inset_m at every speed.
  double hip_inset_full_speed_mps = 0.0;
};

/// How much slower than v_des_W the horizontal velocity v_W moves along v_des_W's direction (m/s;
/// negative: faster); 0 for a zero v_des_W. Only x-y are used.
double speed_deficit_mps(const Eigen::Vector3d& v_W, const Eigen::Vector3d& v_des_W);

/// Integral of the horizontal velocity error for the integral term; update at the planner rate.
/// The integral is kept in the heading frame H (yaw heading_rad, x forward, z up) and rotated
/// into W when read: in W, the error of a turning robot (a speed deficit along its heading)
/// would be integrated as a rotating vector, whose integral stays bounded and lags the heading
/// by up to 90 degrees, and an integral stored while walking straight would push sideways once
/// the robot had turned (docs/controller.md "Turning").
class VelocityErrorIntegral {
 public:
  /// Moves v_ref toward v_b_des (integral_reference_tau_s; both in H), adds (v_b - v_ref) dt
  /// (x-y, in H) unless the speed deficit against v_ref exceeds max_speed_deficit_mps (> 0),
  /// then clamps so |k_i * integral| <= max_integral_offset_m. heading_rad: yaw of H in W.
  /// Real-time safe.
  void update(const FootPlacementSettings& s, const Eigen::Vector3d& v_b_W, const Eigen::Vector3d& v_des_W,
              double heading_rad, double dt_s);
  void reset() {
    integral_H_m_.setZero();
    v_ref_H_.setZero();
  }
  /// k_i * integral, m, rotated into W by the heading of the last update (z = 0).
  Eigen::Vector3d offset_W(const FootPlacementSettings& s) const;

 private:
  Eigen::Vector2d integral_H_m_ = Eigen::Vector2d::Zero();  ///< integral of v_b - v_ref in H, m
  Eigen::Vector2d v_ref_H_ = Eigen::Vector2d::Zero();       ///< reference velocity in H (x-y), m/s
  double heading_rad_ = 0.0;                                ///< heading of the last update
};

/// Inputs of eq. 17 for one leg.
struct FootPlacementInput {
  Eigen::Vector3d p_WB_W = Eigen::Vector3d::Zero();     ///< p_com: CoM position
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();   ///< base orientation
  Eigen::Vector3d p_BH_B = Eigen::Vector3d::Zero();     ///< hip position in base frame B
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();     ///< actual CoM velocity (z ignored)
  Eigen::Vector3d v_des_W = Eigen::Vector3d::Zero();    ///< desired CoM velocity (z ignored)
  double w_z_des_radps = 0.0;                           ///< desired yaw rate
  double heading_rad = 0.0;                             ///< yaw of the heading frame (Raibert gains' axes)
  double side = 0.0;  ///< +1 a left foot (hip at +y of H), -1 a right foot: the sign of hip_inset_m's term; 0: none
  double height_m = 0.75;                               ///< z of eq. 17 (CoM height over the ground)
  double t_stance_s = 0.25;                             ///< stance duration
  double stance_plane_z_m = 0.0;                        ///< ground height under the stance foot
  double t_to_touchdown_s = 0.0;                        ///< time until the foot's nominal touchdown, >= 0
  Eigen::Vector3d integral_offset_W = Eigen::Vector3d::Zero();  ///< VelocityErrorIntegral::offset_W (z ignored)
};

/// The terms of eq. 17 separately (W), for telemetry and tests; p_WF_des is their sum after clamping.
struct FootPlacement {
  Eigen::Vector3d hip_W = Eigen::Vector3d::Zero();       ///< p_com + v_b t_to_touchdown + R_WB p_B_hip
  Eigen::Vector3d neutral_W = Eigen::Vector3d::Zero();   ///< t_stance/2 v_b
  Eigen::Vector3d raibert_W = Eigen::Vector3d::Zero();   ///< k (v_b - v_b_des), k per heading axis
  Eigen::Vector3d yaw_W = Eigen::Vector3d::Zero();       ///< 1/2 sqrt(z/g) v_b x w_z_des, or (z/g) v_b x w_z_des
  Eigen::Vector3d integral_W = Eigen::Vector3d::Zero();  ///< integral term (input, z dropped)
  Eigen::Vector3d inset_W = Eigen::Vector3d::Zero();     ///< -side min(1, |v_b_des| / full speed) hip_inset_m e_y (e_y: heading frame y)
  Eigen::Vector3d p_WF_des = Eigen::Vector3d::Zero();    ///< foothold target
  bool clamped = false;                                  ///< offset limited to the step ellipse
};

/// Eq. 17 with the step clamp and the touchdown depth. Real-time safe.
FootPlacement plan_foothold(const FootPlacementSettings& s, const FootPlacementInput& in);

}  // namespace strider::gait
