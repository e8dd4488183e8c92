// Plant simulation cost: one 1 ms servo period (MuJoCo substeps + actuator models +
// sensors) with the robot standing under a joint PD through the hydraulic servo law,
// and the lockstep speed in simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <vector>

#include "control/hydraulics/servo_law.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/plant/plant_sim.h"

namespace {

using namespace strider;

const robot::RobotConfig& config() {
  static const auto cfg = robot::load_robot_config(STRIDER_SOURCE_DIR "/config/robot/strider.yaml");
  return cfg;
}

// Standing joint PD through the servo law (as the tests' helper): keeps contacts realistic.
struct Stander {
  explicit Stander(const plant::PlantSim& s) : sim(s) {
    for (std::size_t i = 0; i < config().actuators.size(); ++i) servo.emplace_back(config().actuators[i], config().servo_law[i]);
  }
  plant::ActuatorCommands command() {
    const auto& r = sim.sensors();
    plant::ActuatorCommands c;
    for (int i = 0; i < plant::kNumHydraulic; ++i) {
      c.tau_des_Nm[i] = 1500.0 * (sim.standing_q()[i] - r.q_rad[i]) - 40.0 * r.qd_rad_s[i];
      c.spool[i] = servo[i].update({c.tau_des_Nm[i], r.q_rad[i], r.qd_rad_s[i], r.p_A_Pa[i], r.p_B_Pa[i]}, 1e-3).spool;
    }
    for (int i = 0; i < plant::kNumAnkles; ++i)
      c.ankle_tau_Nm[i] = 300.0 * (sim.standing_ankle_q()[i] - r.ankle_q_rad[i]) - 30.0 * r.ankle_qd_rad_s[i];
    return c;
  }
  const plant::PlantSim& sim;
  std::vector<hydraulics::HydraulicServoLaw> servo;
};

plant::PlantOptions options(int64_t kind) {
  plant::PlantOptions o;
  o.actuator = kind == 0 ? plant::ActuatorKind::kHydraulic : plant::ActuatorKind::kIdeal;
  return o;
}

// Arg 0: hydraulic actuators (the default plant), 1: ideal torque sources.
void BM_PlantStep(benchmark::State& state) {
  plant::PlantSim sim;
  sim.configure(config(), options(state.range(0)));
  Stander pd(sim);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.step(pd.command()));
    if (sim.time_s() > 5.0) {  // bounded run; reset outside the timing
      state.PauseTiming();
      sim.reset();
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_PlantStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One simulated second per iteration (1000 servo periods, hydraulic); the counter is the
// lockstep speed when nothing else (controller, bus) is in the loop.
void BM_PlantLockstepSpeed(benchmark::State& state) {
  plant::PlantSim sim;
  sim.configure(config(), options(0));
  Stander pd(sim);
  for (auto _ : state) {
    for (int k = 0; k < 1000; ++k) benchmark::DoNotOptimize(sim.step(pd.command()));
    state.PauseTiming();
    sim.reset();
    state.ResumeTiming();
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantLockstepSpeed)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
