#include "tests/fuzz/fuzz_input_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace strider::fuzz {

std::string write_input(const uint8_t* data, size_t size, const std::string& name) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("strider_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d);
    for (const char* sub : {"robot", "controller", "can", "dds", "scenarios"}) {
      const fs::path link = d / sub;
      if (!fs::exists(link)) fs::create_directory_symlink(fs::path(STRIDER_SOURCE_DIR) / "config" / sub, link);
    }
    return d;
  }();
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                             static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace strider::fuzz
