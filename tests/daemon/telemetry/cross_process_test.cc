// Cross-process delivery on loopback: dds_test_sender (child process) writes, this test reads.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "daemon/telemetry/bounded_string.h"
#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tests/daemon/telemetry/child_process.h"
#include "tests/daemon/telemetry/dds_test_env.h"
#include "tests/daemon/telemetry/test_patterns.h"
#include "tests/support/test_paths.h"

namespace strider::dds {
namespace {

// Bounds for a broken run only; discovery and delivery on loopback take well under a second.
constexpr double kTimeoutS = 15.0;

std::vector<std::string> sender_args(const char* what, const std::string& id, int count) {
  return {strider::test::binary_path("bin/dds_test_sender"), what, std::to_string(test::test_domain_id()),
          test::loopback_config(), id, std::to_string(count)};
}

TEST(CrossProcess, CommandsFromAnotherProcessArriveInOrder) {
  const DdsDomain domain(test::loopback_settings());
  CommandReader reader(domain);
  const std::string sender = test::process_tag() + "child";
  constexpr int kCount = 200;
  test::ChildProcess child(sender_args("commands", sender, kCount));

  ASSERT_TRUE(reader.wait_for_writers(1, kTimeoutS)) << "the sender never matched";
  const std::vector<OperatorCommandMsg> got = test::take_matching(
      reader, kCount, kTimeoutS, [&](const OperatorCommandMsg& m) { return bounded_view(m.sender_id) == sender; }, 16);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kCount));
  for (int i = 0; i < kCount; ++i) EXPECT_EQ(test::compare(test::command_pattern(sender, i), got[i]), "") << i;
  EXPECT_EQ(child.wait_exit(kTimeoutS), 0);

  // The writer's process is gone: the match goes away (what a deadman on lost operators sees).
  EXPECT_TRUE(test::poll_until(kTimeoutS, [&] { return reader.matched_writers() == 0; }));
  // Its "no writers" instance notification is not data: take returns nothing.
  OperatorCommandMsg rest[4];
  EXPECT_EQ(reader.take(rest, 4), 0);
}

TEST(CrossProcess, FaultsWrittenBeforeTheReaderExistsArriveFromAnotherProcess) {
  const DdsDomain domain(test::loopback_settings());
  const std::string source = test::process_tag() + "child-servo";
  constexpr int kCount = 10;
  test::ChildProcess child(sender_args("faults", source, kCount));
  std::string line;
  ASSERT_TRUE(child.read_line(line, kTimeoutS));
  ASSERT_EQ(line, "written");

  std::vector<FaultEventMsg> got;
  {
    FaultReader reader(domain);  // created after the child wrote every event
    got = test::take_matching(
        reader, kCount, kTimeoutS, [&](const FaultEventMsg& m) { return bounded_view(m.source) == source; }, 4);
  }  // the reader goes away: the child's signal to exit
  EXPECT_EQ(child.wait_exit(kTimeoutS), 0) << "exit codes: tests/daemon/telemetry/sender_main.cc";
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kCount));
  for (int i = 0; i < kCount; ++i) EXPECT_EQ(test::compare(test::fault_pattern(source, i), got[i]), "") << i;
}

}  // namespace
}  // namespace strider::dds
