#include "tests/tools/monitor/telemetry_rig.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"

namespace strider::monitor::test {
namespace fs = std::filesystem;

namespace {
}  // namespace

double vx_heading(const dds::RobotStateMsg& s) {
  const double yaw = s.rpy_WB_rad[2];
  return std::cos(yaw) * s.v_WB_W_mps[0] + std::sin(yaw) * s.v_WB_W_mps[1];
}

TelemetryRig::TelemetryRig(const RigOptions& o)
    : domain_(1 + static_cast<int>(getpid() % 200)) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "t%d", static_cast<int>(getpid()));  // (GCC 12 -Wrestrict false positive on "t" + s)
  sender_ = tag;
  dir_ = (fs::temp_directory_path() / ("strider_" + o.name + "_" + std::to_string(getpid()))).string();
  fs::remove_all(dir_);
  fs::create_directories(dir_ + "/daemon");
  const std::string bus = "virtual:" + o.name + "_" + std::to_string(getpid()) + "?bitrate=0";
  plant_ = std::make_unique<scenario::ChildProcess>(
      std::vector<std::string>{::strider::test::binary_path("bin/strider-plant"), "--robot",
                               ::strider::test::source_path("config/robot/strider.yaml"), "--bus", bus, "--clock",
                               o.clock},
      dir_ + "/plant.log");
  daemon_ = std::make_unique<scenario::ChildProcess>(
      std::vector<std::string>{::strider::test::binary_path("bin/striderd"), "--config",
                               ::strider::test::source_path("config/striderd.yaml"), "--bus", bus, "--clock", o.clock,
                               "--dds-domain", std::to_string(domain_), "--accept-sender", sender_, "--auto-stand", "--log-dir",
                               dir_ + "/daemon"},
      dir_ + "/striderd.log");
  dds::DdsSettings s;
  s.domain_id = domain_;
  s.config_file = ::strider::test::source_path("config/dds/loopback.xml");
  sub_ = std::make_unique<TelemetrySubscription>(s, 1000);
}

TelemetryRig::~TelemetryRig() {
  sub_.reset();
  if (daemon_) daemon_->terminate(10.0);
  if (plant_) plant_->terminate(5.0);
}

scenario::ChildProcess TelemetryRig::monitor(const std::string& name, std::vector<std::string> args) const {
  args.insert(args.begin(), ::strider::test::binary_path("bin/strider-monitor"));
  args.insert(args.end(), {"--dds-domain", std::to_string(domain_), "--dds-config",
                           ::strider::test::source_path("config/dds/loopback.xml")});
  return scenario::ChildProcess(args, dir_ + "/" + name + ".log");
}

int TelemetryRig::run_monitor(const std::string& name, const std::vector<std::string>& args, double timeout_s,
                              std::string* out) const {
  scenario::ChildProcess c = monitor(name, args);
  const int st = c.wait(timeout_s) ? c.status() : c.terminate(2.0);
  if (out) *out = ::strider::test::read_text(dir_ + "/" + name + ".log");
  return st;
}

bool TelemetryRig::pump_until(double timeout_s, const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    sub_->poll(samples_);
    state.insert(state.end(), samples_.state.begin(), samples_.state.end());
    controller.insert(controller.end(), samples_.controller.begin(), samples_.controller.end());
    timing.insert(timing.end(), samples_.timing.begin(), samples_.timing.end());
    faults.insert(faults.end(), samples_.faults.begin(), samples_.faults.end());
    if (done()) return true;
    if (!daemon_->running()) {
      error_ = "striderd exited (status " + std::to_string(daemon_->status()) + "):\n" + daemon_->log_tail(10);
      return false;
    }
    if (!plant_->running()) {
      error_ = "strider-plant exited (status " + std::to_string(plant_->status()) + "):\n" + plant_->log_tail(10);
      return false;
    }
    if (std::chrono::steady_clock::now() > end) {
      error_ = "timed out after " + std::to_string(timeout_s) + " s at daemon time " + std::to_string(now_daemon_s()) +
               "; striderd log:\n" + daemon_->log_tail(6);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool TelemetryRig::pump_daemon_time(double s, double timeout_s) {
  pump_until(0.0, [] { return true; });
  const double until = now_daemon_s() + s;
  return pump_until(timeout_s, [&] { return now_daemon_s() >= until; });
}

double TelemetryRig::mean_vx_heading(double window_s) const {
  if (state.empty()) return 0.0;
  const double from = state.back().t_s - window_s;
  double sum = 0.0;
  int n = 0;
  for (auto it = state.rbegin(); it != state.rend() && it->t_s >= from; ++it, ++n) sum += vx_heading(*it);
  return n ? sum / n : 0.0;
}

}  // namespace strider::monitor::test
