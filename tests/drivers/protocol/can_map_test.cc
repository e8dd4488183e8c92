// CAN map loading: the committed map is consistent with the URDF joint names, and every kind
// of bad file fails with a message naming the file and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "drivers/protocol/can_map.h"
#include "tests/support/test_paths.h"

namespace strider::protocol {
namespace {

TEST(CanMap, CommittedMapCoversEveryUrdfJoint) {
  const CanMap m = load_can_map(test::source_path("config/can/can_map.yaml"));
  std::ifstream urdf(test::source_path("config/robot/strider.urdf"));
  std::stringstream s;
  s << urdf.rdbuf();
  const std::string text = s.str();
  const std::regex joint("<joint name=\"([a-z_]+)\" type=\"revolute\"");
  int n = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), joint); it != std::sregex_iterator(); ++it) {
    EXPECT_GE(m.find_node((*it)[1]), 0) << "URDF joint without a CAN node: " << (*it)[1];
    ++n;
  }
  EXPECT_EQ(n, 10);  // 4 hydraulic joints + ankle pitch per leg
  ASSERT_EQ(m.legs.size(), 2u);
  EXPECT_EQ(m.nodes[m.legs[0].valve_nodes[3]].name, "l_knee");
  EXPECT_EQ(bus_uri("virtual:robot?drop=0.1", m, 1), "virtual:robot-right_leg?drop=0.1&bitrate=1000000&dbitrate=5000000");
  EXPECT_EQ(bus_uri("socketcan", m, 2), "socketcan:can2");
  EXPECT_THROW(bus_uri("socketcan:vcan0", m, 0), std::invalid_argument);
  // One interface per bus, in the map's order (the vcan loopback test's vcan0..vcan2).
  EXPECT_EQ(bus_uri("socketcan:vcan0,vcan1,vcan2", m, 0), "socketcan:vcan0");
  EXPECT_EQ(bus_uri("socketcan:vcan0,vcan1,vcan2", m, 2), "socketcan:vcan2");
  EXPECT_THROW(bus_uri("socketcan:vcan0,vcan1", m, 0), std::invalid_argument);
  EXPECT_THROW(bus_uri("socketcan:vcan0,,vcan2", m, 1), std::invalid_argument);
}

std::string error_of(const std::string& yaml) {
  const std::string path = test::binary_path("can_map_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << yaml;
  try {
    load_can_map(path);
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << "message must start with the file: " << msg;
    return msg;
  }
  return "no exception";
}

const char* kGood =
    "controller_node_id: 1\n"
    "buses:\n  a: {socketcan: can0, bitrate: 1000000, dbitrate: 5000000}\n"
    "nodes:\n"
    "  h1: {bus: a, node_id: 2, kind: valve}\n  h2: {bus: a, node_id: 3, kind: valve}\n"
    "  h3: {bus: a, node_id: 4, kind: valve}\n  h4: {bus: a, node_id: 5, kind: valve}\n"
    "  f: {bus: a, node_id: 6, kind: foot_motor}\n"
    "legs:\n  l: {bus: a, group_id: 16, valves: [h1, h2, h3, h4], foot: f}\n";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(CanMap, BadFilesNameTheKey) {
  const std::string path = test::binary_path("can_map_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << kGood;
  EXPECT_NO_THROW(load_can_map(path));
  EXPECT_NE(error_of(with("controller_node_id: 1\n", "")).find(": controller_node_id: missing (required)"), std::string::npos);
  EXPECT_NE(error_of(with("bitrate: 1000000", "bitrate: fast")).find("buses.a.bitrate"), std::string::npos);
  EXPECT_NE(error_of(with("bitrate: 1000000", "bitrate: 2000000")).find("buses.a.bitrate"), std::string::npos);
  EXPECT_NE(error_of(with("h1: {bus: a", "h1: {bus: b")).find("nodes.h1.bus"), std::string::npos);
  EXPECT_NE(error_of(with("node_id: 3", "node_id: 2")).find("nodes.h2.node_id: duplicate"), std::string::npos);
  EXPECT_NE(error_of(with("node_id: 3", "node_id: 200")).find("nodes.h2.node_id"), std::string::npos);
  EXPECT_NE(error_of(with("kind: foot_motor", "kind: pump")).find("nodes.f.kind"), std::string::npos);
  EXPECT_NE(error_of(with("group_id: 16", "group_id: 2")).find("legs.l.group_id"), std::string::npos);
  EXPECT_NE(error_of(with("[h1, h2, h3, h4]", "[h1, h2, h3]")).find("legs.l.valves"), std::string::npos);
  EXPECT_NE(error_of(with("foot: f", "foot: h1")).find("legs.l.foot"), std::string::npos);
  EXPECT_NE(error_of("buses: [").find("cannot parse"), std::string::npos);
}

}  // namespace
}  // namespace strider::protocol
