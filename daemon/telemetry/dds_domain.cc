#include "daemon/telemetry/dds_domain.h"

#include <dds/dds.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace strider::dds {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("strider::dds::DdsDomain: " + what); }

// The XML text of a Cyclone configuration file. Passed to dds_create_domain as contents, not
// as a file:// URI, so a missing or non-XML file is reported here (Cyclone would take any
// string not starting with '<' for a file name).
std::string read_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open DDS config file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail("cannot read DDS config file '" + path + "'");
  const std::string xml = text.str();
  const std::size_t first = xml.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || xml[first] != '<')
    fail("DDS config file '" + path + "' is not an XML document (expected <CycloneDDS>)");
  // Cyclone 0.10 accepts a document cut off at end of file (unclosed elements), silently
  // dropping what is missing: a truncated loopback config would fall back to the default
  // interface. Require the closing root tag as the last thing in the file.
  static constexpr std::string_view kRootEnd = "</CycloneDDS>";
  const std::size_t last = xml.find_last_not_of(" \t\r\n");
  if (last + 1 < kRootEnd.size() || std::string_view(xml).substr(last + 1 - kRootEnd.size(), kRootEnd.size()) != kRootEnd)
    fail("DDS config file '" + path + "' is truncated or has content after the root: it must end with </CycloneDDS>");
  return xml;
}

}  // namespace

DdsDomain::DdsDomain(const DdsSettings& settings) : domain_id_(settings.domain_id) {
  // Negative ids would wrap to DDS_DOMAIN_DEFAULT (UINT32_MAX) and silently pick the default.
  if (settings.domain_id < 0) fail("domain_id " + std::to_string(settings.domain_id) + " is negative");
  const auto id = static_cast<dds_domainid_t>(settings.domain_id);
  const std::string source =
      settings.config_file.empty() ? std::string("Cyclone default / CYCLONEDDS_URI") : "'" + settings.config_file + "'";

  // Explicit domain from the file; with no file the participant creates it implicitly.
  if (!settings.config_file.empty()) {
    const std::string xml = read_config(settings.config_file);
    domain_ = dds_create_domain(id, xml.c_str());
    if (domain_ < 0) {
      const dds_return_t rc = domain_;
      domain_ = 0;
      std::string why = dds_strretcode(rc);
      if (rc == DDS_RETCODE_PRECONDITION_NOT_MET)
        why += " (domain already exists in this process)";
      else
        why += " (Cyclone's reason is on stderr: e.g. an unknown element and its line, an unknown "
               "interface, or no free participant index)";
      fail("dds_create_domain failed for domain " + std::to_string(domain_id_) + " with DDS config file " + source +
           ": " + why);
    }
  }

  participant_ = dds_create_participant(id, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    participant_ = 0;
    if (domain_ > 0) dds_delete(domain_);
    fail("dds_create_participant on domain " + std::to_string(domain_id_) + " with config " + source +
         " failed: " + dds_strretcode(rc));
  }
}

DdsDomain::~DdsDomain() {
  if (participant_ > 0) dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
}

}  // namespace strider::dds
