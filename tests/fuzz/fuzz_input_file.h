#pragma once
// The config and scenario loaders read files: a fuzz input is written to one file of a private
// directory (a fresh mkdtemp directory per process, removed at exit, with links to the source
// tree's config/ subdirectories so relative paths in the input can resolve), and each loader's
// error must start with that path.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "tests/fuzz/fuzz_check.h"

namespace strider::fuzz {

/// Writes data[0..size) to DIR/name and returns the path.
std::string write_input(const uint8_t* data, size_t size, const std::string& name);

/// Calls load(path); a std::runtime_error must name the file first ("PATH: ..."), and any
/// other exception escapes (libFuzzer reports it).
template <typename Load>
void expect_clean_rejection(const std::string& path, Load load);

}  // namespace strider::fuzz

template <typename Load>
void strider::fuzz::expect_clean_rejection(const std::string& path, Load load) {
  try {
    load(path);
  } catch (const std::runtime_error& e) {
    FUZZ_CHECK(std::string(e.what()).rfind(path + ": ", 0) == 0, e.what());
  }
}
