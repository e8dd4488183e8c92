#include "tools/scenario/hil_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "control/model/configuration.h"
#include "daemon/config/daemon_config.h"
#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tools/scenario/child_process.h"

namespace strider::scenario {
namespace {

namespace fs = std::filesystem;

constexpr double kCommandPeriod_s = 0.002;  // the THOC period: every controller read sees its own sample

// A CSV file with a header: column name -> index, rows of numbers.
struct Csv {
  std::map<std::string, int> col;
  std::vector<std::vector<double>> rows;
  int at(const std::string& path, const std::string& name) const {
    const auto it = col.find(name);
    if (it == col.end()) throw std::runtime_error(path + ": no column '" + name + "'");
    return it->second;
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  Csv c;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty (no header)");
  {
    std::stringstream ss(line);
    std::string name;
    int i = 0;
    while (std::getline(ss, name, ',')) c.col[name] = i++;
  }
  const std::size_t ncol = c.col.size();
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    std::vector<double> r;
    r.reserve(ncol);
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      r.push_back(std::strtod(p, &end));
      if (end == p) break;
      p = *end == ',' ? end + 1 : end;
    }
    if (r.size() != ncol) break;  // a partial last line (killed writer): stop there
    c.rows.push_back(std::move(r));
  }
  return c;
}

// The plant's part of the scenario (plant overrides, disturbances) as a file for --scenario.
void write_plant_scenario(const std::string& path, const Scenario& sc) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out.precision(17);
  out << "# plant part of scenario " << sc.name << " (" << sc.source << "), written by strider-scenario --mode hil\n";
  const plant::PlantVariation& v = sc.plant.variation;
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  out << "plant: {actuator: " << to_string(sc.plant.actuator) << ", base_mass_scale: " << v.base_mass_scale
      << ", friction: " << v.friction << ", extra_sensor_latency_ms: " << 1e3 * v.extra_sensor_latency_s
      << ", valve_bandwidth_scale: " << v.valve_bandwidth_scale << ", supply_pressure_scale: "
      << v.supply_pressure_scale << ", imu_roll_bias_deg: " << kDegPerRad * v.imu_roll_bias_rad
      << ", imu_pitch_bias_deg: " << kDegPerRad * v.imu_pitch_bias_rad << "}\n";
  if (!sc.disturbances.empty()) out << "disturbances:\n";
  for (const Disturbance& d : sc.disturbances)
    out << "  - {t0: " << d.t0_s << ", t1: " << d.t1_s << ", force_N: [" << d.force_W_N.x() << ", " << d.force_W_N.y()
        << ", " << d.force_W_N.z() << "]}\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The members of a JSON object file, without its braces ("" if unreadable).
std::string json_members(const std::string& path) {
  std::string s = slurp(path);
  const auto a = s.find('{'), b = s.rfind('}');
  if (a == std::string::npos || b == std::string::npos || b <= a) return "";
  s = s.substr(a + 1, b - a - 1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

// Simulated time of the last complete row of the truth CSV (-1 if none yet).
double last_truth_time(const std::string& path) {
  std::ifstream in(path, std::ios::ate);
  if (!in) return -1.0;
  const std::streamoff size = in.tellg();
  if (size < 2) return -1.0;
  const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
  in.seekg(from);
  std::string buf(static_cast<std::size_t>(size - from), '\0');
  in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
  const auto end = buf.rfind('\n');
  if (end == std::string::npos || end == 0) return -1.0;
  const auto start = buf.rfind('\n', end - 1);
  if (start == std::string::npos) return -1.0;
  return std::strtod(buf.c_str() + start + 1, nullptr);
}

}  // namespace

std::vector<TruthSample> read_truth_csv(const std::string& path, std::vector<LogRow>* rows) {
  const Csv c = read_csv(path);
  const int t = c.at(path, "t_s"), px = c.at(path, "p_WB_x_m"), qw = c.at(path, "quat_WB_w"),
            vx = c.at(path, "v_WB_W_x_mps");
  std::vector<TruthSample> out;
  out.reserve(c.rows.size());
  const char* side[2] = {"l", "r"};
  std::array<std::array<int, 2>, 2> toe_heel{};  // [foot][toe, heel] -> column of the x component
  for (int f = 0; f < 2; ++f) {
    toe_heel[f][0] = c.at(path, std::string("f_") + side[f] + "_toe_W_x_N");
    toe_heel[f][1] = c.at(path, std::string("f_") + side[f] + "_heel_W_x_N");
  }
  const int sole_z = c.at(path, "sole_z_l_m");  // then sole_z_r_m
  std::array<int, 8> q{}, qd{}, tau{};
  for (int j = 0; j < 8; ++j) {
    q[j] = c.at(path, "q_" + std::string(robot::kHydraulicJointNames[j]) + "_rad");
    qd[j] = c.at(path, "qd_" + std::string(robot::kHydraulicJointNames[j]) + "_rad_s");
    tau[j] = c.at(path, "tau_" + std::string(robot::kHydraulicJointNames[j]) + "_Nm");
  }
  std::array<int, 2> ankle_q{}, ankle_tau{};
  for (int f = 0; f < 2; ++f) {
    ankle_q[f] = c.at(path, "q_" + std::string(robot::kFootMotorJointNames[f]) + "_rad");
    ankle_tau[f] = c.at(path, "tau_" + std::string(robot::kFootMotorJointNames[f]) + "_Nm");
  }
  for (const auto& r : c.rows) {
    TruthSample s;
    s.t_s = r[t];
    s.p_WB = {r[px], r[px + 1], r[px + 2]};
    s.rpy_rad = model::euler_zyx(Eigen::Quaterniond(r[qw], r[qw + 1], r[qw + 2], r[qw + 3]).normalized().toRotationMatrix());
    s.v_WB_W = {r[vx], r[vx + 1], r[vx + 2]};
    out.push_back(s);
    if (rows) {
      LogRow row;
      row.truth = s;
      for (int f = 0; f < 2; ++f) {  // Eigen leaves fixed-size vectors uninitialised
        row.p_WA[f].setZero();
        row.foothold_W[f].setZero();
        row.swing_des_W[f].setZero();
        row.v_kin_W[f].setZero();
      }
      row.v_est_W.setZero();
      row.rpy_est_rad.setZero();
      for (int f = 0; f < 2; ++f) {
        const Eigen::Vector3d toe(r[toe_heel[f][0]], r[toe_heel[f][0] + 1], r[toe_heel[f][0] + 2]);
        const Eigen::Vector3d heel(r[toe_heel[f][1]], r[toe_heel[f][1] + 1], r[toe_heel[f][1] + 2]);
        row.f_foot_true_W_N[f] = toe + heel;
        row.fz_toe_true_N[f] = toe.z();
        row.fz_heel_true_N[f] = heel.z();
        row.sole_z_true_m[f] = r[sole_z + f];
      }
      for (int j = 0; j < 8; ++j) {
        row.q_true_rad[j] = r[q[j]];
        row.qd_true_rad_s[j] = r[qd[j]];
        row.tau_true_Nm[j] = r[tau[j]];
      }
      for (int f = 0; f < 2; ++f) {
        row.ankle_q_true_rad[f] = r[ankle_q[f]];
        row.ankle_tau_true_Nm[f] = r[ankle_tau[f]];
      }
      rows->push_back(row);
    }
  }
  return out;
}

HilResult run_hil(const Scenario& sc, const HilOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  // What HIL cannot do (the daemon runs its configured controller on its sensors only).
  if (sc.estimator != EstimatorKind::kKalman)
    throw std::runtime_error(sc.source + ": estimator: HIL runs striderd's estimator (kalman); ground_truth is SIL only");
  if (sc.controller != ControllerKind::kMpcThoc)
    throw std::runtime_error(sc.source + ": controller: HIL runs striderd's controller (mpc_thoc); use --mode sil for lmpc");
  for (const Disturbance& d : sc.disturbances)
    if (d.point_B_m) throw std::runtime_error(sc.source + ": disturbances: point_B is SIL only (strider-plant pushes at the base CoM)");
  const daemon::DaemonConfig dcfg = daemon::load_daemon_config(opt.daemon_config);

  const std::string out = opt.out_dir, ddir = out + "/daemon";
  fs::create_directories(ddir);
  const std::string plant_yaml = out + "/plant_scenario.yaml", truth = out + "/truth.csv";
  fs::remove(truth);
  write_plant_scenario(plant_yaml, sc);
  static int run_counter = 0;
  const int run = ++run_counter;  // this process's n-th run: names its bus and command sender
  const std::string clock = opt.realtime ? "realtime" : "lockstep";
  // A fresh virtual bus without bit-rate emulation: the userspace hub's two socket hops per
  // frame already cost about what the bit time would (docs/daemon.md "Hardware in the loop");
  // with both, the 3-bus schedule does not fit a 1 ms period on this host in real time.
  const std::string bus = !opt.bus_uri.empty() ? opt.bus_uri
                          : "virtual:hil-" + std::to_string(::getpid()) + "-" + std::to_string(run) +
                                "?bitrate=0";
  const int domain = opt.dds_domain >= 0 ? opt.dds_domain : 1 + static_cast<int>(::getpid() % 200);
  // Runs of other processes may share the domain: the daemon takes only this run's stream.
  const std::string sender = "strider-scenario-" + std::to_string(::getpid()) + "-" + std::to_string(run);

  HilResult res;
  // DDS first, so the daemon's reader finds the runner's writer at once.
  dds::DdsDomain dds_domain(dds::DdsSettings{domain, dcfg.dds_config_xml});
  dds::CommandWriter writer(dds_domain);

  std::vector<std::string> plant_argv = {opt.bin_dir + "/strider-plant", "--robot", opt.robot_yaml, "--bus", bus,
                                         "--clock", clock, "--scenario", plant_yaml, "--truth", truth, "--duration",
                                         std::to_string(sc.duration_s), "--seed", std::to_string(sc.plant.seed)};
  plant_argv.insert(plant_argv.end(), opt.plant_args.begin(), opt.plant_args.end());
  std::vector<std::string> daemon_argv = {opt.bin_dir + "/striderd", "--config", opt.daemon_config, "--bus", bus,
                                          "--clock", clock, "--log-dir", ddir, "--dds-domain", std::to_string(domain),
                                          "--accept-sender", sender,
                                          // a fresh plant starts at the stand-up pose: stand at once
                                          "--auto-stand"};
  if (!opt.realtime) daemon_argv.push_back("--timed-commands");
  if (!opt.controller_yaml.empty()) daemon_argv.insert(daemon_argv.end(), {"--controller", opt.controller_yaml});
  daemon_argv.insert(daemon_argv.end(), opt.daemon_args.begin(), opt.daemon_args.end());
  fs::remove(out + "/plant.log");
  fs::remove(out + "/striderd.log");
  ChildProcess plant(plant_argv, out + "/plant.log");
  // The plant opens the buses first: virtual-bus hubs are forked by the first opener and
  // inherit its scheduling (the plant's SCHED_FIFO on the real-time clock).
  {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(opt.start_timeout_s));
    while (slurp(out + "/plant.log").find("strider-plant: ready") == std::string::npos) {
      if (!plant.running())
        throw std::runtime_error("strider-plant exited (status " + std::to_string(plant.status()) + ") at start:\n" +
                                 plant.log_tail(8));
      if (std::chrono::steady_clock::now() > until)
        throw std::runtime_error("strider-plant not ready within " + std::to_string(opt.start_timeout_s) + " s");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ChildProcess daemon(daemon_argv, out + "/striderd.log");

  // The command profile, as timed commands on the daemon's clock (t_apply), then a sentinel.
  if (!writer.wait_for_readers(1, opt.start_timeout_s)) {
    res.error = "striderd did not subscribe to strider/command within " + std::to_string(opt.start_timeout_s) + " s";
  } else {
    const long n = std::lround(sc.duration_s / kCommandPeriod_s);
    dds::OperatorCommandMsg m;
    std::snprintf(m.sender_id, sizeof m.sender_id, "%s", sender.c_str());
    m.mode = dds::CommandMode::kWalk;
    for (long k = 0; k <= n && res.error.empty(); ++k) {
      const double t = static_cast<double>(k) * kCommandPeriod_s;
      const VelocityCommand v = sc.command.at(t);
      m.seq = static_cast<std::uint32_t>(k);
      m.mode = opt.estop_at_s >= 0.0 && t >= opt.estop_at_s - 1e-9 ? dds::CommandMode::kEstop : dds::CommandMode::kWalk;
      m.vx_mps = v.vx_mps, m.vy_mps = v.vy_mps, m.wz_radps = v.wz_radps;
      m.t_apply_s = t;
      m.deadline_s = 0.0;
      int tries = 0;
      while (!writer.write(m))
        if (++tries > 100) res.error = "strider/command: write failed (DDS)";
    }
    m.seq = static_cast<std::uint32_t>(n + 1);
    m.t_apply_s = 1e9;  // beyond the run: the stream never runs dry in lockstep
    writer.write(m);
  }

  // Wait for the plant to finish its duration; watch both children.
  double last_t = -1.0;
  auto last_progress = std::chrono::steady_clock::now();
  int last_report = -1;
  while (res.error.empty()) {
    if (!plant.running()) break;
    if (!daemon.running()) {
      res.error = "striderd exited (status " + std::to_string(daemon.status()) + ") during the run:\n" + daemon.log_tail(8);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double t = last_truth_time(truth);
    const auto now = std::chrono::steady_clock::now();
    if (t > last_t) {
      last_t = t;
      last_progress = now;
      if (opt.progress && static_cast<int>(t) != last_report) {
        last_report = static_cast<int>(t);
        opt.progress(t, sc.duration_s);
      }
    } else if (std::chrono::duration<double>(now - last_progress).count() > opt.stall_timeout_s) {
      res.error = "no progress for " + std::to_string(opt.stall_timeout_s) + " s at simulated t = " + std::to_string(last_t) +
                  " s (plant or daemon hung)";
    }
  }
  if (res.error.empty() && plant.status() != 0)
    res.error = "strider-plant exited with status " + std::to_string(plant.status()) + ":\n" + plant.log_tail(8);
  writer.wait_for_acks(1.0);
  const int dstatus = daemon.terminate(10.0);
  if (plant.running()) plant.terminate(5.0);
  if (res.error.empty() && dstatus != 0)
    res.error = "striderd exited with status " + std::to_string(dstatus) + " on SIGTERM:\n" + daemon.log_tail(8);

  // Results: ground truth from the plant, controller columns from the daemon.
  std::vector<LogRow> truth_rows;
  std::vector<TruthSample> samples;
  try {
    samples = read_truth_csv(truth, &truth_rows);
  } catch (const std::exception& e) {
    if (res.error.empty()) res.error = e.what();
  }
  const std::string dlog = ddir + "/striderd.csv";
  if (fs::exists(dlog)) {
    const Csv d = read_csv(dlog);
    const auto col = [&](const char* n) { return d.at(dlog, n); };
    const int t = col("t_s"), vx = col("vx_est_mps"), z = col("z_est_m"), roll = col("roll_est_rad"),
              mpc = col("mpc_tz_l"), tot = col("tot_tz_l"), tau = col("tau_0"), taum = col("taum_0"),
              spool = col("spool_0"), st = col("stance_l"), fz = col("fz_est_l_N"), ank = col("ankle_x_l"),
              hold = col("hold_x_l"), res_l = col("res_l1"), thoc_us = col("thoc_solve_us"), mpc_us = col("mpc_solve_us"),
              res_yaw = col("res_yaw");
    std::size_t j = 0;
    for (const auto& r : d.rows) {
      // The truth row nearest in time (truth at 500 Hz on odd milliseconds, the daemon's rows
      // at 100 Hz on its ticks): within one servo period.
      while (j + 1 < truth_rows.size() && truth_rows[j + 1].truth.t_s <= r[t] + 1e-9) ++j;
      if (j >= truth_rows.size() || std::abs(truth_rows[j].truth.t_s - r[t]) > 1.01e-3) continue;
      LogRow row = truth_rows[j];
      row.cmd = sc.command.at(r[t]);
      row.v_est_W = {r[vx], r[vx + 1], r[vx + 2]};
      row.z_est_m = r[z];
      row.rpy_est_rad = {r[roll], r[roll + 1], r[roll + 2]};
      for (int i = 0; i < 8; ++i) {
        row.f_mpc[i] = r[mpc + i];
        row.f_total[i] = r[tot + i];
        row.tau_Nm[i] = r[tau + i];
        row.tau_meas_Nm[i] = r[taum + i];
        row.spool_true[i] = r[spool + i];  // the commanded spool (the plant logs no spool truth)
      }
      for (int f = 0; f < 2; ++f) {
        row.stance[f] = r[st + f] != 0.0;
        row.fz_est_N[f] = r[fz + f];
        for (int i = 0; i < 3; ++i) {
          row.p_WA[f][i] = r[ank + 3 * f + i];
          row.foothold_W[f][i] = r[hold + 3 * f + i];
        }
      }
      for (int i = 0; i < 6; ++i) row.thoc_level_residual[i] = r[res_l + i];
      row.thoc_yaw_residual = r[res_yaw];
      if (r[thoc_us] > 0.0) res.run.timing.thoc_solve_us.push_back(r[thoc_us]);
      if (r[mpc_us] > 0.0) res.run.timing.mpc_solve_us.push_back(r[mpc_us]);
      res.run.log.push_back(row);
    }
  } else if (res.error.empty()) {
    res.error = dlog + ": striderd wrote no log";
  }
  res.daemon_timing_json = json_members(ddir + "/timing.json");
  {
    // The transport as the daemon reported it.
    const std::string t = slurp(ddir + "/timing.json");
    const auto k = t.find("\"transport\": \"");
    if (k != std::string::npos) {
      const auto a = k + 14, b = t.find('"', a);
      res.transport = t.substr(a, b - a);
    }
  }
  if (res.error.empty() && (samples.empty() || samples.back().t_s < sc.duration_s - 0.011))
    res.error = "the plant's ground truth ends at t = " + std::to_string(samples.empty() ? 0.0 : samples.back().t_s) +
                " s, before the scenario's " + std::to_string(sc.duration_s) + " s";
  res.run.metrics = compute_metrics(sc, samples);
  {  // gait quality from the truth log's rows (500 Hz), until the first fallen sample
    GaitQualityMeter gait;
    for (const LogRow& r : truth_rows) {
      if (is_fallen(r.truth)) break;
      gait.add(r.truth.t_s, {r.f_foot_true_W_N[0].z(), r.f_foot_true_W_N[1].z()}, r.sole_z_true_m);
    }
    res.run.metrics.gait = gait.result();
  }
  res.run.completed = res.error.empty() && !samples.empty() && samples.back().t_s >= sc.duration_s - 0.011;
  res.run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace strider::scenario
