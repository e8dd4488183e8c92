// strider/command in one process on the loopback config: order, completeness, exact fields.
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

using test::loopback_settings;
using test::process_tag;

// Commands from senders starting with `prefix`, until `count` arrived or 10 s passed (delivery on
// loopback takes milliseconds; 10 s only bounds a broken run). Chunks of 7: neither a divisor of
// 100 nor of the reader's batch, so take's batching is exercised.
std::vector<OperatorCommandMsg> take_from(CommandReader& reader, const std::string& prefix, std::size_t count) {
  return test::take_matching(
      reader, count, 10.0, [&](const OperatorCommandMsg& m) { return bounded_view(m.sender_id).starts_with(prefix); });
}

TEST(CommandRoundTrip, HundredCommandsInOrderNoneLostFieldsExact) {
  const DdsDomain domain(loopback_settings());
  CommandReader reader(domain);
  CommandWriter writer(domain);
  ASSERT_TRUE(writer.wait_for_readers(1, 10.0));
  ASSERT_TRUE(reader.wait_for_writers(1, 10.0));
  // >= 1: a parallel test whose pid maps to the same domain id may add peers.
  EXPECT_GE(reader.matched_writers(), 1);
  EXPECT_GE(writer.matched_readers(), 1);

  const std::string sender = process_tag() + "roundtrip";
  constexpr int kCount = 100;
  for (int i = 0; i < kCount; ++i) ASSERT_TRUE(writer.write(test::command_pattern(sender, i))) << i;

  const std::vector<OperatorCommandMsg> got = take_from(reader, sender, kCount);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kCount));
  for (int i = 0; i < kCount; ++i) EXPECT_EQ(test::compare(test::command_pattern(sender, i), got[i]), "") << i;
  EXPECT_EQ(reader.rejected(), 0u);

  // Nothing further is pending: take is non-blocking and returns 0.
  OperatorCommandMsg extra[4];
  EXPECT_EQ(reader.take(extra, 4), 0);
}

TEST(CommandRoundTrip, SenderIdIsCutTo31CharactersExplicitly) {
  const DdsDomain domain(loopback_settings());
  CommandReader reader(domain);
  CommandWriter writer(domain);
  ASSERT_TRUE(writer.wait_for_readers(1, 10.0));

  // (1) copy_bounded reports the cut; the wire carries the first 31 characters.
  const std::string tag = process_tag();
  const std::string long_id = tag + std::string(40, 'L');
  OperatorCommandMsg a = test::command_pattern("", 1);
  EXPECT_FALSE(copy_bounded(a.sender_id, long_id));
  ASSERT_TRUE(writer.write(a));

  // (2) A field filled to all 32 bytes with no NUL: the writer sends 31 characters, never
  // reads past the field and never fails the write.
  OperatorCommandMsg b = test::command_pattern("", 2);
  for (std::size_t i = 0; i < sizeof b.sender_id; ++i) b.sender_id[i] = i < tag.size() ? tag[i] : 'U';
  ASSERT_TRUE(writer.write(b));

  const std::vector<OperatorCommandMsg> got = take_from(reader, tag, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(bounded_view(got[0].sender_id), long_id.substr(0, 31));
  EXPECT_EQ(bounded_view(got[1].sender_id), std::string(bounded_view(b.sender_id)));
  EXPECT_EQ(bounded_view(got[1].sender_id).size(), 31u);
  EXPECT_EQ(got[1].sender_id[31], '\0');
}

TEST(CommandRoundTrip, WaitsForMatchesTimeOut) {
  const DdsDomain domain(loopback_settings());
  CommandReader reader(domain);
  CommandWriter writer(domain);
  // 50 peers never exist here: both waits must give up (after 0.2 s) and say so.
  EXPECT_FALSE(writer.wait_for_readers(50, 0.2));
  EXPECT_FALSE(reader.wait_for_writers(50, 0.2));
  EXPECT_TRUE(writer.wait_for_readers(1, 0.0) || writer.wait_for_readers(1, 10.0));
}

TEST(CommandRoundTrip, TakeWithZeroMaxTakesNothing) {
  const DdsDomain domain(loopback_settings());
  CommandReader reader(domain);
  CommandWriter writer(domain);
  ASSERT_TRUE(writer.wait_for_readers(1, 10.0));
  const std::string sender = process_tag() + "zero";
  ASSERT_TRUE(writer.write(test::command_pattern(sender, 0)));
  OperatorCommandMsg buf[1];
  EXPECT_EQ(reader.take(buf, 0), 0);
  // The command is still there for the next take.
  EXPECT_EQ(take_from(reader, sender, 1).size(), 1u);
}

}  // namespace
}  // namespace strider::dds
