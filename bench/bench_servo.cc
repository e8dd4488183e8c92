// The 1 kHz servo layer (ServoStage::update: eight hydraulic torque servo laws with the
// one-period state prediction, the foot motors) with the supply pressure estimate off
// (settings.supply_pressure.gain 0) and on (the defaults: two more chamber predictions and the
// spool model per joint). The sensor frames are recorded once from the plant's hydraulic
// actuators driven by the servo itself (moving joints, varying torque commands), so the timed
// loop runs on realistic pressures and takes the estimator's real branches.
#include "control/controller/controller_settings.h"
#include "control/controller/servo_stage.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/hydraulics/hydraulic_actuator.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace strider;
using controller::kNumJoints;

struct Recording {
  std::vector<controller::SensorFrame> frames;
  std::vector<controller::TorqueCommand> torques;
};

const robot::RobotConfig& robot_config() {
  static const robot::RobotConfig cfg =
      robot::load_robot_config(std::string(STRIDER_SOURCE_DIR) + "/config/robot/strider.yaml");
  return cfg;
}

// 2 s of frames (1 kHz) of the eight actuators behind the bus's one-period command hold.
const Recording& recording() {
  static const Recording rec = [] {
    Recording r;
    const robot::RobotConfig& robot = robot_config();
    controller::ServoStage servo(robot, controller::ControllerSettings{}, 1);
    std::vector<plant::HydraulicActuator> plants;
    for (int j = 0; j < kNumJoints; ++j) {
      plants.emplace_back(robot.actuators[j]);
      plants.back().reset_to_force(0.0);
    }
    const auto q_at = [](int j, double t) { return (j % 4 == 3 ? 1.0 : 0.1) + 0.2 * std::sin((4.0 + 0.5 * j) * t + j); };
    const double dt = 1e-3;
    controller::EstimatedState est;
    controller::JointVector held = controller::JointVector::Zero();
    for (int i = 0; i < 2000; ++i) {
      const double t = i * dt;
      controller::SensorFrame s;
      controller::TorqueCommand tau;
      tau.valid = true;
      s.t_s = t;
      for (int j = 0; j < kNumJoints; ++j) {
        s.q_rad[j] = q_at(j, t);
        s.qd_rad_s[j] = (q_at(j, t) - q_at(j, t - dt)) / dt;
        s.p_A_Pa[j] = plants[j].state().p_A_Pa;
        s.p_B_Pa[j] = plants[j].state().p_B_Pa;
        tau.tau_Nm[j] = (j % 4 == 3 ? 100.0 : 20.0) * (1.0 + 0.6 * std::sin((9.0 + j) * t));
      }
      const controller::JointVector spool = servo.update(tau, s, est, dt).spool;
      for (int j = 0; j < kNumJoints; ++j) plants[j].step(held[j], q_at(j, t), (q_at(j, t + dt) - q_at(j, t)) / dt, dt);
      held = spool;
      r.frames.push_back(s);
      r.torques.push_back(tau);
    }
    return r;
  }();
  return rec;
}

// One ServoStage::update per iteration over the recorded frames; arg 0: estimate off, 1: on.
void BM_ServoStageUpdate(benchmark::State& state) {
  const Recording& rec = recording();
  controller::ControllerSettings settings;
  if (state.range(0) == 0) settings.supply_pressure.gain = 0.0;
  controller::ServoStage servo(robot_config(), settings, 1);
  controller::EstimatedState est;
  const double dt = 1e-3;
  const std::size_t n = rec.frames.size();
  std::size_t i = 0;
  double t_offset = 0.0;  // keeps the frames consecutive across the wrap (the estimator skips gaps)
  for (auto _ : state) {
    controller::SensorFrame s = rec.frames[i];
    s.t_s += t_offset;
    benchmark::DoNotOptimize(servo.update(rec.torques[i], s, est, dt));
    if (++i == n) i = 0, t_offset += static_cast<double>(n) * dt;
  }
  state.counters["supply_MPa"] = 1e-6 * servo.supply_pressure_Pa();
}
BENCHMARK(BM_ServoStageUpdate)->Arg(0)->Arg(1)->ArgName("supply_estimate");

}  // namespace
