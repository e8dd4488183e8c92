#include "tests/fuzz/fuzz_input_file.h"

#include <stdlib.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace strider::fuzz {
namespace {

namespace fs = std::filesystem;

// A fresh directory per process (mkdtemp, never a name an earlier process may have left behind
// with links into a since-deleted tree), removed at exit. Any failure here is the harness's,
// not the loader's, so it aborts with the reason rather than escaping as an exception.
fs::path make_private_dir() {
  std::string templ = (fs::temp_directory_path() / "strider_fuzz_XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr) {
    FUZZ_CHECK(false, ("mkdtemp " + templ + ": " + std::strerror(errno)).c_str());
  }
  const fs::path d = templ;
  for (const char* sub : {"robot", "controller", "can", "dds", "scenarios"}) {
    std::error_code ec;
    fs::create_directory_symlink(fs::path(STRIDER_SOURCE_DIR) / "config" / sub, d / sub, ec);
    FUZZ_CHECK(!ec, ("symlink " + (d / sub).string() + ": " + ec.message()).c_str());
  }
  static const fs::path to_remove = d;
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(to_remove, ec);  // removes the links, never what they point to
  });
  return d;
}

}  // namespace

std::string write_input(const uint8_t* data, size_t size, const std::string& name) {
  static const fs::path dir = make_private_dir();
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                             static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace strider::fuzz
