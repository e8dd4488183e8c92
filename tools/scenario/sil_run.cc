#include "tools/scenario/sil_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <thread>

#include "control/controller/cascade_controller.h"
#include "control/model/configuration.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/plant/plant_sim.h"
#include "tools/scenario/can_round_trip.h"
#include "tools/scenario/json_writer.h"

namespace strider::scenario {

// The robot's sensors as the controller's sensor frame (the drivers do this on the robot).
void to_frame(const plant::SensorReadings& r, controller::SensorFrame& s) {
  s.t_s = r.t_s;
  for (int j = 0; j < controller::kNumJoints; ++j) {
    s.q_rad[j] = r.q_rad[j];
    s.qd_rad_s[j] = r.qd_rad_s[j];
    s.p_A_Pa[j] = r.p_A_Pa[j];
    s.p_B_Pa[j] = r.p_B_Pa[j];
  }
  s.ankle_q_rad = r.ankle_q_rad;
  s.ankle_qd_rad_s = r.ankle_qd_rad_s;
  s.imu.quat_WB = r.quat_WB;
  s.imu.gyro_B_radps = r.gyro_B_radps;
  s.imu.f_B_mps2 = r.f_B_mps2;
}

void to_plant(const controller::ActuatorCommand& a, plant::ActuatorCommands& c) {
  for (int j = 0; j < controller::kNumJoints; ++j) {
    c.spool[j] = a.spool[j];
    c.tau_des_Nm[j] = a.tau_des_Nm[j];
  }
  c.ankle_tau_Nm = a.ankle_tau_Nm;
}

namespace {

TruthSample truth_sample(const plant::GroundTruth& g) {
  TruthSample t;
  t.t_s = g.t_s;
  t.p_WB = g.p_WB_m;
  t.rpy_rad = model::euler_zyx(g.quat_WB.toRotationMatrix());
  t.v_WB_W = g.v_WB_W_mps;
  return t;
}

}  // namespace

SilResult run_sil(const Scenario& sc, const SilOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const robot::RobotConfig robot = robot::load_robot_config(opt.robot_yaml);
  const model::Model model = controller::load_controller_model(robot);
  controller::ControllerSettings cs = opt.controller;
  cs.lower_layer = sc.controller == ControllerKind::kMpcThoc ? controller::LowerLayer::kThoc
                                                              : controller::LowerLayer::kJacobianTranspose;
  cs.height_m = sc.height_m;

  plant::PlantOptions po;
  po.actuator = sc.plant.actuator == ActuatorKind::kHydraulic ? plant::ActuatorKind::kHydraulic
                                                             : plant::ActuatorKind::kIdeal;
  po.variation = sc.plant.variation;  // the plant's copy only: the controller keeps `robot` and `model`
  po.seed = sc.plant.seed;
  po.servo_period_s = cs.servo_period_s;
  plant::PlantSim sim;
  sim.configure(robot, po);
  sim.reset();
  // Disturbances at the base CoM unless a point is given (scenario convention).
  const Eigen::Vector3d base_com_B = model.bodies[0].com_B;
  for (const Disturbance& d : sc.disturbances) {
    plant::Disturbance pd;
    pd.t0_s = d.t0_s;
    pd.t1_s = d.t1_s;
    pd.force_W_N = d.force_W_N;
    pd.point_B_m = d.point_B_m.value_or(base_com_B);
    if (!sim.add_disturbance(pd)) throw std::runtime_error(sc.source + ": too many disturbances");
  }

  controller::CascadeController ctrl(model, robot, cs, opt.cascade);
  controller::SensorFrame frame;
  // The sensors as the servo thread gets them: decoded from the nodes' TPDOs, or directly.
  const auto read_sensors = [&] {
    if (opt.bus.sensors_through_can) sensors_through_can(sim.sensors(), frame);
    else to_frame(sim.sensors(), frame);
  };
  read_sensors();
  ctrl.reset(frame, sc.height_m);

  SilResult res;
  std::vector<TruthSample> samples;
  const long n_ticks = std::lround(sc.duration_s / cs.servo_period_s);
  if (!(opt.log_rate_Hz >= 1.0 && opt.log_rate_Hz <= 1.0 / cs.servo_period_s))
    throw std::runtime_error("log rate must be between 1 Hz and the servo rate, got " + std::to_string(opt.log_rate_Hz));
  const int log_every = std::max(1, static_cast<int>(std::lround(1.0 / (opt.log_rate_Hz * cs.servo_period_s))));
  samples.reserve(static_cast<std::size_t>(n_ticks / log_every + 2));
  res.log.reserve(samples.capacity());
  // What the nodes apply: before the first leg command their fail-safe (spool centred, motors limp).
  plant::ActuatorCommands pc;
  double fall_t = -1.0;
  GaitQualityMeter gait;
  bool gait_fallen = false;
  int last_progress = -1;
  for (long k = 0; k < n_ticks; ++k) {
    const double t = k * cs.servo_period_s;
    const VelocityCommand v = sc.command.at(t);
    controller::MotionCommand cmd;
    cmd.vx_mps = v.vx_mps;
    cmd.vy_mps = v.vy_mps;
    cmd.wz_radps = v.wz_radps;
    cmd.height_m = sc.height_m;
    cmd.mode = controller::Mode::kWalk;

    // Cycle k (docs/can-protocol.md): SYNC k, the nodes answer with the sensors at t_k.
    read_sensors();
    const long mpc_runs = ctrl.mpc_runs(), thoc_runs = ctrl.thoc_runs();
    // estimator: ground_truth (debugging only): the controller's base state from the plant.
    estimation::BaseState truth_base;
    const bool use_truth = sc.estimator == EstimatorKind::kGroundTruth;
    if (use_truth) {
      const plant::GroundTruth& g = sim.truth();
      truth_base.p_WB = g.p_WB_m;
      truth_base.v_WB_W = g.v_WB_W_mps;
      truth_base.quat_WB = g.quat_WB;
      truth_base.R_WB = g.quat_WB.toRotationMatrix();
      truth_base.rpy_rad = model::euler_zyx(g.quat_WB.toRotationMatrix());
      truth_base.w_WB_B = g.w_WB_B_radps;
      truth_base.w_WB_W = truth_base.R_WB * g.w_WB_B_radps;
      truth_base.valid = true;
    }
    // The servo thread's tick k; its leg command reaches the nodes before SYNC k + 1.
    const controller::ActuatorCommand& act = ctrl.tick(frame, cmd, use_truth ? &truth_base : nullptr);
    if (ctrl.mpc_runs() != mpc_runs) res.timing.mpc_solve_us.push_back(ctrl.plan().solve_time_us);
    if (ctrl.thoc_runs() != thoc_runs && cs.lower_layer == controller::LowerLayer::kThoc)
      res.timing.thoc_solve_us.push_back(ctrl.torque().solve_time_us);
    const auto to_nodes = [&] {
      if (opt.bus.commands_through_can) command_through_can(act, pc);
      else to_plant(act, pc);
    };
    // Physics over [t_k, t_(k+1)]: the nodes apply a leg command at the SYNC after it arrived,
    // so this period runs the command of tick k - 1 (held one period) unless the bus is off.
    if (!opt.bus.command_at_next_sync) to_nodes();
    if (sim.step(pc) != plant::PlantStatus::kOk) break;
    if (opt.bus.command_at_next_sync) to_nodes();
    if (!gait_fallen) {  // gait quality at the plant rate, until the first fallen sample
      const plant::GroundTruth& g = sim.truth();
      gait_fallen = is_fallen(truth_sample(g));
      if (!gait_fallen) gait.add(g.t_s, {g.f_foot_W_N[0].z(), g.f_foot_W_N[1].z()}, g.sole_z_W_m);
    }
    if (opt.realtime)
      std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>((k + 1) * cs.servo_period_s)));

    if ((k + 1) % log_every == 0) {
      const plant::GroundTruth& g = sim.truth();
      LogRow row;
      row.truth = truth_sample(g);
      row.cmd = sc.command.at(g.t_s);
      const controller::EstimatedState& est = ctrl.estimate();
      row.v_est_W = est.base.v_WB_W;
      row.v_kin_W = est.v_WB_kin_W;
      row.z_est_m = est.base.p_WB.z();
      row.rpy_est_rad = est.base.rpy_rad;
      row.f_foot_true_W_N = g.f_foot_W_N;
      for (int f = 0; f < 2; ++f) {
        row.fz_toe_true_N[f] = g.f_toe_W_N[f].z();
        row.fz_heel_true_N[f] = g.f_heel_W_N[f].z();
      }
      row.sole_z_true_m = g.sole_z_W_m;
      for (int i = 0; i < 8; ++i) {
        row.f_mpc[i] = ctrl.plan().f_mpc[i];
        row.f_total[i] = ctrl.torque().f_total[i];
        row.tau_Nm[i] = ctrl.torque().tau_Nm[i];
        row.tau_meas_Nm[i] = est.tau_meas_Nm[i];
        row.qd_true_rad_s[i] = g.qd_rad_s[i];
        row.q_true_rad[i] = g.q_rad[i];
        row.tau_true_Nm[i] = g.tau_Nm[i];
        row.spool_true[i] = g.spool[i];
      }
      for (int f = 0; f < 2; ++f) {
        row.ankle_q_true_rad[f] = g.ankle_q_rad[f];
        row.ankle_tau_true_Nm[f] = g.ankle_tau_Nm[f];
      }
      row.stance = ctrl.torque().stance;
      row.fz_est_N = {est.f_c_est[0][3], est.f_c_est[1][3]};
      row.p_WA = est.p_WA;
      row.foothold_W = ctrl.plan().foothold_W;
      row.thoc_level_residual = ctrl.torque().level_residual;
      row.thoc_yaw_residual = ctrl.torque().yaw_residual;
      for (int f = 0; f < 2; ++f) row.swing_des_W[f] = ctrl.wbc().swing_target(f);
      samples.push_back(row.truth);
      res.log.push_back(row);
      if (fall_t < 0.0 && is_fallen(row.truth)) fall_t = row.truth.t_s;
    }
    if (fall_t >= 0.0 && t > fall_t + 0.5) break;
    if (opt.progress && static_cast<int>(t) != last_progress) {
      last_progress = static_cast<int>(t);
      opt.progress(t, sc.duration_s);
    }
  }
  res.completed = !samples.empty() && (samples.back().t_s >= sc.duration_s - 0.011 || fall_t >= 0.0);
  res.metrics = compute_metrics(sc, samples);
  res.metrics.gait = gait.result();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

namespace {
void percentiles(JsonWriter& j, std::vector<double> v) {
  j.begin_object();
  if (v.empty()) {
    j.key("p50").null().key("p99").null().key("max").null();
  } else {
    std::sort(v.begin(), v.end());
    auto at = [&](double p) { return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))]; };
    j.key("p50").value(at(0.5)).key("p99").value(at(0.99)).key("max").value(v.back());
  }
  j.end_object();
}
}  // namespace

void write_report(const std::string& dir, const Scenario& sc, const SilResult& r, const std::string& mode,
                  const std::string& clock, const ReportExtras& extras) {
  const std::string path = dir + "/report.json";
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  const Metrics& m = r.metrics;
  JsonWriter j(out);
  j.begin_object();
  j.key("scenario").value(sc.name).key("mode").value(mode).key("clock").value(clock);
  j.key("controller").value(to_string(sc.controller)).key("actuator").value(to_string(sc.plant.actuator));
  j.key("estimator").value(to_string(sc.estimator));
  const plant::PlantVariation& pv = sc.plant.variation;
  j.key("plant").begin_object();
  j.key("seed").value(static_cast<double>(sc.plant.seed)).key("base_mass_scale").value(pv.base_mass_scale);
  j.key("friction").value(pv.friction).key("extra_sensor_latency_ms").value(1e3 * pv.extra_sensor_latency_s);
  j.key("valve_bandwidth_scale").value(pv.valve_bandwidth_scale);
  j.key("supply_pressure_scale").value(pv.supply_pressure_scale);
  j.key("imu_roll_bias_deg").value(pv.imu_roll_bias_rad * 180.0 / std::numbers::pi);
  j.key("imu_pitch_bias_deg").value(pv.imu_pitch_bias_rad * 180.0 / std::numbers::pi);
  j.end_object();
  j.key("transport").value(extras.transport.empty() ? std::string("none") : extras.transport);
  j.key("duration_s").value(m.duration_s).key("completed").value(r.completed);
  j.key("fell").value(m.fell).key("fall_time_s").value(m.fall_time_s);
  j.key("vx_cmd_final_mps").value(m.vx_cmd_final_mps).key("vx_mean_last2s_mps").value(m.vx_mean_last2s_mps);
  // Metrics judged after the first 2 s are null when the run ended before then.
  const auto settled = [&](double v) { return m.settled_samples > 0 ? std::optional<double>(v) : std::nullopt; };
  j.key("vx_rms_error_mps").value(settled(m.vx_rms_error_mps));
  j.key("max_tracked_speed_mps").value(m.max_tracked_speed_mps);
  j.key("height_mean_m").value(settled(m.height_mean_m)).key("height_min_m").value(settled(m.height_min_m));
  j.key("height_max_m").value(settled(m.height_max_m));
  j.key("roll_abs_max_rad").value(settled(m.roll_abs_max_rad));
  j.key("pitch_abs_max_rad").value(settled(m.pitch_abs_max_rad));
  j.key("yaw_abs_max_rad").value(settled(m.yaw_abs_max_rad)).key("lateral_drift_m").value(m.lateral_drift_m);
  j.key("gait").begin_object();
  j.key("peak_fz_N").value(m.gait.peak_fz_N).key("swings").value(static_cast<double>(m.gait.swings));
  j.key("apex_clearance_p50_m").value(m.gait.apex_p50_m).key("apex_clearance_min_m").value(m.gait.apex_min_m);
  j.end_object();
  j.key("disturbances").begin_array();
  for (const DisturbanceOutcome& d : m.disturbances) {
    j.begin_object();
    j.key("t0").value(d.disturbance.t0_s).key("t1").value(d.disturbance.t1_s);
    j.key("force_N").begin_array();
    for (int i = 0; i < 3; ++i) j.value(d.disturbance.force_W_N[i]);
    j.end_array();
    j.key("impulse_Ns").value(d.disturbance.impulse_Ns()).key("survived").value(d.survived);
    j.key("recovery_s").value(d.recovery_s);
    j.end_object();
  }
  j.end_array();
  j.key("timing").begin_object();
  j.key("mpc_solve_us");
  percentiles(j, r.timing.mpc_solve_us);
  j.key("thoc_solve_us");
  percentiles(j, r.timing.thoc_solve_us);
  if (!extras.timing_json.empty()) j.raw_members(extras.timing_json);
  j.end_object();
  if (!extras.error.empty()) j.key("error").value(extras.error);
  j.key("wall_s").value(r.wall_s);
  j.end_object();
  if (!out) throw std::runtime_error(path + ": write failed");
}

void write_log_csv(const std::string& path, const std::vector<LogRow>& log) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  // One column per hydraulic joint, in robot::kHydraulicJointNames order: "<prefix>_<joint>".
  auto joint_columns = [&](const char* prefix, const char* sep_after) {
    for (std::size_t i = 0; i < robot::kHydraulicJointNames.size(); ++i)
      out << prefix << '_' << robot::kHydraulicJointNames[i]
          << (i + 1 < robot::kHydraulicJointNames.size() ? "," : sep_after);
  };
  out << "t_s,vx_cmd_mps,vy_cmd_mps,wz_cmd_radps,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,vx_mps,vy_mps,vz_mps,"
         "vx_est_mps,vy_est_mps,z_est_m,roll_est_rad,pitch_est_rad,yaw_est_rad,"
         "fz_true_l_N,fz_true_r_N,fx_true_l_N,fx_true_r_N,fy_true_l_N,fy_true_r_N,"
         "mpc_tz_l,mpc_fx_l,mpc_fy_l,mpc_fz_l,mpc_tz_r,mpc_fx_r,mpc_fy_r,mpc_fz_r,"
         "tot_tz_l,tot_fx_l,tot_fy_l,tot_fz_l,tot_tz_r,tot_fx_r,tot_fy_r,tot_fz_r,";
  joint_columns("tau", ",");
  out << "stance_l,stance_r,fz_est_l_N,fz_est_r_N,"
         "ankle_x_l,ankle_y_l,ankle_z_l,ankle_x_r,ankle_y_r,ankle_z_r,hold_x_l,hold_y_l,hold_z_l,hold_x_r,hold_y_r,hold_z_r,"
         "res_l1,res_l2,res_l3,res_l4,res_l5,res_l6,sw_x_l,sw_y_l,sw_z_l,sw_x_r,sw_y_r,sw_z_r,"
         "vkin_x_l,vkin_y_l,vkin_z_l,vkin_x_r,vkin_y_r,vkin_z_r,fz_toe_l,fz_toe_r,fz_heel_l,fz_heel_r,";
  joint_columns("taum", ",");
  joint_columns("qd", ",");
  joint_columns("spool", ",");
  joint_columns("taut", ",");
  joint_columns("qt", ",");
  out << "res_yaw,ankle_qt_l,ankle_qt_r,ankle_taut_l,ankle_taut_r\n";
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.6g,", v);
    out << buf;
  };
  for (const LogRow& r : log) {
    put(r.truth.t_s);
    put(r.cmd.vx_mps), put(r.cmd.vy_mps), put(r.cmd.wz_radps);
    for (int i = 0; i < 3; ++i) put(r.truth.p_WB[i]);
    for (int i = 0; i < 3; ++i) put(r.truth.rpy_rad[i]);
    for (int i = 0; i < 3; ++i) put(r.truth.v_WB_W[i]);
    put(r.v_est_W.x()), put(r.v_est_W.y()), put(r.z_est_m);
    for (int i = 0; i < 3; ++i) put(r.rpy_est_rad[i]);
    for (int axis : {2, 0, 1})
      for (int f = 0; f < 2; ++f) put(r.f_foot_true_W_N[f][axis]);
    for (double v : r.f_mpc) put(v);
    for (double v : r.f_total) put(v);
    for (double v : r.tau_Nm) put(v);
    out << (r.stance[0] ? 1 : 0) << ',' << (r.stance[1] ? 1 : 0) << ',';
    std::snprintf(buf, sizeof buf, "%.6g,%.6g", r.fz_est_N[0], r.fz_est_N[1]);
    out << buf;
    auto put_feet = [&](const std::array<Eigen::Vector3d, 2>& v) {
      for (int f = 0; f < 2; ++f)
        for (int i = 0; i < 3; ++i) {
          std::snprintf(buf, sizeof buf, ",%.6g", v[f][i]);
          out << buf;
        }
    };
    put_feet(r.p_WA);
    put_feet(r.foothold_W);
    for (double v : r.thoc_level_residual) {
      std::snprintf(buf, sizeof buf, ",%.6g", v);
      out << buf;
    }
    put_feet(r.swing_des_W);
    put_feet(r.v_kin_W);
    for (const auto* v : {&r.fz_toe_true_N, &r.fz_heel_true_N})
      for (int f = 0; f < 2; ++f) {
        std::snprintf(buf, sizeof buf, ",%.6g", (*v)[f]);
        out << buf;
      }
    for (const auto* a : {&r.tau_meas_Nm, &r.qd_true_rad_s, &r.spool_true, &r.tau_true_Nm, &r.q_true_rad})
      for (double v : *a) {
        std::snprintf(buf, sizeof buf, ",%.6g", v);
        out << buf;
      }
    std::snprintf(buf, sizeof buf, ",%.6g", r.thoc_yaw_residual);
    out << buf;
    for (const auto* a : {&r.ankle_q_true_rad, &r.ankle_tau_true_Nm})
      for (double v : *a) {
        std::snprintf(buf, sizeof buf, ",%.6g", v);
        out << buf;
      }
    out << '\n';
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace strider::scenario
