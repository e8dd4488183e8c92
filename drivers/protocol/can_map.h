#pragma once
// Node ids and bus assignment (config/can/can_map.yaml): which bus each joint's valve
// node, the foot motors and the IMU sit on, with the leg groups' multicast command ids.
// Loading is set-up code: it throws std::runtime_error naming the file, key and expectation.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/protocol/frame_table.h"

namespace strider::protocol {

/// Device kinds on the buses.
enum class NodeKind : uint8_t { kValve, kFootMotor, kImu };

/// Feedback frame kind (TPDO1) a node kind sends.
constexpr FrameKind feedback_kind(NodeKind k) {
  return k == NodeKind::kValve ? FrameKind::kValveFeedback
         : k == NodeKind::kFootMotor ? FrameKind::kFootFeedback : FrameKind::kImuFeedback;
}

/// One physical bus.
struct BusSpec {
  std::string name;       ///< logical name, e.g. "left_leg"
  std::string socketcan;  ///< interface on the robot, e.g. "can0"
  uint32_t bitrate = 1000000;   ///< nominal (arbitration) bit/s
  uint32_t dbitrate = 5000000;  ///< CAN FD data-phase bit/s
};

/// One CANopen node.
struct NodeSpec {
  std::string name;  ///< joint name (URDF) or "imu"
  NodeKind kind = NodeKind::kValve;
  int bus = 0;       ///< index into CanMap::buses
  uint8_t node_id = 0;  ///< 1..127
};

/// One leg: its group id (leg command COB-ID 0x200 + group_id) and the nodes in slot order.
struct LegSpec {
  std::string name;
  int bus = 0;
  uint8_t group_id = 0;
  std::array<int, kValvesPerLeg> valve_nodes{};  ///< indices into CanMap::nodes, slots hip_yaw..knee
  int foot_node = -1;                             ///< index into CanMap::nodes
};

/// The whole map.
struct CanMap {
  uint8_t controller_node_id = 1;  ///< controller heartbeat 0x700 + id
  std::vector<BusSpec> buses;
  std::vector<NodeSpec> nodes;
  std::vector<LegSpec> legs;

  /// Index of the node with this name, or -1.
  int find_node(const std::string& name) const;
  /// Index of the bus with this name, or -1.
  int find_bus(const std::string& name) const;
};

/// Loads and validates a CAN map YAML file; throws with file, key and expectation on error.
CanMap load_can_map(const std::string& path);

/// Per-bus URI from a base URI: "virtual:NAME[?q]" -> "virtual:NAME-<bus>[?q]" (bitrate and
/// dbitrate from the map appended unless q sets them); "socketcan" -> "socketcan:<iface>" (the
/// map's interface); "socketcan:IF0,IF1,..." -> "socketcan:IF<bus>" (one name per bus of the map,
/// e.g. vcan0,vcan1,vcan2 for a loopback test; another count throws).
/// Anything else is returned unchanged when the map has one bus, else throws.
std::string bus_uri(const std::string& base_uri, const CanMap& map, int bus);

}  // namespace strider::protocol
