#pragma once
// Asserts that constructing something throws std::invalid_argument whose message names `field`.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace strider::estimation::test {

template <class Construct>
void expect_invalid_setting(Construct construct, const std::string& field) {
  try {
    construct();
    ADD_FAILURE() << "expected std::invalid_argument naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

}  // namespace strider::estimation::test
