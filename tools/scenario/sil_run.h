#pragma once
// Simulation-in-the-loop run of a scenario: the plant (MuJoCo + actuator and
// sensor models) and the cascade controller in one process, lockstep at the
// servo period. The controller sees only the plant's sensor models; metrics are
// computed from the plant's ground truth.
#include <functional>
#include <string>
#include <vector>

#include "control/controller/cascade_controller.h"
#include "control/controller/controller_settings.h"
#include "control/controller/stage_types.h"
#include "sim_plant/plant/plant_types.h"
#include "tools/scenario/metrics.h"
#include "tools/scenario/scenario.h"

namespace strider::scenario {

/// One logged row (100 Hz) of log.csv.
struct LogRow {
  TruthSample truth;
  VelocityCommand cmd;
  Eigen::Vector3d v_est_W = Eigen::Vector3d::Zero();   ///< estimator's base velocity
  double z_est_m = 0.0;
  Eigen::Vector3d rpy_est_rad = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> f_foot_true_W_N{};    ///< ground truth contact force per foot
  std::array<double, 8> f_mpc{};                       ///< [tau_yaw, fx, fy, fz] left, right
  std::array<double, 8> f_total{};                     ///< MPC + THOC relaxation
  std::array<double, 8> tau_Nm{};                      ///< commanded joint torques
  std::array<double, 8> tau_meas_Nm{};                 ///< joint torques from the chamber pressures (sensors)
  std::array<double, 8> qd_true_rad_s{};               ///< ground truth joint velocities (plant)
  std::array<double, 8> q_true_rad{};                  ///< ground truth joint positions (plant)
  std::array<double, 8> tau_true_Nm{};                 ///< ground truth actuator torques at the joints (plant)
  std::array<double, 8> spool_true{};                  ///< ground truth valve spool positions, -1..1 (plant)
  std::array<double, 2> ankle_q_true_rad{};           ///< ground truth foot-pitch (ankle) angles, left, right (plant)
  std::array<double, 2> ankle_tau_true_Nm{};           ///< ground truth foot-pitch motor torques (plant)
  std::array<bool, 2> stance{};
  std::array<double, 2> fz_est_N{};                    ///< estimator's normal force per foot
  std::array<Eigen::Vector3d, 2> p_WA{};               ///< contact (ankle) points from kinematics, W
  std::array<Eigen::Vector3d, 2> foothold_W{};         ///< planner's foothold targets, W
  std::array<double, 6> thoc_level_residual{};         ///< ||A_i X - b_i|| per THOC level (eq. 31a)
  double thoc_yaw_residual = 0.0;                       ///< THOC's base yaw row, rad/s^2 (below the swing foot)
  std::array<Eigen::Vector3d, 2> swing_des_W{};        ///< swing trajectory point (eq. 18), W
  std::array<Eigen::Vector3d, 2> v_kin_W{};            ///< base velocity from each leg's kinematics, W
  std::array<double, 2> fz_toe_true_N{}, fz_heel_true_N{};  ///< ground truth normal force at toe / heel
  std::array<double, 2> sole_z_true_m{};               ///< ground truth sole height above the floor (GroundTruth::sole_z_W_m)
};

struct TimingStats {
  std::vector<double> mpc_solve_us, thoc_solve_us;
};

struct SilResult {
  Metrics metrics;
  std::vector<LogRow> log;
  TimingStats timing;
  double wall_s = 0.0;
  bool completed = false;       ///< ran to duration_s (or stopped 0.5 s after a fall)
};

/// How SIL stands in for the CAN bus between the servo thread and the nodes (docs/can-protocol.md
/// "Cycle", docs/controller.md "Latency chain"). The defaults model striderd on the robot.
struct BusModel {
  /// The nodes apply a leg command at the next SYNC: the command computed from the sensors of
  /// tick k drives the plant over [t_(k+1), t_(k+2)]; false: over [t_k, t_(k+1)] (no bus).
  bool command_at_next_sync = true;
  /// Sensor readings through the TPDO1 codecs (quantisation, saturation): can_round_trip.h.
  bool sensors_through_can = true;
  /// Actuator commands through the leg command codec.
  bool commands_through_can = true;
};

struct SilOptions {
  std::string robot_yaml;                      ///< config/robot/strider.yaml
  controller::ControllerSettings controller;   ///< lower_layer set from the scenario
  controller::CascadeTiming cascade;           ///< rate-group hand-offs (default: striderd's)
  BusModel bus;                                ///< sensor-to-valve path (default: the CAN cycle)
  bool realtime = false;                       ///< pace the loop to the wall clock (else lockstep, as fast as possible)
  double log_rate_Hz = 100.0;                  ///< log.csv row rate, 1..1000 Hz (servo rate at most)
  std::function<void(double t_s, double duration_s)> progress;  ///< called about once per simulated second
};

/// Plant sensor read-out -> the controller's sensor frame (what the drivers do on the robot). Real-time safe.
void to_frame(const plant::SensorReadings& r, controller::SensorFrame& s);
/// Controller output -> plant actuator commands. Real-time safe.
void to_plant(const controller::ActuatorCommand& a, plant::ActuatorCommands& c);

/// Run the scenario. Throws std::runtime_error on configuration errors.
SilResult run_sil(const Scenario& scenario, const SilOptions& options);

/// What a HIL run adds to report.json: the buses and the daemon's thread timing.
struct ReportExtras {
  std::string transport;     ///< e.g. "virtual:hil-1-left_leg?...,..." ("none" in SIL)
  std::string timing_json;   ///< JSON members merged into "timing" (the daemon's timing.json)
  std::string error;         ///< why the run ended early ("" if it did not)
};

/// Write DIR/report.json, DIR/log.csv. Throws on IO errors naming the file.
void write_report(const std::string& dir, const Scenario& scenario, const SilResult& result,
                  const std::string& mode, const std::string& clock, const ReportExtras& extras = {});
void write_log_csv(const std::string& path, const std::vector<LogRow>& log);

}  // namespace strider::scenario
