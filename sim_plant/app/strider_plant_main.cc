// strider-plant: simulates the robot (PlantSim) and speaks its CAN protocol
// (DeviceEmulator) on the buses of config/can/can_map.yaml.
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "control/robot/load_robot_config.h"
#include "drivers/can/open_can_bus.h"
#include "drivers/can/virtual/virtual_can_bus.h"
#include "drivers/protocol/can_map.h"
#include "sim_plant/app/plant_scenario.h"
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
                      NAME-<bus>), socketcan (the interfaces of the CAN map) or
                      socketcan:IF0,IF1,IF2 (one interface per bus, e.g. vcan0,vcan1,vcan2)
  --clock MODE        lockstep (default): one 1 ms servo period per SYNC received on
                      the first bus, deterministic; realtime: physics paced by the
                      wall clock (CLOCK_MONOTONIC, absolute sleeps) from the first
                      SYNC on (before it the plant only answers NMT)
  --scenario FILE     scenario YAML: uses its `plant:` overrides (actuator
                      hydraulic|ideal and the plant variations of docs/plant.md:
                      base_mass_scale, friction, extra_sensor_latency_ms,
                      valve_bandwidth_scale, supply_pressure_scale,
                      imu_roll_bias_deg, imu_pitch_bias_deg; seed is checked,
                      the noise seed is --seed's) and its `disturbances:` ({t0, t1,
                      force_N: [x, y, z], point_B: [x, y, z]}, world frame, at the
                      base CoM unless point_B is given); both checked strictly,
                      other keys are the scenario runner's
  --truth FILE        ground-truth CSV at 500 Hz (columns in docs/plant.md)
  --command-wait S    lockstep: wall time to wait for a leg command that arrives after the
                      next SYNC (the kernel's vcan loopback can reorder frames, docs/vcan.md)
                      before stepping on the last one received (default 2.0; counted and
                      reported as late)
  --can-map FILE      CAN map (default: ../can/can_map.yaml next to the robot YAML)
  --duration S        stop after S simulated seconds (default: run until signalled)
  --seed N            sensor noise seed (default 1)
  --priority N        SCHED_FIFO priority of the plant (and of the virtual-bus hubs it
                      starts), 0 = normal scheduling; default 85 (the robot's nodes are
                      real-time devices; in lockstep it keeps the cycle short on a loaded
                      host). Not permitted: one warning, normal scheduling
  --silence NODE[@T]  fault test: NODE (e.g. l_knee) transmits nothing (from plant
                      time T s on; default: from power-on)
  --garbage NODE[@T][:KIND]  fault test: NODE sends garbage from T s on. KIND: random
                      (default: every frame random bytes), dlc (TPDO1 one length step
                      short), range (a TPDO1 field one raw step past its range), frozen
                      (TPDO1 repeats the counter of its last good frame)
  --stuck NODE[@T]    fault test: NODE's sensor values freeze (counter still advancing)
  --delay NODE[@T]    fault test: NODE's TPDO1 goes out one cycle late (after the next SYNC)
  --reboot NODE@T     fault test: NODE restarts at T (boot-up, then pre-operational until
                      the controller starts it again)
  --no-heartbeat NODE[@T]  fault test: NODE stops its producer heartbeat (its TPDOs and
                      EMCY still go out)
  --emcy NODE@T:CODE[:FAULT]  fault test: at T, NODE sends one EMCY frame with CiA 301
                      error code CODE (e.g. 0x7300 sensor), error register 0x01 and strider
                      fault code FAULT (docs/can-protocol.md; default 0)
  --kill-at T         fault test: at plant time T (after answering the SYNC before it) the
                      plant flushes its truth log and SIGKILLs itself: a power cut of the robot
                      (the buses and the hubs stay, nothing is sent on the way out)
  --pressure-offset NODE[@T]:PA  fault test: PA added to a valve node's chamber pressures
  --gyro-bias NODE[@T]:RADPS  fault test: RADPS added to the IMU's rate about its x axis
  --bus-off BUS@T:S   fault test: at plant time T every other node of CAN-map bus BUS (the
                      controller) goes bus-off for S seconds of wall time (virtual bus
                      only; in lockstep the plant's clock stops meanwhile: no SYNC reaches it)
  --help              this text
)";

struct Args {
  std::string robot, bus, clock = "lockstep", scenario, truth, can_map;
  double duration_s = 0.0;
  double kill_at_s = -1.0;                     ///< --kill-at; < 0: never
  double command_wait_s = 2.0;                 ///< --command-wait (lockstep): the daemon's default lockstep reply timeout
  std::uint64_t seed = 1;
  std::vector<std::string> silence, garbage;   ///< NODE or NODE@T_s (garbage: [:KIND])
  std::vector<std::string> stuck, delay, reboot, pressure_offset, gyro_bias, bus_off, no_heartbeat, emcy;
  int priority = -1;                           ///< SCHED_FIFO priority; -1: 85 on the real-time clock, else 0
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
    else if (k == "--command-wait") {
      a.command_wait_s = std::stod(v);
      if (!(a.command_wait_s >= 0.0 && a.command_wait_s <= 600.0))
        throw std::invalid_argument("--command-wait: expected 0..600 s, got " + v);
    }
    else if (k == "--kill-at") {
      a.kill_at_s = std::stod(v);
      if (!(a.kill_at_s > 0.0)) throw std::invalid_argument("--kill-at: expected a plant time > 0 s, got " + v);
    }
    else if (k == "--priority") {
      a.priority = std::stoi(v);
      if (a.priority < 0 || a.priority > 99) throw std::invalid_argument("--priority: expected 0..99, got " + v);
    }
    else if (k == "--silence") a.silence.push_back(v);
    else if (k == "--garbage") a.garbage.push_back(v);
    else if (k == "--stuck") a.stuck.push_back(v);
    else if (k == "--delay") a.delay.push_back(v);
    else if (k == "--reboot") a.reboot.push_back(v);
    else if (k == "--pressure-offset") a.pressure_offset.push_back(v);
    else if (k == "--gyro-bias") a.gyro_bias.push_back(v);
    else if (k == "--bus-off") a.bus_off.push_back(v);
    else if (k == "--no-heartbeat") a.no_heartbeat.push_back(v);
    else if (k == "--emcy") a.emcy.push_back(v);
    else throw std::invalid_argument("unknown option " + k + " (see --help)");
  }
  if (a.robot.empty() || a.bus.empty()) throw std::invalid_argument("--robot and --bus are required (see --help)");
  if (a.clock != "lockstep" && a.clock != "realtime") throw std::invalid_argument("--clock: expected lockstep or realtime");
  if (a.can_map.empty())
    a.can_map = (std::filesystem::path(a.robot).parent_path() / ".." / "can" / "can_map.yaml").lexically_normal().string();
  return a;
}

double monotonic_s() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// A node fault from a plant time on: "NODE[@T][:ARG]" parsed, `apply` sets it.
struct TimedFault {
  std::string node;
  double t_s = 0.0;
  std::string what;
  std::function<void(plant::NodeFault&)> apply;  ///< empty for a reboot or an EMCY
  bool reboot = false;
  int emcy_code = -1;                             ///< >= 0: send one EMCY with this error code
  std::uint8_t emcy_fault = 0;                    ///< its strider fault code
};

struct FaultSpec {
  std::string name, arg;
  double t_s = 0.0;
};

FaultSpec parse_fault_spec(const std::string& option, const std::string& spec, bool arg_required) {
  FaultSpec f;
  const auto colon = spec.find(':');
  const std::string head = spec.substr(0, colon);
  if (colon != std::string::npos) f.arg = spec.substr(colon + 1);
  if (arg_required && f.arg.empty()) throw std::invalid_argument(option + " " + spec + ": expected NAME[@T]:VALUE");
  const auto at = head.find('@');
  f.name = head.substr(0, at);
  if (at != std::string::npos) {
    char* end = nullptr;
    f.t_s = std::strtod(head.c_str() + at + 1, &end);
    if (!end || *end || !(f.t_s >= 0.0)) throw std::invalid_argument(option + " " + spec + ": expected NAME@T with T >= 0 s");
  }
  return f;
}

double parse_number(const std::string& option, const std::string& spec, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || !end || *end || !std::isfinite(x)) throw std::invalid_argument(option + " " + spec + ": expected a number after ':', got '" + v + "'");
  return x;
}

std::vector<TimedFault> node_faults(const Args& a, const protocol::CanMap& map) {
  std::vector<TimedFault> out;
  const auto add = [&](const char* option, const std::vector<std::string>& specs, bool arg, auto make) {
    for (const std::string& spec : specs) {
      const FaultSpec f = parse_fault_spec(option, spec, arg);
      if (map.find_node(f.name) < 0) throw std::invalid_argument(std::string(option) + " " + spec + ": no node '" + f.name + "' in the CAN map");
      TimedFault t{f.name, f.t_s, "", {}};
      make(option, spec, f, map.nodes[map.find_node(f.name)], t);
      out.push_back(std::move(t));
    }
  };
  // Faults without a value: one flag of NodeFault set from the onset.
  const auto flag = [&](const char* option, const std::vector<std::string>& specs, const char* what, bool plant::NodeFault::*on) {
    add(option, specs, false, [what, on](auto, auto&, const FaultSpec&, auto&, TimedFault& t) {
      t.what = what;
      t.apply = [on](plant::NodeFault& n) { n.*on = true; };
    });
  };
  flag("--silence", a.silence, "silenced", &plant::NodeFault::silent);
  flag("--stuck", a.stuck, "sensor values frozen", &plant::NodeFault::stuck);
  flag("--delay", a.delay, "TPDO1 one cycle late", &plant::NodeFault::delayed);
  flag("--no-heartbeat", a.no_heartbeat, "producer heartbeat stopped", &plant::NodeFault::heartbeat_silent);
  add("--emcy", a.emcy, true, [](const char* o, const std::string& spec, const FaultSpec& f, auto&, TimedFault& t) {
    const auto colon = f.arg.find(':');
    const std::string code = f.arg.substr(0, colon), fault = colon == std::string::npos ? "0" : f.arg.substr(colon + 1);
    char* end = nullptr;
    const unsigned long c = std::strtoul(code.c_str(), &end, 0);
    if (code.empty() || !end || *end || c > 0xFFFF)
      throw std::invalid_argument(std::string(o) + " " + spec + ": expected an error code 0..0xFFFF after ':', got '" + code + "'");
    const unsigned long fc = std::strtoul(fault.c_str(), &end, 0);
    if (fault.empty() || !end || *end || fc > 0xFF)
      throw std::invalid_argument(std::string(o) + " " + spec + ": expected a fault code 0..255 after the error code, got '" + fault + "'");
    t.emcy_code = static_cast<int>(c);
    t.emcy_fault = static_cast<std::uint8_t>(fc);
    char what[64];
    std::snprintf(what, sizeof what, "EMCY 0x%04lx (fault code %lu)", c, fc);
    t.what = what;
  });
  add("--reboot", a.reboot, false, [](auto, auto&, const FaultSpec&, auto&, TimedFault& t) {
    t.what = "rebooted";
    t.reboot = true;
  });
  add("--garbage", a.garbage, false, [](auto, auto&, const FaultSpec& f, auto&, TimedFault& t) {
    const plant::GarbageKind k = plant::parse_garbage_kind(f.arg.empty() ? "random" : f.arg);
    t.what = std::string("sends garbage (") + plant::to_string(k) + ")";
    t.apply = [k](plant::NodeFault& n) { n.garbage = k; };
  });
  // Faults with a value: one number of NodeFault, for one kind of node.
  const auto valued = [&](const char* option, const std::vector<std::string>& specs, protocol::NodeKind kind,
                          const char* kind_name, const char* what, double plant::NodeFault::*value) {
    add(option, specs, true, [=](const char* o, const std::string& spec, const FaultSpec& f, const protocol::NodeSpec& node,
                                 TimedFault& t) {
      if (node.kind != kind) throw std::invalid_argument(std::string(o) + " " + spec + ": not " + kind_name);
      const double v = parse_number(o, spec, f.arg);
      t.what = what + std::to_string(v);
      t.apply = [v, value](plant::NodeFault& n) { n.*value = v; };
    });
  };
  valued("--pressure-offset", a.pressure_offset, protocol::NodeKind::kValve, "a valve node",
         "chamber pressures offset by (Pa) ", &plant::NodeFault::pressure_offset_Pa);
  valued("--gyro-bias", a.gyro_bias, protocol::NodeKind::kImu, "the IMU", "gyro x biased by (rad/s) ",
         &plant::NodeFault::gyro_bias_x_radps);
  return out;
}

void apply_fault(plant::DeviceEmulator& emu, const TimedFault& t) {
  if (t.reboot) {
    emu.reboot(t.node);
    return;
  }
  if (t.emcy_code >= 0) {
    emu.send_emcy(t.node, static_cast<std::uint16_t>(t.emcy_code), 0x01, t.emcy_fault);  // register 0x01: generic error
    return;
  }
  plant::NodeFault f = emu.fault(t.node);
  t.apply(f);
  emu.set_fault(t.node, f);
}

// A controller bus-off episode on one bus (virtual bus: the hub's bus-off of every other node).
struct BusOff {
  int bus = 0;
  double t_s = 0.0, duration_s = 0.0;
  bool on = false;
  double wall_end_s = -1.0;
};

std::vector<BusOff> bus_off_faults(const Args& a, const protocol::CanMap& map) {
  std::vector<BusOff> out;
  for (const std::string& spec : a.bus_off) {
    const FaultSpec f = parse_fault_spec("--bus-off", spec, true);
    BusOff b;
    b.bus = -1;
    for (int i = 0; i < static_cast<int>(map.buses.size()); ++i)
      if (map.buses[i].name == f.name) b.bus = i;
    if (b.bus < 0) throw std::invalid_argument("--bus-off " + spec + ": no bus '" + f.name + "' in the CAN map");
    b.t_s = f.t_s;
    b.duration_s = parse_number("--bus-off", spec, f.arg);
    if (!(b.duration_s > 0.0)) throw std::invalid_argument("--bus-off " + spec + ": expected a duration > 0 s");
    if (a.bus.rfind("virtual:", 0) != 0) throw std::invalid_argument("--bus-off needs a virtual bus (--bus virtual:NAME)");
    out.push_back(b);
  }
  return out;
}

void set_bus_off(can::CanBus& bus, BusOff& b, bool on) {
  auto* v = dynamic_cast<can::VirtualCanBus*>(&bus);
  if (!v || v->set_bus_off(on, can::kEveryOtherNode) != can::CanStatus::kOk)
    std::fprintf(stderr, "strider-plant: warning: bus-off %s not applied by the virtual bus hub\n", on ? "on" : "off");
  b.on = on;
  b.wall_end_s = on ? monotonic_s() + b.duration_s : 0.0;
}

int run(const Args& a) {
  const robot::RobotConfig robot_cfg = robot::load_robot_config(a.robot);
  const protocol::CanMap map = protocol::load_can_map(a.can_map);
  plant::PlantOptions opt;
  plant::PlantScenario scenario;
  if (!a.scenario.empty()) {
    scenario = plant::load_plant_scenario(a.scenario);
    opt.actuator = scenario.actuator;
    opt.variation = scenario.variation;
  }
  opt.seed = a.seed;  // the noise seed is --seed's (the scenario runner passes plant.seed there)

  plant::PlantSim sim;
  sim.configure(robot_cfg, opt);
  for (const plant::ScenarioDisturbance& d : scenario.disturbances) {
    const plant::Disturbance push{d.t0_s, d.t1_s, d.force_W_N, d.point_B_m.value_or(sim.base_com_B())};
    if (!sim.add_disturbance(push)) throw std::runtime_error("too many disturbances");
  }

  // The plant stands in for the robot's nodes, which answer a SYNC within microseconds; under
  // normal scheduling a loaded host delays that by milliseconds. Set before the buses are
  // opened, so virtual-bus hubs forked here inherit it.
  const int priority = a.priority >= 0 ? a.priority : 85;
  if (priority > 0) {
    sched_param sp{};
    sp.sched_priority = priority;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      std::fprintf(stderr, "strider-plant: warning: SCHED_FIFO %d not permitted (%s): normal scheduling, replies may be late\n",
                   priority, std::strerror(errno));
    // No page faults in the reply path either (the truth log's buffer, MuJoCo's arena); not in
    // a sanitizer build, whose shadow memory mlockall would try to fault in.
#ifdef STRIDER_SANITIZED
    std::fprintf(stderr, "strider-plant: warning: mlockall skipped in a sanitizer build\n");
#else
    if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
      std::fprintf(stderr, "strider-plant: warning: mlockall not permitted (%s)\n", std::strerror(errno));
#endif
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
  emu.set_cycle_hold(a.clock == "lockstep");
  // Fault injection, at power-on or from a plant time on (NODE@T).
  std::vector<TimedFault> timed = node_faults(a, map);
  for (auto it = timed.begin(); it != timed.end();)
    if (it->t_s <= 0.0) {
      apply_fault(emu, *it);
      it = timed.erase(it);
    } else {
      ++it;
    }
  std::vector<BusOff> bus_offs = bus_off_faults(a, map);
  std::optional<plant::TruthLog> truth;
  if (!a.truth.empty()) truth.emplace(a.truth, 2);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  emu.set_sensors(sim.sensors(), sim.truth().spool);
  emu.start(sim.time_s());
  std::fprintf(stderr, "strider-plant: ready (%s clock, %s actuators)\n", a.clock.c_str(),
               opt.actuator == plant::ActuatorKind::kHydraulic ? "hydraulic" : "ideal");

  double wall_first_step = -1.0;  // the controller's first SYNC: the run's time base starts
  const auto step_once = [&]() {
    if (wall_first_step < 0.0) wall_first_step = monotonic_s();
    if (sim.step(emu.commands()) != plant::PlantStatus::kOk) {
      std::fprintf(stderr, "strider-plant: numerical fault at t = %.3f s\n", sim.time_s());
      return false;
    }
    emu.set_sensors(sim.sensors(), sim.truth().spool);
    if (a.kill_at_s > 0.0 && sim.time_s() + 1e-9 >= a.kill_at_s) {
      // Power cut: the nodes stop mid-cycle. The truth log is the test's record, not the
      // robot's state, so it is flushed first; nothing else is sent or closed.
      if (truth) truth->flush();
      std::fprintf(stderr, "strider-plant: t = %.3f s: killed (SIGKILL)\n", sim.time_s());
      std::fflush(stderr);
      std::raise(SIGKILL);
    }
    for (auto it = timed.begin(); it != timed.end();) {
      if (sim.time_s() + 1e-9 < it->t_s) {
        ++it;
        continue;
      }
      apply_fault(emu, *it);
      std::fprintf(stderr, "strider-plant: t = %.3f s: %s: %s\n", sim.time_s(), it->node.c_str(), it->what.c_str());
      it = timed.erase(it);
    }
    for (BusOff& b : bus_offs)
      if (!b.on && b.wall_end_s < 0.0 && sim.time_s() + 1e-9 >= b.t_s) {
        set_bus_off(*owned[b.bus], b, true);
        std::fprintf(stderr, "strider-plant: t = %.3f s: bus %s: controller bus-off for %.3f s (wall)\n", sim.time_s(),
                     map.buses[b.bus].name.c_str(), b.duration_s);
      }
    emu.service(sim.time_s());
    if (truth) truth->write(sim.truth());
    return true;
  };
  const bool lockstep = a.clock == "lockstep";
  long late_commands = 0, missed_commands = 0;  // lockstep: leg commands after the next SYNC / never
  bool clock_started = false;
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  const double wall0 = monotonic_s();
  while (!g_stop && (a.duration_s <= 0.0 || sim.time_s() < a.duration_s - 1e-9)) {
    for (BusOff& b : bus_offs)
      if (b.on && monotonic_s() >= b.wall_end_s) {
        set_bus_off(*owned[b.bus], b, false);
        std::fprintf(stderr, "strider-plant: t = %.3f s: bus %s: controller back on the bus\n", sim.time_s(),
                     map.buses[b.bus].name.c_str());
      }
    if (lockstep) {
      // One servo period per SYNC, once every bus has seen it: each node answers SYNC k from
      // the sample at t_k, then physics steps to t_k+1 (other traffic is handled as it comes).
      emu.wait_any(sim.time_s(), 100'000'000);
      if (!emu.cycle_ready()) emu.service(sim.time_s());
      while (emu.cycle_ready() && (a.duration_s <= 0.0 || sim.time_s() < a.duration_s - 1e-9)) {
        // The nodes apply the command answering the previous SYNC; one delivered after this
        // SYNC is waited for, unless the controller has moved on (it stopped waiting for the
        // plant: the command is not coming) or it never comes (the controller killed).
        if (!emu.commands_current() && !emu.controller_ahead()) {
          ++late_commands;
          const bool came = emu.await_commands(sim.time_s(), std::llround(a.command_wait_s * 1e9));
          if (!came) ++missed_commands;
          if (late_commands <= 5)
            std::fprintf(stderr, "strider-plant: t = %.3f s: the leg command answering SYNC %u came after the next SYNC%s\n",
                         sim.time_s(), emu.answered_counter(),
                         came ? "; waited for it" : "; not within --command-wait: stepping on the last one received");
        }
        if (!step_once()) return 2;
        emu.consume_cycle();
        emu.poll(sim.time_s());
      }
    } else if (!clock_started) {
      // Real time starts with the controller's first SYNC (the plant's t = 0 is the
      // daemon's first servo tick, as in lockstep); until then NMT and heartbeats only.
      if (emu.wait(sim.time_s(), 0, 10'000'000) > 0) {
        clock_started = true;
        clock_gettime(CLOCK_MONOTONIC, &next);
        if (!step_once()) return 2;
      }
    } else {
      // Answer frames as they arrive (SYNC with the latest sample) until the period's end,
      // then step the physics.
      next.tv_nsec += 1'000'000;
      if (next.tv_nsec >= 1'000'000'000) next.tv_nsec -= 1'000'000'000, ++next.tv_sec;
      const std::int64_t end_ns = static_cast<std::int64_t>(next.tv_sec) * 1'000'000'000 + next.tv_nsec;
      for (;;) {
        timespec now;
        clock_gettime(CLOCK_MONOTONIC, &now);
        const std::int64_t left = end_ns - (static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec);
        if (left <= 0) break;
        emu.wait_any(sim.time_s(), left);
      }
      if (!step_once()) return 2;
    }
  }
  if (truth) truth->flush();
  const double wall_end = monotonic_s();
  std::fprintf(stderr, "strider-plant: stopped at t = %.3f s (%.1f s wall, %.2f s since the first step)\n", sim.time_s(),
               wall_end - wall0, wall_first_step < 0.0 ? 0.0 : wall_end - wall_first_step);
  if (lockstep)
    std::fprintf(stderr, "strider-plant: leg commands after the next SYNC: %ld (waited for), %ld not within --command-wait\n",
                 late_commands - missed_commands, missed_commands);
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
