#include "tools/monitor/monitor_args.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace strider::monitor {

const char* const kDdsHelp =
    "  --dds-domain N     DDS domain id, 0..230 (default 0; striderd's dds.domain_id)\n"
    "  --dds-config FILE  Cyclone DDS XML (default " STRIDER_SOURCE_DIR
    "/config/dds/loopback.xml,\n"
    "                     loopback only; \"\" = Cyclone's default or CYCLONEDDS_URI)\n"
    "  --help             this text\n";

MonitorArgs::MonitorArgs(const std::vector<std::string>& args, const std::set<std::string>& valued,
                         const std::set<std::string>& flags, int max_positionals) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      if (static_cast<int>(positionals_.size()) >= max_positionals)
        throw std::invalid_argument("unexpected argument '" + a + "' (see --help)");
      positionals_.push_back(a);
      continue;
    }
    const std::string name = a.substr(2);
    if (name == "help" || flags.count(name)) {
      flags_.insert(name);
      continue;
    }
    if (!valued.count(name) && name != "dds-domain" && name != "dds-config")
      throw std::invalid_argument("unknown option " + a + " (see --help)");
    if (i + 1 >= args.size()) throw std::invalid_argument(a + ": missing value (see --help)");
    values_[name] = args[++i];
  }
}

bool MonitorArgs::help(const char* usage) const {
  if (!flag("help")) return false;
  std::printf("%s%s", usage, kDdsHelp);
  return true;
}

double MonitorArgs::number(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument("--" + name + ": expected a number, got '" + it->second + "'");
  return v;
}

std::string MonitorArgs::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

dds::DdsSettings MonitorArgs::dds() const {
  dds::DdsSettings s;
  const double d = number("dds-domain", 0.0);
  if (d < 0 || d > 230 || d != std::floor(d))
    throw std::invalid_argument("--dds-domain: expected an integer 0..230, got '" + text("dds-domain", "") + "'");
  s.domain_id = static_cast<int>(d);
  s.config_file = text("dds-config", STRIDER_SOURCE_DIR "/config/dds/loopback.xml");
  return s;
}

}  // namespace strider::monitor
