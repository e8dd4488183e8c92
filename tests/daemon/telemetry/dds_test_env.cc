#include "tests/daemon/telemetry/dds_test_env.h"

#include <unistd.h>

#include "tests/support/test_paths.h"

namespace strider::dds::test {

int test_domain_id() { return 1 + static_cast<int>(getpid() % 200); }

std::string loopback_config() { return strider::test::source_path("config/dds/loopback.xml"); }

DdsSettings loopback_settings() { return DdsSettings{test_domain_id(), loopback_config()}; }

std::string process_tag() {
  // Appended piecewise: "t" + std::to_string(...) trips GCC 12's -Wrestrict false positive.
  std::string tag = "t";
  tag += std::to_string(getpid());
  tag += '-';
  return tag;
}

}  // namespace strider::dds::test
