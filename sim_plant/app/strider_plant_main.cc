// strider-plant: simulates the robot (PlantSim) and speaks its CAN protocol
// (DeviceEmulator) on the buses of config/can/can_map.yaml.
#include <yaml-cpp/yaml.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "control/robot/load_robot_config.h"
#include "drivers/can/open_can_bus.h"
#include "drivers/protocol/can_map.h"
#include "sim_plant/can/device_emulator.h"
#include "sim_plant/plant/plant_sim.h"
#include "sim_plant/plant/truth_log.h"

namespace {

using namespace strider;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

constexpr const char* kHelp = R"(usage: strider-plant --robot FILE --bus URI [options]

Simulates the strider robot (MuJoCo physics, hydraulic actuators, sensors) and
answers on the CAN bus as the robot's valve nodes, foot motors and IMU would.

  --robot FILE        robot YAML (config/robot/strider.yaml); names the URDF
  --bus URI           base bus URI: virtual:NAME (one virtual bus per CAN-map bus,
                      NAME-<bus>) or socketcan (the interfaces of the CAN map)
  --clock MODE        lockstep (default): one 1 ms servo period per SYNC received on
                      the first bus, deterministic; realtime: physics paced by the
                      wall clock (CLOCK_MONOTONIC, absolute sleeps)
  --scenario FILE     scenario YAML: uses its `plant:` overrides (actuator
                      hydraulic|ideal, base_mass_scale, friction) and its
                      `disturbances:` ({t0, t1, force_N: [x, y, z]}, world frame, at
                      the base CoM); other keys are the scenario runner's
  --truth FILE        ground-truth CSV at 500 Hz (columns in docs/plant.md)
  --can-map FILE      CAN map (default: ../can/can_map.yaml next to the robot YAML)
  --duration S        stop after S simulated seconds (default: run until signalled)
  --seed N            sensor noise seed (default 1)
  --silence NODE      fault test: NODE (e.g. l_knee) never transmits
  --garbage NODE      fault test: NODE sends random payloads
  --help              this text
)";

struct Args {
  std::string robot, bus, clock = "lockstep", scenario, truth, can_map;
  double duration_s = 0.0;
  std::uint64_t seed = 1;
  std::vector<std::string> silence, garbage;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h") {
      std::fputs(kHelp, stdout);
      std::exit(0);
    }
    if (i + 1 >= argc) throw std::invalid_argument(k + ": missing value (see --help)");
    const std::string v = argv[++i];
    if (k == "--robot") a.robot = v;
    else if (k == "--bus") a.bus = v;
    else if (k == "--clock") a.clock = v;
    else if (k == "--scenario") a.scenario = v;
    else if (k == "--truth") a.truth = v;
    else if (k == "--can-map") a.can_map = v;
    else if (k == "--duration") a.duration_s = std::stod(v);
    else if (k == "--seed") a.seed = std::stoull(v);
    else if (k == "--silence") a.silence.push_back(v);
    else if (k == "--garbage") a.garbage.push_back(v);
    else throw std::invalid_argument("unknown option " + k + " (see --help)");
  }
  if (a.robot.empty() || a.bus.empty()) throw std::invalid_argument("--robot and --bus are required (see --help)");
  if (a.clock != "lockstep" && a.clock != "realtime") throw std::invalid_argument("--clock: expected lockstep or realtime");
  if (a.can_map.empty())
    a.can_map = (std::filesystem::path(a.robot).parent_path() / ".." / "can" / "can_map.yaml").lexically_normal().string();
  return a;
}

// Scenario: plant overrides and disturbances only.
void apply_scenario(const std::string& path, plant::PlantOptions& opt, std::vector<plant::Disturbance>& dist) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read scenario: " + e.what());
  }
  auto num = [&](const YAML::Node& n, const std::string& key) {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(path + ": " + key + ": expected a number");
    }
  };
  if (const auto p = root["plant"]) {
    if (const auto a = p["actuator"]) {
      const auto s = a.as<std::string>();
      if (s == "hydraulic") opt.actuator = plant::ActuatorKind::kHydraulic;
      else if (s == "ideal") opt.actuator = plant::ActuatorKind::kIdeal;
      else throw std::runtime_error(path + ": plant.actuator: expected hydraulic or ideal");
    }
    if (p["base_mass_scale"]) opt.base_mass_scale = num(p["base_mass_scale"], "plant.base_mass_scale");
    if (p["friction"]) opt.friction = num(p["friction"], "plant.friction");
  }
  if (const auto d = root["disturbances"]) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      const std::string key = "disturbances[" + std::to_string(i) + "]";
      plant::Disturbance x;
      x.t0_s = num(d[i]["t0"], key + ".t0");
      x.t1_s = num(d[i]["t1"], key + ".t1");
      const auto f = d[i]["force_N"];
      if (!f || !f.IsSequence() || f.size() != 3) throw std::runtime_error(path + ": " + key + ".force_N: expected [x, y, z]");
      for (int k = 0; k < 3; ++k) x.force_W_N[k] = num(f[k], key + ".force_N");
      dist.push_back(x);
    }
  }
}

double monotonic_s() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int run(const Args& a) {
  const robot::RobotConfig robot_cfg = robot::load_robot_config(a.robot);
  const protocol::CanMap map = protocol::load_can_map(a.can_map);
  plant::PlantOptions opt;
  opt.seed = a.seed;
  std::vector<plant::Disturbance> dist;
  if (!a.scenario.empty()) apply_scenario(a.scenario, opt, dist);

  plant::PlantSim sim;
  sim.configure(robot_cfg, opt);
  for (auto& d : dist) {
    d.point_B_m = sim.base_com_B();
    if (!sim.add_disturbance(d)) throw std::runtime_error("too many disturbances");
  }

  std::vector<std::unique_ptr<can::CanBus>> owned;
  std::vector<can::CanBus*> buses;
  for (int b = 0; b < static_cast<int>(map.buses.size()); ++b) {
    const std::string uri = protocol::bus_uri(a.bus, map, b);
    owned.push_back(can::open_can_bus(uri));
    buses.push_back(owned.back().get());
    std::fprintf(stderr, "strider-plant: bus %s on %s\n", map.buses[b].name.c_str(), uri.c_str());
  }
  plant::DeviceEmulator emu(map, buses);
  for (const auto& n : a.silence) emu.set_silent(n, true);
  for (const auto& n : a.garbage) emu.set_garbage(n, true);
  std::optional<plant::TruthLog> truth;
  if (!a.truth.empty()) truth.emplace(a.truth, 2);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  emu.set_sensors(sim.sensors(), sim.truth().spool);
  emu.start(sim.time_s());
  std::fprintf(stderr, "strider-plant: ready (%s clock, %s actuators)\n", a.clock.c_str(),
               opt.actuator == plant::ActuatorKind::kHydraulic ? "hydraulic" : "ideal");

  const auto step_once = [&]() {
    if (sim.step(emu.commands()) != plant::PlantStatus::kOk) {
      std::fprintf(stderr, "strider-plant: numerical fault at t = %.3f s\n", sim.time_s());
      return false;
    }
    emu.set_sensors(sim.sensors(), sim.truth().spool);
    emu.service(sim.time_s());
    if (truth) truth->write(sim.truth());
    return true;
  };
  const bool lockstep = a.clock == "lockstep";
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  const double wall0 = monotonic_s();
  while (!g_stop && (a.duration_s <= 0.0 || sim.time_s() < a.duration_s - 1e-9)) {
    if (lockstep) {
      // One servo period per SYNC on the first bus; other traffic is handled as it comes.
      const int syncs = emu.wait(sim.time_s(), 0, 100'000'000);
      if (syncs == 0) emu.service(sim.time_s());
      for (int k = 0; k < syncs; ++k)
        if (!step_once()) return 2;
    } else {
      next.tv_nsec += 1'000'000;
      if (next.tv_nsec >= 1'000'000'000) next.tv_nsec -= 1'000'000'000, ++next.tv_sec;
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      emu.poll(sim.time_s());
      if (!step_once()) return 2;
    }
  }
  if (truth) truth->flush();
  std::fprintf(stderr, "strider-plant: stopped at t = %.3f s (%.1f s wall)\n", sim.time_s(), monotonic_s() - wall0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strider-plant: %s\n", e.what());
    return 1;
  }
}
