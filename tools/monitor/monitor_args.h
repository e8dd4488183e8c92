#pragma once
// Command-line arguments of one strider-monitor subcommand: options with values
// (--vx 1.0), flags (--estop) and positionals, checked against what the subcommand accepts;
// every subcommand also takes the DDS options (--dds-domain, --dds-config).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "daemon/telemetry/dds_settings.h"

namespace strider::monitor {

class MonitorArgs {
 public:
  /// Parses args (after the subcommand). `valued` and `flags` name the accepted options
  /// (without "--"); --dds-domain and --dds-config are always accepted, --help is a flag.
  /// Throws std::invalid_argument naming an unknown option or a missing value.
  MonitorArgs(const std::vector<std::string>& args, const std::set<std::string>& valued,
              const std::set<std::string>& flags, int max_positionals);

  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  /// With --help: prints `usage` and the DDS options' lines to stdout and returns true.
  bool help(const char* usage) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  /// The option's value parsed as a finite number; `fallback` when absent. Throws naming it.
  double number(const std::string& name, double fallback) const;
  std::string text(const std::string& name, const std::string& fallback) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// --dds-domain (default 0) and --dds-config (default config/dds/loopback.xml of the
  /// source tree; "" = Cyclone's default / CYCLONEDDS_URI).
  dds::DdsSettings dds() const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positionals_;
};

/// The DDS options' help lines (shared by every subcommand's --help).
extern const char* const kDdsHelp;

}  // namespace strider::monitor
