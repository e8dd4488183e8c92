#include "drivers/protocol/frame_table.h"

#include <array>
#include <numbers>

namespace strider::protocol {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFrac = 1.0 / 32767.0;  // int16 full scale = 1.0 (spool fraction, quaternion)
using T = FieldType;

constexpr FieldSpec kSyncFields[] = {
    {"sync_counter", 0, T::kU8, 1, 0, kCounterMin, kCounterMax, "1"},
};
constexpr FieldSpec kNmtFields[] = {
    {"nmt_command", 0, T::kU8, 1, 0, 1, 130, "1"},  // 1 start, 2 stop, 128 pre-op, 129 reset node, 130 reset comm
    {"nmt_node", 1, T::kU8, 1, 0, 0, 127, "1"},     // 0 = all nodes
};
constexpr FieldSpec kEmcyFields[] = {
    {"emcy_error_code", 0, T::kU16, 1, 0, 0, 65535, "1"},  // CiA 301 error code (0x0000 = error reset)
    {"emcy_error_register", 2, T::kU8, 1, 0, 0, 255, "1"}, // CiA 301 object 0x1001
    {"emcy_fault_code", 3, T::kU8, 1, 0, 0, 255, "1"},     // strider fault code (docs/can-protocol.md)
};
constexpr FieldSpec kHeartbeatFields[] = {
    {"nmt_state", 0, T::kU8, 1, 0, 0, 127, "1"},  // 0 boot-up, 4 stopped, 5 operational, 127 pre-operational
};

// Valve slot: spool set-point (fraction of rated opening, -1..1), desired joint torque (Nm,
// the plant's ideal actuator applies it; logged), CiA 408 control word.
#define STRIDER_VALVE_SLOT(J, base)                                            \
  {J "_spool", (base), T::kI16, kFrac, 0, -1.0, 1.0, "1"},                     \
  {J "_tau_des", (base) + 2, T::kI16, 0.02, 0, -650.0, 650.0, "Nm"},           \
  {J "_control", (base) + 4, T::kU16, 1, 0, 0, 65535, "1"}
constexpr FieldSpec kLegFields[] = {
    STRIDER_VALVE_SLOT("hip_yaw", 0),
    STRIDER_VALVE_SLOT("hip_roll", 6),
    STRIDER_VALVE_SLOT("hip_pitch", 12),
    STRIDER_VALVE_SLOT("knee", 18),
    {"foot_tau_cmd", 24, T::kI16, 0.001, 0, -30.0, 30.0, "Nm"},
    {"foot_control", 26, T::kU16, 1, 0, 0, 65535, "1"},
    {"cmd_counter", 28, T::kU8, 1, 0, kCounterMin, kCounterMax, "1"},
};
#undef STRIDER_VALVE_SLOT

constexpr FieldSpec kValveFields[] = {
    {"pos", 0, T::kI32, 1e-6, 0, -kPi, kPi, "rad"},
    {"vel", 4, T::kI16, 1e-3, 0, -30.0, 30.0, "rad/s"},
    {"p_A", 6, T::kU16, 500.0, -1e5, -1e5, 32e6, "Pa"},
    {"p_B", 8, T::kU16, 500.0, -1e5, -1e5, 32e6, "Pa"},
    {"status", 10, T::kU16, 1, 0, 0, 65535, "1"},
    {"spool_actual", 12, T::kI16, kFrac, 0, -1.0, 1.0, "1"},
    {"counter", 14, T::kU8, 1, 0, kCounterMin, kCounterMax, "1"},
};
constexpr FieldSpec kFootFields[] = {
    {"pos", 0, T::kI32, 1e-6, 0, -kPi, kPi, "rad"},
    {"vel", 4, T::kI16, 1e-3, 0, -30.0, 30.0, "rad/s"},
    {"tau", 6, T::kI16, 1e-3, 0, -30.0, 30.0, "Nm"},
    {"status", 8, T::kU16, 1, 0, 0, 65535, "1"},
    {"counter", 10, T::kU8, 1, 0, kCounterMin, kCounterMax, "1"},
};
constexpr FieldSpec kImuFields[] = {
    {"q_w", 0, T::kI16, kFrac, 0, -1.0, 1.0, "1"},
    {"q_x", 2, T::kI16, kFrac, 0, -1.0, 1.0, "1"},
    {"q_y", 4, T::kI16, kFrac, 0, -1.0, 1.0, "1"},
    {"q_z", 6, T::kI16, kFrac, 0, -1.0, 1.0, "1"},
    {"w_x", 8, T::kI16, 1e-3, 0, -32.0, 32.0, "rad/s"},
    {"w_y", 10, T::kI16, 1e-3, 0, -32.0, 32.0, "rad/s"},
    {"w_z", 12, T::kI16, 1e-3, 0, -32.0, 32.0, "rad/s"},
    {"a_x", 14, T::kI16, 5e-3, 0, -160.0, 160.0, "m/s^2"},
    {"a_y", 16, T::kI16, 5e-3, 0, -160.0, 160.0, "m/s^2"},
    {"a_z", 18, T::kI16, 5e-3, 0, -160.0, 160.0, "m/s^2"},
    {"status", 20, T::kU16, 1, 0, 0, 65535, "1"},
    {"counter", 22, T::kU8, 1, 0, kCounterMin, kCounterMax, "1"},
};

using D = Direction;
using A = Addressing;
constexpr std::array<FrameSpec, kFrameKindCount> kTable = {{
    {FrameKind::kNmt, "NMT", 0x000, A::kFixed, D::kControllerToNode, false, 2, 100000, false, kNmtFields},
    {FrameKind::kSync, "SYNC", 0x080, A::kFixed, D::kControllerToNode, false, 1, 1000, true, kSyncFields},
    {FrameKind::kEmcy, "EMCY", 0x080, A::kPerNode, D::kNodeToController, false, 8, 100000, false, kEmcyFields},
    {FrameKind::kLegCommand, "LEG_CMD", 0x200, A::kPerGroup, D::kControllerToNode, true, 32, 1000, true, kLegFields},
    {FrameKind::kValveFeedback, "VALVE_FB", 0x180, A::kPerNode, D::kNodeToController, true, 16, 1000, true, kValveFields},
    {FrameKind::kFootFeedback, "FOOT_FB", 0x180, A::kPerNode, D::kNodeToController, true, 12, 1000, true, kFootFields},
    {FrameKind::kImuFeedback, "IMU_FB", 0x180, A::kPerNode, D::kNodeToController, true, 24, 1000, true, kImuFields},
    {FrameKind::kHeartbeat, "HEARTBEAT", 0x700, A::kPerNode, D::kNodeToController, false, 1, 20000, true, kHeartbeatFields},
}};

// The table is indexed by FrameKind and field indices must match the field enums.
constexpr bool table_consistent() {
  for (int i = 0; i < kFrameKindCount; ++i)
    if (static_cast<int>(kTable[i].kind) != i) return false;
  return std::size(kSyncFields) == sync_field::kCount && std::size(kNmtFields) == nmt_field::kCount &&
         std::size(kEmcyFields) == emcy_field::kCount && std::size(kHeartbeatFields) == heartbeat_field::kCount &&
         std::size(kLegFields) == leg_field::kCount && std::size(kValveFields) == valve_field::kCount &&
         std::size(kFootFields) == foot_field::kCount && std::size(kImuFields) == imu_field::kCount;
}
static_assert(table_consistent(), "frame table order or field enums out of sync");

}  // namespace

std::span<const FrameSpec> frame_table() { return kTable; }

const FrameSpec& frame_spec(FrameKind kind) { return kTable[static_cast<int>(kind)]; }

}  // namespace strider::protocol
