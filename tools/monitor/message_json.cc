#include "tools/monitor/message_json.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <type_traits>

#include "daemon/telemetry/bounded_string.h"

namespace strider::monitor {
namespace {

// Appends `"name": value` members to one JSON object.
class Obj {
 public:
  Obj& num(const char* name, double v) {
    key(name);
    put(v);
    return *this;
  }
  Obj& integer(const char* name, std::int64_t v) {
    key(name);
    s_ += std::to_string(v);
    return *this;
  }
  Obj& boolean(const char* name, bool v) {
    key(name);
    s_ += v ? "true" : "false";
    return *this;
  }
  Obj& text(const char* name, std::string_view v) {
    key(name);
    s_ += '"';
    for (const char c : v) {
      if (c == '"' || c == '\\') {
        s_ += '\\';
        s_ += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char u[8];
        std::snprintf(u, sizeof u, "\\u%04x", static_cast<unsigned>(c));
        s_ += u;
      } else {
        s_ += c;
      }
    }
    s_ += '"';
    return *this;
  }
  template <class T, std::size_t N>
  Obj& array(const char* name, const T (&v)[N]) {
    key(name);
    s_ += '[';
    for (std::size_t i = 0; i < N; ++i) {
      if (i) s_ += ", ";
      if constexpr (std::is_same_v<T, bool>)
        s_ += v[i] ? "true" : "false";
      else
        put(v[i]);
    }
    s_ += ']';
    return *this;
  }
  Obj& raw(const char* name, const std::string& json) {
    key(name);
    s_ += json;
    return *this;
  }
  std::string str() const { return s_ + "}"; }

 private:
  void key(const char* name) {
    s_ += s_.size() > 1 ? ", \"" : "\"";
    s_ += name;
    s_ += "\": ";
  }
  void put(double v) {
    if (!std::isfinite(v)) {
      s_ += "null";
      return;
    }
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    s_ += b;
  }
  std::string s_ = "{";
};

std::string histogram_json(const dds::HistogramSummaryMsg& h) {
  return Obj()
      .integer("count", static_cast<std::int64_t>(h.count))
      .num("p50_us", h.p50_us)
      .num("p99_us", h.p99_us)
      .num("max_us", h.max_us)
      .str();
}

std::string thread_json(const dds::ThreadTimingMsg& t) {
  return Obj()
      .integer("cycles", static_cast<std::int64_t>(t.cycles))
      .integer("overruns", static_cast<std::int64_t>(t.overruns))
      .raw("latency_us", histogram_json(t.latency_us))
      .raw("compute_us", histogram_json(t.compute_us))
      .raw("latency_window_us", histogram_json(t.latency_window_us))
      .raw("compute_window_us", histogram_json(t.compute_window_us))
      .str();
}

}  // namespace

std::string to_json(const dds::RobotStateMsg& m) {
  return Obj()
      .integer("tick", m.tick)
      .num("t_s", m.t_s)
      .integer("t_publish_unix_ns", m.t_publish_unix_ns)
      .text("mode", dds::to_string(m.mode))
      .integer("active_faults", m.active_faults)
      .array("p_WB_m", m.p_WB_m)
      .array("rpy_WB_rad", m.rpy_WB_rad)
      .array("v_WB_W_mps", m.v_WB_W_mps)
      .array("w_WB_B_radps", m.w_WB_B_radps)
      .array("q_rad", m.q_rad)
      .array("qd_radps", m.qd_radps)
      .array("tau_meas_Nm", m.tau_meas_Nm)
      .array("p_A_Pa", m.p_A_Pa)
      .array("p_B_Pa", m.p_B_Pa)
      .array("stance", m.stance)
      .array("f_c_est_W", m.f_c_est_W)
      .num("cmd_vx_mps", m.cmd_vx_mps)
      .num("cmd_vy_mps", m.cmd_vy_mps)
      .num("cmd_wz_radps", m.cmd_wz_radps)
      .str();
}

std::string to_json(const dds::ControllerStateMsg& m) {
  return Obj()
      .integer("tick", m.tick)
      .num("t_s", m.t_s)
      .integer("t_publish_unix_ns", m.t_publish_unix_ns)
      .array("f_mpc_W", m.f_mpc_W)
      .array("delta_f_c_W", m.delta_f_c_W)
      .array("task_error", m.task_error)
      .array("foothold_W_m", m.foothold_W_m)
      .array("stance", m.stance)
      .num("mpc_solve_us", m.mpc_solve_us)
      .num("thoc_solve_us", m.thoc_solve_us)
      .integer("mpc_status", m.mpc_status)
      .integer("thoc_status", m.thoc_status)
      .num("plan_age_ms", m.plan_age_ms)
      .num("supply_pressure_Pa", m.supply_pressure_Pa)
      .str();
}

std::string to_json(const dds::DaemonTimingMsg& m) {
  return Obj()
      .num("t_s", m.t_s)
      .integer("t_publish_unix_ns", m.t_publish_unix_ns)
      .num("window_s", m.window_s)
      .raw("servo", thread_json(m.servo))
      .raw("thoc", thread_json(m.thoc))
      .raw("mpc", thread_json(m.mpc))
      .integer("state_samples_dropped", static_cast<std::int64_t>(m.state_samples_dropped))
      .integer("log_records_dropped", static_cast<std::int64_t>(m.log_records_dropped))
      .str();
}

std::string to_json(const dds::FaultEventMsg& m) {
  return Obj()
      .num("t_s", m.t_s)
      .text("source", dds::bounded_view(m.source))
      .integer("code", m.code)
      .boolean("active", m.active)
      .text("text", dds::bounded_view(m.text))
      .str();
}

}  // namespace strider::monitor
