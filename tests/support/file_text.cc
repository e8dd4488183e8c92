#include "tests/support/file_text.h"

#include <fstream>
#include <sstream>

namespace strider::test {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace strider::test
