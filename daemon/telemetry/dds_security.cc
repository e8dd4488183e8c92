#include "daemon/telemetry/dds_security.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace strider::dds {

DdsSecurityInfo inspect_dds_security(const std::string& config_file) {
  DdsSecurityInfo info;
  if (config_file.empty()) return info;
  std::ifstream in(config_file);
  if (!in) throw std::runtime_error(config_file + ": cannot read the Cyclone DDS configuration");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = std::regex_replace(ss.str(), std::regex("<!--[\\s\\S]*?-->"), "");
  info.secured = std::regex_search(text, std::regex("<Security[\\s>]"));
  const std::regex iface("<NetworkInterface[^>]*\\b(?:name|address)\\s*=\\s*\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), iface); it != std::sregex_iterator(); ++it)
    info.interfaces.push_back((*it)[1]);
  return info;
}

std::string unsecured_warning(const DdsSecurityInfo& info, const std::string& config_file) {
  if (info.secured) return "";
  std::string where;
  for (const std::string& i : info.interfaces) where += (where.empty() ? "" : ", ") + i;
  if (where.empty()) where = "Cyclone's default interface";
  const std::string file = config_file.empty() ? "(no dds.config: Cyclone's defaults)" : config_file;
  return "striderd: ************************************************************************\n"
         "striderd: WARNING: DDS Security is NOT configured (" + file + " has no <Security>).\n"
         "striderd: Any participant that reaches " + where + " can command the robot on strider/command.\n"
         "striderd: Commands are accepted only on those interfaces; for the robot, use a secure configuration\n"
         "striderd: (scripts/dds-security-setup, docs/dds-security.md).\n"
         "striderd: ************************************************************************\n";
}

}  // namespace strider::dds
