#include "tests/support/load_error.h"

namespace strider::test {

::testing::AssertionResult load_error_matches(const std::string& message, const std::string& file,
                                              std::string expected, const std::string& dir) {
  for (std::size_t p; (p = expected.find("{dir}")) != std::string::npos;) expected.replace(p, 5, dir);
  const bool prefix = expected.size() >= 3 && expected.compare(expected.size() - 3, 3, "...") == 0;
  if (prefix) expected.resize(expected.size() - 3);
  if (message.rfind(file + ": ", 0) != 0)
    return ::testing::AssertionFailure() << "the message must start with the file '" << file << ": ': " << message;
  const std::string rest = message.substr(file.size() + 2);
  if (prefix ? rest.rfind(expected, 0) == 0 : rest == expected) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "after the file, expected " << (prefix ? "a message starting with\n  " : "\n  ")
                                       << expected << "\ngot\n  " << rest;
}

}  // namespace strider::test
