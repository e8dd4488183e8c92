#pragma once
// Whether a Cyclone DDS XML configuration enables DDS Security, and on which interfaces its
// participants talk. striderd prints a loud warning at start when commands are unauthenticated
// (docs/dds-security.md). Set-up code: reads the file, allocates.
#include <string>
#include <vector>

namespace strider::dds {

struct DdsSecurityInfo {
  bool secured = false;                 ///< a <Security> section (authentication, access control, crypto)
  std::vector<std::string> interfaces;  ///< <NetworkInterface name|address>; empty: Cyclone's default choice
};

/// Reads `config_file` ("" = Cyclone's defaults: not secured, default interface). XML comments
/// are ignored. Throws std::runtime_error "FILE: cannot read" when the file cannot be read.
DdsSecurityInfo inspect_dds_security(const std::string& config_file);

/// The multi-line warning striderd prints when `info` is not secured ("" when it is).
std::string unsecured_warning(const DdsSecurityInfo& info, const std::string& config_file);

}  // namespace strider::dds
