#pragma once
// Parsing of bus URIs "scheme:name[?key=value&...]". Set-up code: throws
// std::invalid_argument naming the URI, the key and what was expected.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace strider::can {

/// A parsed bus URI.
struct CanUri {
  std::string text;    ///< the URI as given
  std::string scheme;  ///< "socketcan" or "virtual"
  std::string name;    ///< interface or virtual bus name
  std::vector<std::pair<std::string, std::string>> query;

  bool has(const std::string& key) const;
  /// Value of key as double / int / bool ("0", "1", "true", "false"); throws naming key and URI.
  double number(const std::string& key, double fallback, double min, double max) const;
  bool flag(const std::string& key, bool fallback) const;
  /// Throws if a key not in `known` is present.
  void reject_unknown(const std::vector<std::string>& known) const;
};

/// Parses "scheme:name[?k=v&...]"; throws std::invalid_argument on a malformed URI.
CanUri parse_can_uri(const std::string& uri);

}  // namespace strider::can
