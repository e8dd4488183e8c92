#pragma once
// A whole file as text, for tests that compare or search files the code under test wrote.
#include <string>

namespace strider::test {

/// The file's bytes as a string; "" if it cannot be read.
std::string read_text(const std::string& path);

}  // namespace strider::test
