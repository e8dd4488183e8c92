// Pieces of the telemetry path without DDS traffic: the window summaries of strider/timing,
// the conversions the telemetry thread publishes, strider-monitor's JSON, live page and
// argument errors.
#include <gtest/gtest.h>

#include <cmath>

#include "daemon/rt/histogram_window.h"
#include "daemon/striderd/telemetry_messages.h"
#include "tools/monitor/live_view.h"
#include "tools/monitor/message_json.h"
#include "tools/monitor/monitor_args.h"

namespace strider {
namespace {

TEST(HistogramWindow, SummarisesOnlyWhatWasRecordedSinceTheLastCall) {
  daemon::LatencyHistogram h;
  daemon::HistogramWindow w;
  for (int i = 0; i < 100; ++i) h.record(10.5);  // bin 10: upper edge 11 us
  daemon::LatencySummary s = w.advance(h);
  EXPECT_EQ(s.count, 100u);
  EXPECT_EQ(s.p50_us, 11.0);
  for (int i = 0; i < 98; ++i) h.record(200.2);
  h.record(5000.0);
  h.record(5000.0);
  s = w.advance(h);
  EXPECT_EQ(s.count, 100u);  // the first 100 are not in this window
  EXPECT_EQ(s.p50_us, 201.0);
  EXPECT_EQ(s.p99_us, 5001.0);
  EXPECT_EQ(s.max_us, 5001.0);
  EXPECT_EQ(w.advance(h).count, 0u);
  EXPECT_EQ(h.summary().count, 200u);  // the histogram itself is untouched
}

TEST(TelemetryMessages, ControllerCarriesTheRelaxationAsTheDifference) {
  daemon::LogRecord r;
  r.tick = 120;
  r.t_s = 0.12;
  for (int i = 0; i < 8; ++i) {
    r.f_mpc[i] = 10.0 * i;
    r.f_total[i] = 10.0 * i + 0.5 * i;
  }
  r.thoc_level_residual[5] = 0.25;
  r.foothold_W[4] = -0.1;
  r.mpc_status = 2;
  r.stance = {1, 0};
  const dds::ControllerStateMsg m = daemon::controller_message(r);
  EXPECT_EQ(m.tick, 120);
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(m.f_mpc_W[i], 10.0 * i);
    EXPECT_DOUBLE_EQ(m.delta_f_c_W[i], 0.5 * i);
  }
  EXPECT_EQ(m.task_error[5], 0.25);
  EXPECT_EQ(m.foothold_W_m[4], -0.1);
  EXPECT_EQ(m.mpc_status, 2);
  EXPECT_TRUE(m.stance[0]);
  EXPECT_FALSE(m.stance[1]);
}

TEST(TelemetryMessages, StateTakesTheEstimateSensorsAndCommand) {
  daemon::ServoSnapshot s;
  s.tick = 42;
  s.t_s = 0.042;
  s.state = daemon::SupervisorState::kWalk;
  s.est.base.p_WB = {1.0, 2.0, 0.75};
  s.est.base.rpy_rad = {0.01, 0.02, 0.3};
  s.est.base.v_WB_W = {0.5, 0.1, 0.0};
  s.est.f_c_est[1] = Eigen::Vector4d(1.0, 2.0, 3.0, 400.0);
  s.sensors.p_B_Pa[7] = 5e6;
  s.sensors.q_rad[3] = -0.7;
  s.stance = {false, true};
  s.cmd.vx_mps = 0.8;
  const dds::RobotStateMsg m = daemon::state_message(s);
  EXPECT_EQ(m.mode, dds::RobotMode::kWalk);
  EXPECT_EQ(m.p_WB_m[2], 0.75);
  EXPECT_EQ(m.rpy_WB_rad[2], 0.3);
  EXPECT_EQ(m.v_WB_W_mps[0], 0.5);
  EXPECT_EQ(m.f_c_est_W[7], 400.0);
  EXPECT_EQ(m.f_c_est_W[4], 1.0);
  EXPECT_EQ(m.p_B_Pa[7], 5e6);
  EXPECT_EQ(m.q_rad[3], -0.7);
  EXPECT_FALSE(m.stance[0]);
  EXPECT_EQ(m.cmd_vx_mps, 0.8);
}

TEST(MessageJson, RecordLinesNameTheTopicAndKeepTenDigits) {
  dds::RobotStateMsg m;
  m.tick = 7;
  m.t_s = 1.23456789012;
  m.mode = dds::RobotMode::kEstop;
  m.p_WB_m[2] = std::nan("");
  const std::string j = monitor::record_line("state", m);
  EXPECT_EQ(j.rfind("{\"topic\": \"state\", \"tick\": 7, \"t_s\": 1.23456789,", 0), 0u) << j;
  EXPECT_NE(j.find("\"mode\": \"estop\""), std::string::npos);
  EXPECT_NE(j.find("\"p_WB_m\": [0, 0, null]"), std::string::npos) << j;
  dds::FaultEventMsg f;
  std::snprintf(f.text, sizeof f.text, "a \"quoted\" \\ text");
  EXPECT_NE(monitor::to_json(f).find("a \\\"quoted\\\" \\\\ text"), std::string::npos) << monitor::to_json(f);
}

TEST(LiveView, PageFitsEightyByTwentyFourBeforeAndAfterData) {
  monitor::LiveView v;
  for (const auto& lines : {v.render("title")}) {
    EXPECT_EQ(lines.size(), 24u);
    for (const auto& l : lines) EXPECT_LT(l.size(), 80u) << l;
  }
  monitor::TelemetrySamples s;
  s.state.emplace_back();
  s.state.back().mode = dds::RobotMode::kWalk;
  s.state.back().cmd_vx_mps = 1.0;
  s.timing.emplace_back();
  s.timing.back().window_s = 1.0;
  s.timing.back().servo.latency_window_us.count = 1000;
  for (int i = 0; i < 8; ++i) {
    s.faults.emplace_back();
    std::snprintf(s.faults.back().text, sizeof s.faults.back().text, "fault %d with a long text that goes on and on and on", i);
  }
  v.update(s, 0.0);
  const std::vector<std::string> lines = v.render("title");
  ASSERT_EQ(lines.size(), 24u);
  std::string all;
  for (const auto& l : lines) {
    EXPECT_LT(l.size(), 80u) << l;
    all += l + "\n";
  }
  EXPECT_NE(all.find("mode walk"), std::string::npos) << all;
  EXPECT_NE(all.find("fault 7"), std::string::npos) << all;      // newest first
  EXPECT_EQ(all.find("fault 2 "), std::string::npos) << all;     // only the latest 5
  EXPECT_NE(all.find("   1000 "), std::string::npos) << all;     // servo rate from the window
}

TEST(MonitorArgs, RejectsUnknownOptionsMissingValuesAndBadNumbers) {
  EXPECT_THROW(monitor::MonitorArgs({"--bogus"}, {"vx"}, {}, 0), std::invalid_argument);
  EXPECT_THROW(monitor::MonitorArgs({"--vx"}, {"vx"}, {}, 0), std::invalid_argument);
  EXPECT_THROW(monitor::MonitorArgs({"a", "b"}, {}, {}, 1), std::invalid_argument);
  const monitor::MonitorArgs a({"--vx", "1.5x", "--dds-domain", "231"}, {"vx"}, {}, 0);
  EXPECT_THROW(a.number("vx", 0.0), std::invalid_argument);
  EXPECT_THROW(a.dds(), std::invalid_argument);
  const monitor::MonitorArgs b({"--vx", "-0.5", "--dds-domain", "17", "--estop"}, {"vx"}, {"estop"}, 0);
  EXPECT_EQ(b.number("vx", 0.0), -0.5);
  EXPECT_EQ(b.dds().domain_id, 17);
  EXPECT_TRUE(b.flag("estop"));
  EXPECT_NE(b.dds().config_file.find("config/dds/loopback.xml"), std::string::npos);
}

}  // namespace
}  // namespace strider
