#pragma once
// DdsSettings: which DDS domain a process joins and with which Cyclone configuration.
#include <string>

namespace strider::dds {

/// Set-up parameters of a DdsDomain (plain data; read from the daemon / tool config).
struct DdsSettings {
  /// DDS domain id, 0..230 (Cyclone's default port mapping puts domain d at 7400 + 250 d).
  int domain_id = 0;
  /// Cyclone DDS XML configuration file, e.g. "config/dds/loopback.xml". Empty: Cyclone's
  /// default configuration, or whatever CYCLONEDDS_URI names.
  std::string config_file;
};

}  // namespace strider::dds
