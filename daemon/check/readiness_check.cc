#include "daemon/check/readiness_check.h"

#include <sys/utsname.h>

#include <algorithm>

#include "control/controller/cascade_controller.h"
#include "control/controller/load_controller_settings.h"
#include "control/robot/load_robot_config.h"
#include "daemon/check/can_interface_probe.h"
#include "daemon/check/host_probes.h"
#include "daemon/check/wakeup_latency.h"
#include "drivers/protocol/can_map.h"

namespace strider::daemon::check {

CheckReport run_readiness_check(const DaemonConfig& config, const ReadinessOptions& options) {
  CheckReport r;
  r.config = config.source;
  utsname u{};
  uname(&u);
  const std::string host = "";  // this host's /proc and /sys

  // The files the configuration names load as the daemon would load them (a bad or missing
  // file throws naming it: the check stops there, exit status 2 in striderd).
  const robot::RobotConfig robot = robot::load_robot_config(config.robot_yaml);
  const model::Model model = controller::load_controller_model(robot);
  if (!config.controller_yaml.empty()) controller::load_controller_settings(config.controller_yaml);
  const protocol::CanMap map = protocol::load_can_map(config.can_map_yaml);
  r.items.push_back({"config", Status::kPass, true,
                     "robot " + config.robot_yaml + " (URDF " + robot.urdf_path + ", " + std::to_string(model.nv) +
                         " dofs), controller " + (config.controller_yaml.empty() ? "compiled defaults" : config.controller_yaml) +
                         ", CAN map " + config.can_map_yaml + " load",
                     "\"robot\": " + json_string(config.robot_yaml) + ", \"urdf\": " + json_string(robot.urdf_path) +
                         ", \"controller\": " + json_string(config.controller_yaml) + ", \"can_map\": " +
                         json_string(config.can_map_yaml)});

  r.items.push_back(probe_kernel(host, u.version));
  const int rt_priority = std::max({config.servo.priority, config.thoc.priority, config.mpc.priority});
  const FifoTrial fifo = try_sched_fifo(rt_priority);
  r.items.push_back(probe_sched_fifo(host, fifo));
  r.items.push_back(probe_rt_group_sched(host, u.release, fifo));
  r.items.push_back(probe_mlockall(config.lock_memory));
  r.items.push_back(probe_cpu_isolation(host, {config.servo.cpu, config.thoc.cpu, config.mpc.cpu}, allowed_cpus()));

  // CAN: the interfaces the daemon would open, from the CAN map and the (overridden) base URI.
  const std::string base = options.bus_uri.empty() ? config.bus_uri : options.bus_uri;
  for (int b = 0; b < static_cast<int>(map.buses.size()); ++b) {
    const std::string uri = protocol::bus_uri(base, map, b);
    CanLinkInfo link;
    if (uri.rfind("socketcan:", 0) == 0) {
      std::string iface = uri.substr(10);
      link = read_can_link(iface.substr(0, iface.find('?')));
    }
    r.items.push_back(judge_can_bus(map.buses[b].name, uri, map.buses[b].bitrate, map.buses[b].dbitrate, link));
  }

  if (options.latency_duration_s > 0.0) {
    WakeupLatencySettings ws;
    ws.period_s = config.servo_period_s;
    ws.priority = config.servo.priority;
    ws.cpu = config.servo.cpu;
    ws.duration_s = options.latency_duration_s;
    ws.limit_us = 1e6 * (config.servo_period_s - config.feedback_timeout_s);
    ws.prefault_stack_bytes = config.stack_prefault_bytes;
    r.items.push_back(judge_wakeup_latency(ws, measure_wakeup_latency(ws)));
  }
  return r;
}

}  // namespace strider::daemon::check
