// copy_bounded / bounded_view: the explicit truncation of text fields to their IDL bound.
#include <gtest/gtest.h>

#include <string>

#include "daemon/telemetry/bounded_string.h"

namespace strider::dds {
namespace {

TEST(BoundedString, FitsExactlyAtTheBound) {
  char field[32];
  const std::string s(31, 'a');
  EXPECT_TRUE(copy_bounded(field, s));
  EXPECT_EQ(bounded_view(field), s);
}

TEST(BoundedString, LongerTextIsCutAndReported) {
  char field[32];
  const std::string s = "0123456789012345678901234567890123456789";  // 40 chars
  EXPECT_FALSE(copy_bounded(field, s));
  EXPECT_EQ(bounded_view(field), s.substr(0, 31));
  EXPECT_EQ(field[31], '\0');
}

TEST(BoundedString, UnterminatedFieldReadsAtMostBoundMinusOne) {
  char field[8];
  for (char& c : field) c = 'z';  // no NUL anywhere
  EXPECT_EQ(bounded_view(field), std::string(7, 'z'));
}

TEST(BoundedString, EmptyText) {
  char field[4] = {'x', 'x', 'x', 'x'};
  EXPECT_TRUE(copy_bounded(field, ""));
  EXPECT_EQ(bounded_view(field), "");
}

}  // namespace
}  // namespace strider::dds
