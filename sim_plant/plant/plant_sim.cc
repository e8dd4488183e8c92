#include "sim_plant/plant/plant_sim.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace strider::plant {
namespace {

// Contact model: soft-but-stiff spheres on a plane. solref time constant 5 ms
// (>= 2 timesteps as MuJoCo requires; ~ 6 mm static sink under 45 kg on two spheres
// would be too soft with the default 20 ms), damping ratio 1; solimp from 0.9 to 0.95.
constexpr double kSolrefTimeConst_s = 0.005;
constexpr double kSolrefDampRatio = 1.0;
const double kSolimp[5] = {0.9, 0.95, 0.001, 0.5, 2.0};

// Settling PD used only inside reset() (a plant-internal fixture, not a controller).
constexpr double kSettleKp_Nm_rad = 3000.0;
constexpr double kSettleKd_Nms_rad = 60.0;

int joint_id(const mjModel* m, std::string_view name, const std::string& urdf) {
  const int id = mj_name2id(m, mjOBJ_JOINT, std::string(name).c_str());
  if (id < 0) throw std::runtime_error(urdf + ": MuJoCo model has no joint '" + std::string(name) + "'");
  return id;
}

}  // namespace

void PlantSim::configure(const robot::RobotConfig& robot, const PlantOptions& options) {
  robot_ = vary_robot(robot, options.variation);  // checks the variation
  options_ = options;
  const PlantVariation& var = options.variation;
  const double ratio = options.servo_period_s / options.timestep_s;
  if (options.timestep_s <= 0.0 || options.timestep_s > 0.0005 + 1e-12)
    throw std::runtime_error("PlantOptions.timestep_s: expected 0 < timestep <= 0.0005 s");
  if (std::abs(ratio - std::round(ratio)) > 1e-9)
    throw std::runtime_error("PlantOptions.servo_period_s: expected an integer multiple of timestep_s");

  // MuJoCo model: URDF + floor; solver settings set on the compiled model.
  FloatingModelOptions fm;
  fm.world_xml = R"(<geom name="floor" type="plane" size="0 0 1" pos="0 0 0"/>)";
  model_ = load_floating_model(robot_.urdf_path, fm);
  mjModel* m = model_.get();
  m->opt.timestep = options.timestep_s;
  m->opt.integrator = mjINT_IMPLICIT;
  if (!options.gravity) m->opt.gravity[0] = m->opt.gravity[1] = m->opt.gravity[2] = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    m->geom_friction[3 * g + 0] = var.friction;
    m->geom_friction[3 * g + 1] = 0.005;   // torsional, m
    m->geom_friction[3 * g + 2] = 0.0001;  // rolling, m
    m->geom_condim[g] = 3;
    m->geom_solref[2 * g + 0] = kSolrefTimeConst_s;
    m->geom_solref[2 * g + 1] = kSolrefDampRatio;
    for (int k = 0; k < 5; ++k) m->geom_solimp[mjNIMP * g + k] = kSolimp[k];
  }

  // Base link = body of the free joint.
  const int free_jnt = mj_name2id(m, mjOBJ_JOINT, "root");
  base_body_ = m->jnt_bodyid[free_jnt];
  m->body_mass[base_body_] *= var.base_mass_scale;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * base_body_ + k] *= var.base_mass_scale;

  // Joint addresses, ankle damping, foot contact geoms (toe = forward sphere).
  for (int i = 0; i < kNumHydraulic; ++i) {
    const int j = joint_id(m, robot::kHydraulicJointNames[i], robot.urdf_path);
    hyd_qpos_[i] = m->jnt_qposadr[j];
    hyd_dof_[i] = m->jnt_dofadr[j];
  }
  for (int i = 0; i < kNumAnkles; ++i) {
    const int j = joint_id(m, robot::kFootMotorJointNames[i], robot.urdf_path);
    ankle_qpos_[i] = m->jnt_qposadr[j];
    ankle_dof_[i] = m->jnt_dofadr[j];
    m->dof_damping[ankle_dof_[i]] = robot.foot_motors[i].damping_Nm_s_rad;
    foot_body_[i] = m->jnt_bodyid[j];
    int n = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != foot_body_[i]) continue;
      if (n == 2) throw std::runtime_error(robot.urdf_path + ": foot of " + robot.foot_motors[i].joint +
                                           " has more than two collision spheres (toe, heel)");
      foot_geoms_[i][n++] = g;
    }
    if (n != 2) throw std::runtime_error(robot.urdf_path + ": foot of " + robot.foot_motors[i].joint +
                                         " needs two collision spheres (toe, heel)");
    if (m->geom_pos[3 * foot_geoms_[i][0]] < m->geom_pos[3 * foot_geoms_[i][1]])
      std::swap(foot_geoms_[i][0], foot_geoms_[i][1]);
  }

  data_.reset(mj_makeData(m));
  if (!data_) throw std::runtime_error("PlantSim: mj_makeData failed");
  mj_setConst(m, data_.get());

  // Actuators and sensors.
  hydraulic_.clear();
  hydraulic_.reserve(kNumHydraulic);
  for (int i = 0; i < kNumHydraulic; ++i) {
    const auto& a = robot_.actuators[i];  // valve bandwidth and supply pressure as varied
    hydraulic_.emplace_back(a, options.hydraulic_substep_s);
    ideal_[i] = LaggedTorqueSource(a.limits.effort_Nm, a.ideal_time_constant_s);
  }
  for (int i = 0; i < kNumAnkles; ++i) {
    const auto& f = robot.foot_motors[i];
    foot_motor_[i] = LaggedTorqueSource(std::min(f.max_torque_Nm, f.limits.effort_Nm), f.time_constant_s,
                                        f.max_velocity_rad_s);
  }
  sensors_.emplace(robot_.sensors, options.seed, options.sensor_noise, var.imu_mount_BI());
  compute_standing_pose();
  reset();
}

void PlantSim::compute_standing_pose() {
  // Leg geometry from the compiled model at the zero pose (base at the origin).
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  mj_kinematics(m, d);
  const int hip_pitch_body = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, "l_hip_pitch")];
  const int knee_body = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, "l_knee")];
  const Eigen::Map<const Eigen::Vector3d> p_hip(d->xpos + 3 * hip_pitch_body), p_knee(d->xpos + 3 * knee_body),
      p_ankle(d->xpos + 3 * foot_body_[0]);
  const double l1 = (p_knee - p_hip).norm(), l2 = (p_ankle - p_knee).norm();
  const int toe = foot_geoms_[0][0];
  const double sole_drop = p_ankle.z() - (d->geom_xpos[3 * toe + 2] - m->geom_size[3 * toe]);
  const double Lv = robot_.standing_base_height_m + p_hip.z() - sole_drop;  // hip to ankle, vertical
  const double l_min = std::abs(l1 - l2) + 1e-3, l_max = l1 + l2 - 1e-3;
  // Leg IK in the sagittal plane for the ankle at (ax, -Lv) from the hip, foot level:
  // thigh at hip pitch, shank at hip + knee (positive angles swing a link backward).
  const auto solve = [&](double ax) {
    const double D = std::sqrt(ax * ax + Lv * Lv);
    if (D >= l_max || D <= l_min)
      throw std::runtime_error(robot_.source_path + ": standing.base_height_m: the leg cannot reach (hip-ankle " +
                               std::to_string(D) + " m)");
    const double knee = std::numbers::pi - std::acos((l1 * l1 + l2 * l2 - D * D) / (2 * l1 * l2));
    const double hip = std::atan2(-ax, Lv) - std::acos((l1 * l1 + D * D - l2 * l2) / (2 * l1 * D));
    standing_q_.fill(0.0);
    for (int leg = 0; leg < 2; ++leg) {
      standing_q_[4 * leg + 2] = hip;
      standing_q_[4 * leg + 3] = knee;
      standing_ankle_q_[leg] = -(hip + knee);
    }
  };
  // The ankles are passive in pitch: place them under the whole-body CoM so standing
  // needs no ankle torque (fixed-point iteration on the CoM - ankle offset).
  double ax = 0.0;
  for (int it = 0; it < 20; ++it) {
    solve(ax);
    mj_resetData(m, d);
    for (int i = 0; i < kNumHydraulic; ++i) d->qpos[hyd_qpos_[i]] = standing_q_[i];
    for (int i = 0; i < kNumAnkles; ++i) d->qpos[ankle_qpos_[i]] = standing_ankle_q_[i];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const double err = d->subtree_com[0] - d->xpos[3 * foot_body_[0]];
    ax += err;
    if (std::abs(err) < 1e-6) break;
  }
  solve(ax);
  standing_base_z_ = robot_.standing_base_height_m;
}

void PlantSim::reset() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  d->qpos[2] = standing_base_z_;
  for (int i = 0; i < kNumHydraulic; ++i) d->qpos[hyd_qpos_[i]] = standing_q_[i];
  for (int i = 0; i < kNumAnkles; ++i) d->qpos[ankle_qpos_[i]] = standing_ankle_q_[i];
  mj_kinematics(m, d);
  // Lower or raise the robot so the lowest contact sphere just touches the floor.
  double z_min = 1e9;
  for (const auto& foot : foot_geoms_)
    for (int g : foot) z_min = std::min(z_min, d->geom_xpos[3 * g + 2] - m->geom_size[3 * g]);
  d->qpos[2] -= z_min;

  // Settle under the internal PD; the final PD torques become the actuators' initial output.
  std::array<double, kNumHydraulic> hold{};
  const int n_settle = static_cast<int>(std::round(options_.settle_s / options_.timestep_s));
  for (int k = 0; k < n_settle; ++k) {
    for (int i = 0; i < kNumHydraulic; ++i) {
      hold[i] = kSettleKp_Nm_rad * (standing_q_[i] - d->qpos[hyd_qpos_[i]]) - kSettleKd_Nms_rad * d->qvel[hyd_dof_[i]];
      d->qfrc_applied[hyd_dof_[i]] = hold[i];
    }
    for (int i = 0; i < kNumAnkles; ++i)
      d->qfrc_applied[ankle_dof_[i]] = 0.1 * kSettleKp_Nm_rad * (standing_ankle_q_[i] - d->qpos[ankle_qpos_[i]]) -
                                       0.1 * kSettleKd_Nms_rad * d->qvel[ankle_dof_[i]];
    mj_step(m, d);
  }
  for (int i = 0; i < kNumHydraulic; ++i) {
    const double q = d->qpos[hyd_qpos_[i]];
    hydraulic_[i].reset_to_force(hold[i] / robot_.actuators[i].linkage.moment_arm_m(q));
    ideal_[i].reset(hold[i]);
    tau_hyd_[i] = hold[i];
  }
  for (int i = 0; i < kNumAnkles; ++i) {
    foot_motor_[i].reset(0.0);
    tau_ankle_[i] = 0.0;
  }
  mju_zero(d->qfrc_applied, m->nv);
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  for (int i = 0; i < kNumHydraulic; ++i) d->qfrc_applied[hyd_dof_[i]] = hold[i];
  d->time = 0.0;
  steps_ = 0;
  mj_forward(m, d);
  n_disturbances_ = 0;
  dist_force_W_.setZero();
  sensors_->reset(true_signals(), 0.0);
  update_truth();
}

void PlantSim::set_state(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& quat_WB,
                         const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& w_WB_B) {
  mjData* d = data_.get();
  for (int k = 0; k < 3; ++k) {
    d->qpos[k] = p_WB[k];
    d->qvel[k] = v_WB_W[k];
    d->qvel[3 + k] = w_WB_B[k];
  }
  d->qpos[3] = quat_WB.w(), d->qpos[4] = quat_WB.x(), d->qpos[5] = quat_WB.y(), d->qpos[6] = quat_WB.z();
  mj_forward(model_.get(), d);
  update_truth();
}

bool PlantSim::add_disturbance(const Disturbance& dist) {
  if (n_disturbances_ >= kMaxDisturbances) return false;
  disturbances_[n_disturbances_++] = dist;
  return true;
}

void PlantSim::apply_disturbances() {
  // Sum of active forces at their points; xfrc_applied acts at the base CoM, so
  // the moment (p - p_com) x F is added.
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const double t = d->time;
  const Eigen::Map<const Eigen::Vector3d> p_WB(d->xpos + 3 * base_body_), p_com(d->xipos + 3 * base_body_);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * base_body_);
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  dist_point_W_ = p_WB;
  for (int k = 0; k < n_disturbances_; ++k) {
    const auto& ds = disturbances_[k];
    if (t + 1e-9 < ds.t0_s || t + 1e-9 >= ds.t1_s) continue;
    const Eigen::Vector3d p = p_WB + R_WB * ds.point_B_m;
    F += ds.force_W_N;
    M += (p - p_com).cross(ds.force_W_N);
    dist_point_W_ = p;
  }
  dist_force_W_ = F;
  for (int k = 0; k < 3; ++k) {
    d->xfrc_applied[6 * base_body_ + k] = F[k];
    d->xfrc_applied[6 * base_body_ + 3 + k] = M[k];
  }
  (void)m;
}

void PlantSim::substep(const ActuatorCommands& cmd, double h) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int i = 0; i < kNumHydraulic; ++i) {
    const double q = d->qpos[hyd_qpos_[i]], qd = d->qvel[hyd_dof_[i]];
    tau_hyd_[i] = options_.actuator == ActuatorKind::kHydraulic ? hydraulic_[i].step(cmd.spool[i], q, qd, h)
                                                                 : ideal_[i].step(cmd.tau_des_Nm[i], qd, h);
    d->qfrc_applied[hyd_dof_[i]] = tau_hyd_[i];
  }
  for (int i = 0; i < kNumAnkles; ++i) {
    tau_ankle_[i] = foot_motor_[i].step(cmd.ankle_tau_Nm[i], d->qvel[ankle_dof_[i]], h);
    d->qfrc_applied[ankle_dof_[i]] = tau_ankle_[i];
  }
  apply_disturbances();
  mj_step(m, d);
  // Time from the step count: mj_step's d->time += timestep drifts by rounding (~1e-11 s by 20 s),
  // enough to move sensor samples to the neighbouring step.
  d->time = static_cast<double>(++steps_) * m->opt.timestep;
  sensors_->update(true_signals(), d->time);
}

PlantStatus PlantSim::step(const ActuatorCommands& cmd) {
  if (!data_) return PlantStatus::kNotConfigured;
  const int n = static_cast<int>(std::round(options_.servo_period_s / options_.timestep_s));
  for (int k = 0; k < n; ++k) substep(cmd, options_.timestep_s);
  update_truth();
  const mjData* d = data_.get();
  for (int k = 0; k < model_->nq; ++k)
    if (!std::isfinite(d->qpos[k])) return PlantStatus::kNumericalFault;
  return PlantStatus::kOk;
}

TrueSignals PlantSim::true_signals() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  TrueSignals s;
  for (int i = 0; i < kNumHydraulic; ++i) {
    s.q_rad[i] = d->qpos[hyd_qpos_[i]];
    s.p_A_Pa[i] = hydraulic_[i].state().p_A_Pa;
    s.p_B_Pa[i] = hydraulic_[i].state().p_B_Pa;
    if (options_.actuator == ActuatorKind::kIdeal) {
      // A torque source has no oil: the transducers report the chamber pressures that
      // would produce the applied torque through the actuator's seals (rod side at mid
      // supply), so torque sensing from pressures (the controller's contact-force
      // estimate, which takes the modelled seal friction off) stays consistent.
      const robot::HydraulicActuatorParams& a = robot_.actuators[i];
      const double r = a.linkage.moment_arm_m(s.q_rad[i]);
      const double force_N =
          std::abs(r) > 1e-6 ? tau_hyd_[i] / r + a.friction.force_N(r * d->qvel[hyd_dof_[i]]) : 0.0;
      s.p_B_Pa[i] = 0.5 * (a.supply_pressure_Pa + a.return_pressure_Pa);
      s.p_A_Pa[i] = (force_N + s.p_B_Pa[i] * a.cylinder.area_B_m2()) / a.cylinder.area_A_m2();
    }
  }
  for (int i = 0; i < kNumAnkles; ++i) s.ankle_q_rad[i] = d->qpos[ankle_qpos_[i]];
  s.quat_WB = Eigen::Quaterniond(d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]).normalized();
  s.w_WB_B = Eigen::Vector3d(d->qvel[3], d->qvel[4], d->qvel[5]);
  // Specific force at the base origin: free-joint qacc[0:3] is its world acceleration.
  const Eigen::Vector3d a_W(d->qacc[0], d->qacc[1], d->qacc[2]);
  const Eigen::Vector3d g_W(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  s.f_B = s.quat_WB.conjugate() * (a_W - g_W);
  return s;
}

void PlantSim::update_truth() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  GroundTruth& t = truth_;
  t.t_s = d->time;
  t.p_WB_m = Eigen::Vector3d(d->qpos[0], d->qpos[1], d->qpos[2]);
  t.quat_WB = Eigen::Quaterniond(d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]);
  t.v_WB_W_mps = Eigen::Vector3d(d->qvel[0], d->qvel[1], d->qvel[2]);
  t.w_WB_B_radps = Eigen::Vector3d(d->qvel[3], d->qvel[4], d->qvel[5]);
  for (int i = 0; i < kNumHydraulic; ++i) {
    t.q_rad[i] = d->qpos[hyd_qpos_[i]];
    t.qd_rad_s[i] = d->qvel[hyd_dof_[i]];
    t.tau_Nm[i] = tau_hyd_[i];
    t.p_A_Pa[i] = hydraulic_[i].state().p_A_Pa;
    t.p_B_Pa[i] = hydraulic_[i].state().p_B_Pa;
    t.spool[i] = hydraulic_[i].state().spool;
  }
  for (int i = 0; i < kNumAnkles; ++i) {
    t.ankle_q_rad[i] = d->qpos[ankle_qpos_[i]];
    t.ankle_qd_rad_s[i] = d->qvel[ankle_dof_[i]];
    t.ankle_tau_Nm[i] = tau_ankle_[i];
  }
  // Contact forces on the foot spheres, world frame (contact frame rows: normal, t1, t2).
  for (int f = 0; f < kNumFeet; ++f) t.f_toe_W_N[f] = t.f_heel_W_N[f] = Eigen::Vector3d::Zero();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    mjtNum f6[6];
    mj_contactForce(m, d, c, f6);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(con.frame);
    const Eigen::Vector3d f_W = frame.transpose() * Eigen::Vector3d(f6[0], f6[1], f6[2]);  // on geom2
    for (int f = 0; f < kNumFeet; ++f)
      for (int s = 0; s < 2; ++s) {
        const int g = foot_geoms_[f][s];
        if (con.geom1 != g && con.geom2 != g) continue;
        const Eigen::Vector3d on_foot = con.geom2 == g ? f_W : Eigen::Vector3d(-f_W);
        (s == 0 ? t.f_toe_W_N[f] : t.f_heel_W_N[f]) += on_foot;
      }
  }
  for (int f = 0; f < kNumFeet; ++f) {
    t.f_foot_W_N[f] = t.f_toe_W_N[f] + t.f_heel_W_N[f];
    t.sole_z_W_m[f] = 1e9;
    for (int g : foot_geoms_[f]) t.sole_z_W_m[f] = std::min(t.sole_z_W_m[f], d->geom_xpos[3 * g + 2] - m->geom_size[3 * g]);
  }
  t.disturbance_force_W_N = dist_force_W_;
  t.disturbance_point_W_m = dist_point_W_;
  t.gyro_bias_B = sensors_->gyro_bias();
  t.accel_bias_B = sensors_->accel_bias();
}

double PlantSim::total_mass_kg() const {
  double sum = 0.0;
  for (int b = 0; b < model_->nbody; ++b) sum += model_->body_mass[b];
  return sum;
}

}  // namespace strider::plant
