#pragma once
// Checks a loader's error message "FILE: REST" against an expectation for REST, as the
// bad-input tests write it: "{dir}" stands for `dir`, and a trailing "..." matches a prefix.
#include <gtest/gtest.h>

#include <string>

namespace strider::test {

::testing::AssertionResult load_error_matches(const std::string& message, const std::string& file,
                                              std::string expected, const std::string& dir = "");

}  // namespace strider::test
