#include "tests/tools/scenario/hil_processes.h"

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "daemon/config/daemon_config.h"
#include "tests/tools/scenario/hil_test_util.h"

namespace strider::scenario::test_hil {
HilProcesses::HilProcesses(const HilOptions& o) : o_(o), out_(o.out_dir) {
  static int run_counter = 0;
  const int run = ++run_counter;
  bus_ = "virtual:hilp-" + std::to_string(::getpid()) + "-" + std::to_string(run) + "?bitrate=0";
  domain_ = 1 + static_cast<int>(::getpid() % 200);
  sender_ = "hil-operator-" + std::to_string(::getpid()) + "-" + std::to_string(run);
  const daemon::DaemonConfig cfg = daemon::load_daemon_config(o.daemon_config);
  dds_ = std::make_unique<dds::DdsDomain>(dds::DdsSettings{domain_, cfg.dds_config_xml});
  writer_ = std::make_unique<dds::CommandWriter>(*dds_);
  reader_ = std::make_unique<dds::StateReader>(*dds_);
  thread_ = std::thread([this] { operator_loop(); });
}

HilProcesses::~HilProcesses() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (daemon_ && daemon_->running()) daemon_->terminate(10.0);
  if (plant_ && plant_->running()) plant_->terminate(5.0);
}

ChildProcess& HilProcesses::start_plant(const std::string& tag, const std::vector<std::string>& extra) {
  const std::string d = dir(tag);
  std::filesystem::create_directories(d);
  std::vector<std::string> argv = {o_.bin_dir + "/strider-plant", "--robot", o_.robot_yaml, "--bus", bus_,
                                   "--clock", "lockstep", "--truth", d + "/truth.csv"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  plant_ = std::make_unique<ChildProcess>(argv, d + "/plant.log");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read_text(d + "/plant.log").find("strider-plant: ready") == std::string::npos) {
    if (!plant_->running())
      throw std::runtime_error("strider-plant exited (status " + std::to_string(plant_->status()) + ") at start:\n" +
                               plant_->log_tail(8));
    if (std::chrono::steady_clock::now() > until) throw std::runtime_error("strider-plant not ready within 60 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return *plant_;
}

ChildProcess& HilProcesses::start_daemon(const std::string& tag, const std::vector<std::string>& extra) {
  const std::string d = dir(tag);
  std::filesystem::create_directories(d + "/daemon");
  std::vector<std::string> argv = {o_.bin_dir + "/striderd", "--config", o_.daemon_config, "--bus", bus_,
                                   "--clock", "lockstep", "--log-dir", d + "/daemon", "--dds-domain",
                                   std::to_string(domain_), "--accept-sender", sender_};
  if (!o_.controller_yaml.empty()) argv.insert(argv.end(), {"--controller", o_.controller_yaml});
  argv.insert(argv.end(), extra.begin(), extra.end());
  {
    std::lock_guard<std::mutex> l(mu_);
    have_state_ = false;  // the states of a previous daemon are not this one's
  }
  daemon_ = std::make_unique<ChildProcess>(argv, d + "/striderd.log");
  return *daemon_;
}

void HilProcesses::operator_sends(dds::CommandMode mode, std::function<double(double t_s)> vx_of_t) {
  std::lock_guard<std::mutex> l(mu_);
  mode_ = mode;
  vx_of_t_ = std::move(vx_of_t);
  sending_ = true;
}

bool HilProcesses::play_timed(const Scenario& sc, double until_s) {
  if (!writer_->wait_for_readers(1, 60.0)) return false;
  constexpr double kStep_s = 0.002;  // the THOC period, as run_hil
  dds::OperatorCommandMsg m;
  std::snprintf(m.sender_id, sizeof m.sender_id, "%s", sender_.c_str());
  m.mode = dds::CommandMode::kWalk;
  const long n = std::lround(until_s / kStep_s);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kStep_s;
    const VelocityCommand v = sc.command.at(t);
    m.seq = static_cast<std::uint32_t>(k);
    m.vx_mps = v.vx_mps, m.vy_mps = v.vy_mps, m.wz_radps = v.wz_radps;
    m.t_apply_s = t;
    m.deadline_s = 0.0;
    int tries = 0;
    while (!writer_->write(m))
      if (++tries > 100) return false;
  }
  seq_ = static_cast<std::uint32_t>(n + 1);
  return true;
}

bool HilProcesses::latest_state(dds::RobotStateMsg& out) const {
  std::lock_guard<std::mutex> l(mu_);
  out = state_;
  return have_state_;
}

bool HilProcesses::wait_until(const std::function<bool()>& pred, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    if (pred()) return true;
    if (daemon_ && !daemon_->running()) return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pred();
}

bool HilProcesses::wait_for_daemon_time(double t_s, double timeout_s) {
  return wait_until(
      [&] {
        dds::RobotStateMsg s;
        return latest_state(s) && s.t_s >= t_s;
      },
      timeout_s);
}

void HilProcesses::operator_loop() {
  // The lockstep daemon and plant run SCHED_FIFO (when permitted) and may keep both cores
  // busy: an operator at normal priority is starved for seconds on a loaded host. Above
  // normal threads, below the daemon's and the plant's priorities.
  sched_param sp{};
  sp.sched_priority = 10;
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0)
    std::fprintf(stderr, "HilProcesses: warning: SCHED_FIFO not permitted for the operator thread\n");
  dds::OperatorCommandMsg m;
  std::snprintf(m.sender_id, sizeof m.sender_id, "%s", sender_.c_str());
  m.t_apply_s = -1.0;  // on receipt
  // Fresh for 2 s of daemon time (not the 0.5 s deadman): the operator's wall-clock sends
  // against the lockstep daemon's faster clock must not make a walk stop by themselves.
  m.deadline_s = 2.0;
  std::vector<dds::RobotStateMsg> buf(64);
  while (!stop_) {
    // The newest state sample first: it gives the daemon time the velocity follows.
    int n = 0;
    bool got = false;
    dds::RobotStateMsg last;
    while ((n = reader_->take(buf.data(), static_cast<int>(buf.size()))) > 0) {
      last = buf[static_cast<std::size_t>(n - 1)];
      got = true;
    }
    bool send = false;
    {
      std::lock_guard<std::mutex> l(mu_);
      if (got) {
        state_ = last;
        have_state_ = true;
      }
      if (sending_) {
        send = true;
        m.mode = mode_;
        m.vx_mps = vx_of_t_ ? vx_of_t_(have_state_ ? state_.t_s : 0.0) : 0.0;
      }
    }
    if (send) {
      m.seq = seq_++;
      if (writer_->write(m)) ++sent_;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace strider::scenario::test_hil
