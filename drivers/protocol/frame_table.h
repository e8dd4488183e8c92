#pragma once
// The strider CAN frame schedule as one table (docs/can-protocol.md). The codecs,
// the DBC file (config/can/strider.dbc) and the bus-load computation all derive
// from it. CANopen conventions (CiA 301 predefined connection set), little-endian
// payloads, physical = raw * scale + offset in SI units.
#include <cstdint>
#include <span>

namespace strider::protocol {

/// Kinds of frames on the strider buses.
enum class FrameKind : uint8_t {
  kNmt,           ///< 0x000, controller -> nodes, NMT module control
  kSync,          ///< 0x080, controller -> all, 1 kHz SYNC with CiA 301 counter
  kEmcy,          ///< 0x080 + node, node -> controller, emergency (event, inhibit 100 ms)
  kLegCommand,    ///< 0x200 + leg group id, controller -> leg nodes, multicast RPDO1 (FD 32 B)
  kValveFeedback, ///< 0x180 + node, valve node TPDO1 (FD 16 B)
  kFootFeedback,  ///< 0x180 + node, foot-pitch motor TPDO1 (FD 12 B)
  kImuFeedback,   ///< 0x180 + node, IMU TPDO1 (FD 24 B)
  kHeartbeat,     ///< 0x700 + node, every node and the controller, 50 Hz
  kCount
};
inline constexpr int kFrameKindCount = static_cast<int>(FrameKind::kCount);

/// Who sends a frame.
enum class Direction : uint8_t { kControllerToNode, kNodeToController };

/// How the COB-ID is formed from the table's base ID.
enum class Addressing : uint8_t {
  kFixed,    ///< id = cob_base
  kPerNode,  ///< id = cob_base + node id (1..127)
  kPerGroup  ///< id = cob_base + leg group id (a node id no device uses)
};

/// Raw field encodings (little-endian).
enum class FieldType : uint8_t { kU8, kU16, kI16, kU32, kI32 };

/// One signal: physical = raw * scale + offset; a decoded physical value outside [min, max]
/// is rejected (CodecError::kOutOfRange); an encoded one is saturated to it.
struct FieldSpec {
  const char* name;   ///< DBC signal name
  uint8_t byte_offset;
  FieldType type;
  double scale;
  double offset;
  double min;         ///< physical range, SI
  double max;
  const char* unit;   ///< SI unit string ("rad", "rad/s", "Pa", "Nm", "m/s^2", "1")
};

/// One frame type of the schedule.
struct FrameSpec {
  FrameKind kind;
  const char* name;          ///< DBC message name prefix
  uint16_t cob_base;         ///< 11-bit base COB-ID
  Addressing addressing;
  Direction direction;
  bool fd;                   ///< CAN FD with bit-rate switch (data phase at dbitrate) vs classic
  uint8_t len;               ///< payload bytes (valid FD length if fd)
  uint32_t period_us;        ///< cyclic period; for event frames the worst-case minimum spacing
                             ///< (inhibit time) used for the bus-load budget
  bool cyclic;               ///< true: sent every period_us; false: event-driven
  std::span<const FieldSpec> fields;
};

/// Every frame type, indexed by FrameKind.
std::span<const FrameSpec> frame_table();

/// Spec of one frame kind.
const FrameSpec& frame_spec(FrameKind kind);

/// COB-ID of a frame kind for a node / group id (ignored for kFixed).
constexpr uint32_t cob_id(const FrameSpec& spec, uint8_t node_or_group) {
  return spec.addressing == Addressing::kFixed ? spec.cob_base : static_cast<uint32_t>(spec.cob_base + node_or_group);
}

// ---- field indices (positions in FrameSpec::fields) ---------------------------------
namespace sync_field { enum : int { kCounter, kCount }; }
namespace nmt_field { enum : int { kCommand, kNode, kCount }; }
namespace emcy_field { enum : int { kErrorCode, kErrorRegister, kFaultCode, kCount }; }
namespace heartbeat_field { enum : int { kState, kCount }; }
/// Leg command: 4 valve slots (hip_yaw, hip_roll, hip_pitch, knee) x {spool, tau, control}, then foot.
namespace leg_field {
enum : int { kSlotStride = 3, kSpool = 0, kTau = 1, kControl = 2, kFootTau = 12, kFootControl = 13, kCounter = 14, kCount };
}
namespace valve_field { enum : int { kPos, kVel, kPressureA, kPressureB, kStatus, kSpoolActual, kCounter, kCount }; }
namespace foot_field { enum : int { kPos, kVel, kTau, kStatus, kCounter, kCount }; }
namespace imu_field {
enum : int { kQw, kQx, kQy, kQz, kWx, kWy, kWz, kAx, kAy, kAz, kStatus, kCounter, kCount };
}

/// Valve joints per leg, in leg-command slot order (joint name = side prefix + this).
inline constexpr const char* kLegValveJoints[4] = {"hip_yaw", "hip_roll", "hip_pitch", "knee"};
inline constexpr int kValvesPerLeg = 4;

/// SYNC / PDO counter range (CiA 301 SYNC counter: 1..overflow value, here 240).
inline constexpr uint8_t kCounterMin = 1;
inline constexpr uint8_t kCounterMax = 240;

/// Next counter value after c (1..240 wrapping).
constexpr uint8_t next_counter(uint8_t c) { return c >= kCounterMax ? kCounterMin : static_cast<uint8_t>(c + 1); }

}  // namespace strider::protocol
