#include "control/controller/estimation_stage.h"

#include <algorithm>
#include <stdexcept>

#include "control/model/algorithms.h"

namespace strider::controller {
namespace {

// The observers' bandwidth (validated with contact_force); 1/s stands in when they are off.
double observer_gain(const ControllerSettings& s) {
  const double k = s.contact_force.momentum_observer_gain_per_s;
  return k > 0.0 ? k : 1.0;
}

}  // namespace

EstimationStage::EstimationStage(const model::Model& model, const robot::RobotConfig& robot,
                                 const ControllerSettings& settings)
    : model_(model),
      robot_(robot),
      data_(model),
      estimator_(settings.estimator),
      contact_{estimation::ContactForceEstimator(settings.contact_force),
               estimation::ContactForceEstimator(settings.contact_force)},
      use_observer_(settings.contact_force.momentum_observer_gain_per_s > 0.0),
      observer_{estimation::LegMomentumObserver(model.nv, observer_gain(settings)),
                estimation::LegMomentumObserver(model.nv, observer_gain(settings))},
      touchdown_clearance_m_(settings.touchdown_clearance_m),
      stance_trust_from_contact_force_(settings.stance_trust_from_contact_force),
      subtract_seal_friction_(settings.subtract_seal_friction),
      rolling_foot_odometry_(settings.rolling_foot_odometry),
      sole_height_m_(settings.sole_height_m),
      l_toe_m_(settings.mpc.l_toe_m),
      l_heel_m_(settings.mpc.l_heel_m) {
  if (model.n_a != kNumJoints)
    throw std::invalid_argument(model.source + ": controller model must have 8 joints (ankles locked), has " +
                                std::to_string(model.n_a));
  for (int j = 0; j < kNumJoints; ++j)
    if (model.joint_names[j] != robot::kHydraulicJointNames[j])
      throw std::invalid_argument(model.source + ": joint " + std::to_string(j) + " is '" + model.joint_names[j] +
                                  "', expected '" + std::string(robot::kHydraulicJointNames[j]) +
                                  "' (robot config order)");
  for (int f = 0; f < kNumFeet; ++f) {
    frame_[f] = model.frame_id(kContactFrames[f]);
    if (frame_[f] < 0) throw std::invalid_argument(model.source + ": no frame " + kContactFrames[f]);
  }
  q_.setZero(model.nq);
  u_.setZero(model.nv);
  Jc_.setZero(4, model.nv);
  J_frame_.setZero(6, model.nv);
}

void EstimationStage::kinematics(const SensorFrame& s, estimation::FeetKinematics& feet, double dt_s) {
  // Model at the estimated orientation with the base at the origin: frame
  // positions are p_BF in W, Jacobians world-aligned as f_c is (eq. 8-10).
  const estimation::BaseState& b = estimator_.state();
  q_.setZero();
  q_[3] = b.quat_WB.w();
  q_[4] = b.quat_WB.x();
  q_[5] = b.quat_WB.y();
  q_[6] = b.quat_WB.z();
  q_.tail(kNumJoints) = s.q_rad;
  u_.setZero();
  u_.head<3>() = b.w_WB_W;
  // The observer's momentum M_a u couples the leg to the base's linear velocity too.
  if (use_observer_) u_.segment<3>(3) = b.v_WB_W;
  u_.tail(kNumJoints) = s.qd_rad_s;
  // Kinematics and h (Jacobians, p_BF, the leg's bias torques), and the mass matrix for the
  // momentum observer; the CoM of compute_all is not needed at the servo rate.
  model::forward_kinematics(model_, data_, q_, u_);
  model::nonlinear_effects(model_, data_);
  if (use_observer_) model::crba(model_, data_);

  const Eigen::Matrix3d R_BW = b.R_WB.transpose();
  std::array<double, kNumFeet> contact_probability{};
  for (int f = 0; f < kNumFeet; ++f) {
    model::contact_jacobian(model_, data_, frame_[f], Jc_);
    const Eigen::Isometry3d X_BF = model::frame_pose(model_, data_, frame_[f]);  // W-aligned
    const Eigen::Vector3d p_BF_W = X_BF.translation();
    feet[f].p_BF_B = R_BW * p_BF_W;
    // The foot's toe and heel with the measured (passive) ankle angle: the frame is oriented
    // like the foot at zero ankle angle, and the ankle turns the foot about its y axis.
    const Eigen::Matrix3d R_WFoot = X_BF.linear() * Eigen::AngleAxisd(s.ankle_q_rad[f], Eigen::Vector3d::UnitY());
    const double z_toe = (R_WFoot * Eigen::Vector3d(l_toe_m_, 0.0, -sole_height_m_)).z();
    const double z_heel = (R_WFoot * Eigen::Vector3d(-l_heel_m_, 0.0, -sole_height_m_)).z();
    z_sole_low_B_m_[f] = p_BF_W.z() + std::min(z_toe, z_heel);
    // Joint-rate part only (J_a qdot_a), as the filter expects.
    feet[f].v_BF_B = R_BW * (Jc_.bottomRows<3>().rightCols<kNumJoints>() * s.qd_rad_s);
    Eigen::Vector3d v_roll_B = Eigen::Vector3d::Zero();  // the ankle's rolling velocity, B
    if (rolling_foot_odometry_) {
      // The filter takes the ankle to be at rest in stance. The foot stands on its toe and heel
      // spheres and has no roll joint: as the leg tilts sideways the foot rolls on them about its
      // long axis, about the contact line sole_height_m below the ankle, which then moves at
      // v_A = (w_F . x_F) x_F x r_CA (pure rolling; 8-10 % of the lateral speed, docs/estimation.md).
      // Counted as foot velocity relative to the base: v_WB = v_A - R (w x p_BF + v_BF), below
      // once the foot's load is known.
      model::frame_jacobian(model_, data_, frame_[f], J_frame_);
      const Eigen::Vector3d w_F_W = J_frame_.topRows<3>() * u_;
      // On flat ground the toe-heel line lies level and the contact line is straight below the
      // ankle: the level heading of the foot's x axis and a vertical lever (a pitched foot's own
      // x axis would pick up its yaw rate as roll).
      const Eigen::Vector2d x_h = R_WFoot.col(0).head<2>();
      const double n = x_h.norm();
      if (n > 1e-6) {
        const Eigen::Vector3d x_F_W(x_h.x() / n, x_h.y() / n, 0.0);
        const Eigen::Vector3d v_A_W = (w_F_W.dot(x_F_W) * x_F_W).cross(Eigen::Vector3d(0.0, 0.0, sole_height_m_));
        v_roll_B = R_BW * v_A_W;
      }
    }

    // Contact wrench from the leg's measured torques: J_ca' f = M_a udot + h_a - tau, with
    // M_a udot from the momentum observer (residual r = J_ca' f: tau_model = tau + r), or
    // quasi-static (M_a udot = 0).
    const int j0 = 4 * f;
    const Eigen::Matrix4d J_ca_T = Jc_.block<4, 4>(0, 6 + j0).transpose();
    const Eigen::Vector4d tau_meas = state_.tau_meas_Nm.segment<4>(j0);
    Eigen::Vector4d tau_model = data_.h.segment<4>(6 + j0);
    if (use_observer_)
      tau_model = tau_meas + observer_[f].update(data_.M.middleRows(6 + j0, 4), u_, tau_model, tau_meas, dt_s);
    const estimation::ContactForceEstimate& c = contact_[f].update(J_ca_T, tau_meas, tau_model, dt_s);
    state_.f_c_est[f] = c.f_c;
    contact_probability[f] = c.probability;
    // A foot rolls over the ground only while it is loaded: weighted by the force-based contact
    // probability (contact_off_N .. contact_on_N -> 0 .. 1), an unloading foot that tips as it
    // lifts off adds nothing (unweighted, a 30 N s push from behind-right at 1 m/s fell).
    feet[f].v_BF_B -= c.probability * v_roll_B;
  }
  // The filter takes stance from the gait (contact state driven by the force estimate,
  // with hysteresis and kinematic touchdown gates, weighted by the stance timing:
  // gait/stance_ramp.h; optionally by the force-based contact probability), and a foot
  // clearly above the other one is never in stance.
  // Heights compare the lower of each foot's toe and heel (a heel-first landing has the ankle
  // several cm up while the heel is down).
  for (int f = 0; f < kNumFeet; ++f) {
    const double above = z_sole_low_B_m_[f] - z_sole_low_B_m_[1 - f];
    const double load = stance_trust_from_contact_force_ ? contact_probability[f] : 1.0;
    feet[f].stance_probability = above <= touchdown_clearance_m_ ? stance_trust_[f] * load : 0.0;
  }
}

void EstimationStage::reset(const SensorFrame& s, double base_height_m) {
  estimation::FeetKinematics feet;
  estimation::ImuSample imu = s.imu;
  estimator_.update(imu, feet, 1e-3);  // initialises the orientation from the IMU
  for (auto& c : contact_) c.reset();
  for (auto& o : observer_) o.reset();
  update(s, 1e-3, {1.0, 1.0});
  kinematics(s, feet, 1e-3);
  for (auto& f : feet) f.stance_probability = 1.0;
  estimator_.reset_base(Eigen::Vector3d(0.0, 0.0, base_height_m), Eigen::Vector3d::Zero(), feet);
  state_.base = estimator_.state();
}

const EstimatedState& EstimationStage::update(const SensorFrame& s, double dt_s,
                                              const std::array<double, kNumFeet>& stance_trust,
                                              const estimation::BaseState* base_override) {
  stance_trust_ = stance_trust;
  state_.t_s = s.t_s;
  state_.q_rad = s.q_rad;
  state_.qd_rad_s = s.qd_rad_s;
  state_.ankle_q_rad = s.ankle_q_rad;
  state_.ankle_qd_rad_s = s.ankle_qd_rad_s;
  // Joint torque from the chamber pressures, optionally less the modelled seal friction at the
  // piston velocity: tau = r(q) (p_A A_A - p_B A_B [- F_friction(r(q) qdot)]).
  for (int j = 0; j < kNumJoints; ++j) {
    const robot::HydraulicActuatorParams& a = robot_.actuators[j];
    const double r_m = a.linkage.moment_arm_m(s.q_rad[j]);
    double force_N = s.p_A_Pa[j] * a.cylinder.area_A_m2() - s.p_B_Pa[j] * a.cylinder.area_B_m2();
    if (subtract_seal_friction_) force_N -= a.friction.force_N(r_m * s.qd_rad_s[j]);
    state_.tau_meas_Nm[j] = r_m * force_N;
  }
  estimation::FeetKinematics feet;
  kinematics(s, feet, dt_s);
  const estimation::EstimatorStatus st = estimator_.update(s.imu, feet, dt_s);
  if (st == estimation::EstimatorStatus::kBadInput || st == estimation::EstimatorStatus::kReset) ++bad_ticks_;
  state_.base = base_override ? *base_override : estimator_.state();
  for (int f = 0; f < kNumFeet; ++f) {
    const Eigen::Vector3d p_BF_W = state_.base.R_WB * feet[f].p_BF_B;
    state_.p_WA[f] = state_.base.p_WB + p_BF_W;
    state_.z_sole_low_W_m[f] = state_.base.p_WB.z() + z_sole_low_B_m_[f];
    state_.v_WB_kin_W[f] = -(state_.base.w_WB_W.cross(p_BF_W) + state_.base.R_WB * feet[f].v_BF_B);
  }
  state_.valid = state_.base.valid;
  return state_;
}

}  // namespace strider::controller
