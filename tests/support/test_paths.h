#pragma once
// Paths into the source tree for tests (set by ctest's environment, with the
// configure-time source directory as fallback when a test binary is run by hand).
#include <string>

namespace strider::test {

/// Absolute path of a file below the repository root, e.g. source_path("config/robot/strider.urdf").
std::string source_path(const std::string& relative);

/// Absolute path below the build directory, e.g. binary_path("bin/strider-plant").
std::string binary_path(const std::string& relative);

}  // namespace strider::test
