#include "tests/support/test_paths.h"

#include <cstdlib>

namespace strider::test {
namespace {
std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return (v && *v) ? std::string(v) : std::string(fallback);
}
}  // namespace

std::string source_path(const std::string& relative) {
  return env_or("STRIDER_SOURCE_DIR", STRIDER_SOURCE_DIR_FALLBACK) + "/" + relative;
}
std::string binary_path(const std::string& relative) {
  return env_or("STRIDER_BINARY_DIR", STRIDER_BINARY_DIR_FALLBACK) + "/" + relative;
}
}  // namespace strider::test
