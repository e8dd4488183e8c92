#pragma once
// TelemetryRig: strider-plant and striderd as child processes on a fresh virtual bus (lockstep
// unless told otherwise), on a DDS domain of this test process (loopback.xml), with this
// process subscribed to every telemetry topic and keeping everything it received; runs
// strider-monitor subcommands as further children. For the strider/state, /controller,
// /timing, /faults and strider-monitor tests (label dds).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tools/monitor/telemetry_subscription.h"
#include "tools/scenario/child_process.h"

namespace strider::monitor::test {

struct RigOptions {
  std::string clock = "lockstep";  ///< striderd's and strider-plant's clock
  std::string name = "rig";        ///< bus / directory name part
};

class TelemetryRig {
 public:
  explicit TelemetryRig(const RigOptions& o);
  ~TelemetryRig();  ///< stops striderd (SIGTERM), the plant and every monitor child

  int domain() const { return domain_; }
  /// sender_id striderd accepts (--accept-sender): pass it to every `cmd`.
  const std::string& sender() const { return sender_; }
  const std::string& dir() const { return dir_; }

  /// strider-monitor with `args` plus --dds-domain / --dds-config, output into DIR/NAME.log.
  scenario::ChildProcess monitor(const std::string& name, std::vector<std::string> args) const;
  /// Same, waited for (timeout_s wall); returns its exit status, its output in `out`.
  int run_monitor(const std::string& name, const std::vector<std::string>& args, double timeout_s,
                  std::string* out = nullptr) const;

  /// Polls the subscription every 2 ms into the logs below until done() or timeout_s of wall
  /// time; false on timeout or if striderd / the plant exited (the reason in `error()`).
  bool pump_until(double timeout_s, const std::function<bool()>& done);
  /// Pumps until `s` more seconds of daemon time have passed (by strider/state).
  bool pump_daemon_time(double s, double timeout_s = 60.0);
  std::string error() const { return error_; }

  // Everything received so far, in arrival order.
  std::vector<dds::RobotStateMsg> state;
  std::vector<dds::ControllerStateMsg> controller;
  std::vector<dds::DaemonTimingMsg> timing;
  std::vector<dds::FaultEventMsg> faults;

  /// Mean estimated forward velocity (heading frame) over the state samples of the last
  /// window_s of daemon time.
  double mean_vx_heading(double window_s) const;
  /// Daemon time of the newest state sample (-1 before the first).
  double now_daemon_s() const { return state.empty() ? -1.0 : state.back().t_s; }

 private:
  int domain_;
  std::string sender_, dir_;
  std::unique_ptr<scenario::ChildProcess> plant_, daemon_;
  std::unique_ptr<TelemetrySubscription> sub_;
  TelemetrySamples samples_;
  std::string error_;
};

/// Forward velocity of a state sample in the heading frame (yaw-only rotation of W), m/s.
double vx_heading(const dds::RobotStateMsg& s);

}  // namespace strider::monitor::test
