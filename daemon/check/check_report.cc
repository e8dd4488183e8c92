#include "daemon/check/check_report.h"

#include <cstdio>

namespace strider::daemon::check {

const char* to_string(Status s) {
  switch (s) {
    case Status::kPass: return "pass";
    case Status::kWarn: return "warn";
    case Status::kFail: return "fail";
  }
  return "?";
}

bool CheckReport::ok() const {
  for (const CheckItem& i : items)
    if (i.required && i.status == Status::kFail) return false;
  return true;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

std::string format_text(const CheckReport& r) {
  std::string o = "striderd --check: " + r.config + "\n";
  std::size_t width = 0;
  for (const CheckItem& i : r.items) width = std::max(width, i.name.size());
  std::string failed;
  for (const CheckItem& i : r.items) {
    const char* tag = i.status == Status::kPass ? "PASS" : i.status == Status::kWarn ? "WARN" : "FAIL";
    o += std::string("  ") + tag + "  " + i.name + std::string(width - i.name.size(), ' ') + "  " + i.reason +
         (i.required || i.status == Status::kPass ? "" : " (advice, not required)") + "\n";
    if (i.required && i.status == Status::kFail) failed += (failed.empty() ? "" : ", ") + i.name;
  }
  o += failed.empty() ? "result: READY (every required item passed)\n"
                      : "result: NOT READY (failed: " + failed + "; docs/deployment.md)\n";
  return o;
}

std::string format_json(const CheckReport& r) {
  std::string o = "{\"config\": " + json_string(r.config) + ", \"ok\": " + (r.ok() ? "true" : "false") +
                  ", \"items\": [";
  for (std::size_t k = 0; k < r.items.size(); ++k) {
    const CheckItem& i = r.items[k];
    o += std::string(k ? ",\n  " : "\n  ") + "{\"name\": " + json_string(i.name) + ", \"status\": \"" +
         to_string(i.status) + "\", \"required\": " + (i.required ? "true" : "false") +
         ", \"reason\": " + json_string(i.reason) + (i.detail.empty() ? "" : ", " + i.detail) + "}";
  }
  return o + "\n]}\n";
}

}  // namespace strider::daemon::check
