// config/can/strider.dbc is generated from the codec table and the CAN map: regenerating it
// must reproduce the committed file byte for byte, and its messages must carry the table's
// ids, lengths and scalings.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "drivers/protocol/dbc_writer.h"
#include "drivers/protocol/field_codec.h"
#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"

namespace strider::protocol {
namespace {

TEST(Dbc, RegeneratedFileMatchesTheCommittedOne) {
  const CanMap map = load_can_map(test::source_path("config/can/can_map.yaml"));
  const std::string committed = test::read_text(test::source_path("config/can/strider.dbc"));
  ASSERT_FALSE(committed.empty());
  EXPECT_EQ(write_dbc(map), committed)
      << "config/can/strider.dbc is stale: run strider-can-dbc --map config/can/can_map.yaml --out config/can/strider.dbc";
}

TEST(Dbc, MessagesCarryTheTableIdsLengthsAndScales) {
  const CanMap map = load_can_map(test::source_path("config/can/can_map.yaml"));
  const std::string dbc = write_dbc(map);
  for (const NodeSpec& n : map.nodes) {
    const FrameSpec& s = frame_spec(feedback_kind(n.kind));
    const std::string bo = "BO_ " + std::to_string(cob_id(s, n.node_id)) + " " + s.name + "_" + n.name + ": " +
                           std::to_string(s.len) + " " + n.name + "\n";
    EXPECT_NE(dbc.find(bo), std::string::npos) << bo;
    EXPECT_NE(dbc.find("BA_ \"VFrameFormat\" BO_ " + std::to_string(cob_id(s, n.node_id)) + " 14;"), std::string::npos);
  }
  // One sample signal spelled out: valve pressure A, 16 bits unsigned at byte 6, 500 Pa/bit, -0.1 MPa offset.
  EXPECT_NE(dbc.find(" SG_ p_A : 48|16@1+ (500,-100000) [-100000|32000000] \"Pa\" controller"), std::string::npos);
}

}  // namespace
}  // namespace strider::protocol
