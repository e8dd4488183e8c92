#pragma once
// Lockstep HIL with the processes in the test's hands (the restart fault tests): strider-plant
// and striderd started, killed and started again one by one on the same buses and DDS domain,
// each run's files under OUT/TAG/ (truth.csv, plant.log, striderd.log, daemon/). A background
// thread plays the operator (SCHED_FIFO 10 where permitted): every 10 ms of wall time one
// command on receipt (t_apply < 0, so it works across daemon restarts, whose clocks start at
// 0 again; fresh for 2 s), and it keeps the latest strider/state sample. Test code.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tools/scenario/child_process.h"
#include "tools/scenario/hil_run.h"

namespace strider::scenario::test_hil {

class HilProcesses {
 public:
  /// Uses o.robot_yaml, o.daemon_config, o.controller_yaml, o.bin_dir, o.out_dir; a fresh
  /// virtual bus and a DDS domain from the pid. Starts the operator thread (sending nothing
  /// until operator() is called).
  explicit HilProcesses(const HilOptions& o);
  ~HilProcesses();  ///< stops the operator, SIGTERMs what still runs
  HilProcesses(const HilProcesses&) = delete;
  HilProcesses& operator=(const HilProcesses&) = delete;

  /// Starts strider-plant (lockstep, `extra` appended) and waits (60 s wall) for its "ready";
  /// throws with its log's tail if it exits or is not ready.
  ChildProcess& start_plant(const std::string& tag, const std::vector<std::string>& extra);
  /// Starts striderd (lockstep, this run's bus and domain, `extra` appended).
  ChildProcess& start_daemon(const std::string& tag, const std::vector<std::string>& extra);
  ChildProcess& plant() { return *plant_; }
  ChildProcess& daemon() { return *daemon_; }

  /// Writes the scenario's command profile as one timed stream (walk, t_apply every 2 ms of
  /// daemon time from 0 to until_s, as run_hil plays it) for a daemon started with
  /// --timed-commands; it follows the stream deterministically in lockstep and waits for it at
  /// its end (command_wait_s), then free-runs. Waits (60 s) for the daemon's reader first.
  bool play_timed(const Scenario& sc, double until_s);
  /// From now on the operator sends `mode` with vx = vx_of_t(latest daemon time) m/s.
  void operator_sends(dds::CommandMode mode, std::function<double(double t_s)> vx_of_t);
  /// The latest strider/state sample; false if none has arrived yet.
  bool latest_state(dds::RobotStateMsg& out) const;
  /// Polls every 10 ms (wall) until pred() holds (true), or timeout_s passes or the daemon
  /// exits (false).
  bool wait_until(const std::function<bool()>& pred, double timeout_s);
  /// Waits for the latest state's daemon time to pass t_s (false: timeout or the daemon exited).
  bool wait_for_daemon_time(double t_s, double timeout_s);

  std::string dir(const std::string& tag) const { return out_ + "/" + tag; }
  const std::string& bus() const { return bus_; }
  /// Commands the operator thread has written.
  long commands_sent() const { return sent_.load(); }

 private:
  void operator_loop();

  HilOptions o_;
  std::string out_, bus_, sender_;
  int domain_ = 0;
  std::unique_ptr<dds::DdsDomain> dds_;
  std::unique_ptr<dds::CommandWriter> writer_;
  std::unique_ptr<dds::StateReader> reader_;
  std::unique_ptr<ChildProcess> plant_, daemon_;
  mutable std::mutex mu_;                         // guards the fields below
  dds::RobotStateMsg state_{};
  bool have_state_ = false;
  bool sending_ = false;
  dds::CommandMode mode_ = dds::CommandMode::kStand;
  std::function<double(double)> vx_of_t_;
  std::atomic<long> sent_{0};
  std::atomic<std::uint32_t> seq_{0};             // the operator's sequence numbers (both kinds of send)
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace strider::scenario::test_hil
