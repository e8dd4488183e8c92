#include "drivers/can/can_uri.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace strider::can {
namespace {
[[noreturn]] void bad(const std::string& uri, const std::string& what) {
  throw std::invalid_argument("CAN bus URI '" + uri + "': " + what +
                              " (expected socketcan:IFACE or virtual:NAME[?key=value&...])");
}
}  // namespace

bool CanUri::has(const std::string& key) const {
  for (const auto& kv : query)
    if (kv.first == key) return true;
  return false;
}

double CanUri::number(const std::string& key, double fallback, double min, double max) const {
  for (const auto& kv : query) {
    if (kv.first != key) continue;
    char* end = nullptr;
    const double v = std::strtod(kv.second.c_str(), &end);
    if (kv.second.empty() || end == nullptr || *end != '\0' || !(v >= min && v <= max))
      bad(text, "key '" + key + "' = '" + kv.second + "': expected a number in [" + std::to_string(min) + ", " +
                    std::to_string(max) + "]");
    return v;
  }
  return fallback;
}

bool CanUri::flag(const std::string& key, bool fallback) const {
  for (const auto& kv : query) {
    if (kv.first != key) continue;
    if (kv.second == "1" || kv.second == "true" || kv.second.empty()) return true;
    if (kv.second == "0" || kv.second == "false") return false;
    bad(text, "key '" + key + "' = '" + kv.second + "': expected 0/1/true/false");
  }
  return fallback;
}

void CanUri::reject_unknown(const std::vector<std::string>& known) const {
  for (const auto& kv : query) {
    bool ok = false;
    for (const auto& k : known) ok = ok || k == kv.first;
    if (!ok) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      bad(text, "unknown key '" + kv.first + "' for scheme '" + scheme + "' (known: " + list + ")");
    }
  }
}

CanUri parse_can_uri(const std::string& uri) {
  CanUri u;
  u.text = uri;
  const auto colon = uri.find(':');
  if (colon == std::string::npos || colon == 0) bad(uri, "missing scheme");
  u.scheme = uri.substr(0, colon);
  const auto q = uri.find('?', colon + 1);
  u.name = uri.substr(colon + 1, q == std::string::npos ? std::string::npos : q - colon - 1);
  if (u.name.empty()) bad(uri, "missing bus name after '" + u.scheme + ":'");
  for (char c : u.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      bad(uri, "bus name '" + u.name + "' may only hold letters, digits, '_', '-', '.'");
  if (q != std::string::npos) {
    std::string rest = uri.substr(q + 1);
    std::size_t pos = 0;
    while (pos <= rest.size()) {
      const auto amp = rest.find('&', pos);
      const std::string item = rest.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
      if (!item.empty()) {
        const auto eq = item.find('=');
        u.query.emplace_back(item.substr(0, eq), eq == std::string::npos ? std::string() : item.substr(eq + 1));
      }
      if (amp == std::string::npos) break;
      pos = amp + 1;
    }
  }
  return u;
}

}  // namespace strider::can
