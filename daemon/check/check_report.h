#pragma once
// The result of `striderd --check` (docs/deployment.md "Readiness check"): one item per
// probe, each pass / warn / fail with the reason in words an operator can act on. A failed
// required item makes the whole check fail (exit status 1); warn is advice (e.g. no CPU
// isolation) and never fails the check. Set-up code, not real-time.
#include <string>
#include <vector>

namespace strider::daemon::check {

enum class Status { kPass, kWarn, kFail };
const char* to_string(Status s);

/// One probe's verdict. `detail` is a JSON object body (without braces, "" = none) with the
/// probe's raw figures for --json (e.g. "\"p99_us\": 12, \"max_us\": 40").
struct CheckItem {
  std::string name;    ///< short id: kernel, sched_fifo, mlockall, rt_group_sched, cpu_isolation, can:<bus>, latency
  Status status = Status::kPass;
  bool required = true;  ///< a required item that fails fails the check
  std::string reason;  ///< one sentence: what was seen, and for warn / fail what to do
  std::string detail;  ///< JSON members for --json
};

struct CheckReport {
  std::string config;  ///< the striderd.yaml checked
  std::vector<CheckItem> items;
  /// True unless a required item failed.
  bool ok() const;
};

/// Text for a terminal: one "PASS|WARN|FAIL  name  reason" line per item, then the verdict.
std::string format_text(const CheckReport& r);
/// One JSON object: {"config", "ok", "items": [{"name","status","required","reason", ...detail}]}.
std::string format_json(const CheckReport& r);
/// JSON string literal of `s` (quotes included), for detail members.
std::string json_string(const std::string& s);

}  // namespace strider::daemon::check
