// strider/faults is transient-local: events written before a reader exists still reach it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "daemon/telemetry/bounded_string.h"
#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tests/daemon/telemetry/dds_test_env.h"
#include "tests/daemon/telemetry/test_patterns.h"

namespace strider::dds {
namespace {

// Events from sources starting with `prefix`, until `count` arrived or 10 s passed.
std::vector<FaultEventMsg> take_faults(FaultReader& reader, const std::string& prefix, std::size_t count) {
  return test::take_matching(
      reader, count, 10.0, [&](const FaultEventMsg& m) { return bounded_view(m.source).starts_with(prefix); }, 5);
}

TEST(FaultDurability, EventsWrittenBeforeTheReaderExistsAreReceived) {
  const DdsDomain domain(test::loopback_settings());
  FaultWriter writer(domain);
  const std::string source = test::process_tag() + "servo";
  constexpr int kCount = 12;
  for (int i = 0; i < kCount; ++i) ASSERT_TRUE(writer.write(test::fault_pattern(source, i)));

  // Late joiner: created after every write.
  FaultReader reader(domain);
  ASSERT_TRUE(reader.wait_for_writers(1, 10.0));
  const std::vector<FaultEventMsg> got = take_faults(reader, source, kCount);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kCount));
  for (int i = 0; i < kCount; ++i) EXPECT_EQ(test::compare(test::fault_pattern(source, i), got[i]), "") << i;

  // Live events after the history arrive too.
  ASSERT_TRUE(writer.write(test::fault_pattern(source, kCount)));
  const std::vector<FaultEventMsg> live = take_faults(reader, source, 1);
  ASSERT_EQ(live.size(), 1u);
  EXPECT_EQ(test::compare(test::fault_pattern(source, kCount), live[0]), "");
}

TEST(FaultDurability, TextIsCutTo127Characters) {
  const DdsDomain domain(test::loopback_settings());
  FaultWriter writer(domain);
  FaultReader reader(domain);
  ASSERT_TRUE(writer.wait_for_readers(1, 10.0));
  const std::string source = test::process_tag() + "can0";
  FaultEventMsg f = test::fault_pattern(source, 0);
  EXPECT_FALSE(copy_bounded(f.text, std::string(200, 'T')));
  ASSERT_TRUE(writer.write(f));
  const std::vector<FaultEventMsg> got = take_faults(reader, source, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(bounded_view(got[0].text), std::string(127, 'T'));
}

}  // namespace
}  // namespace strider::dds
