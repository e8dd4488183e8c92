#pragma once
// CiA 408 (fluid power / proportional valves) style device control and status words
// as used by the strider valve nodes and, with the same bits, the foot motors.
// Bits 0..3 follow CiA 408's device control word (D, H, M, R); the status word
// mirrors them and adds ready / fault / warning bits and the device state.
#include <cstdint>

namespace strider::protocol::cia408 {

// ---- control word (controller -> node) ----
inline constexpr uint16_t kCtlDisable = 1u << 0;     ///< D: 0 = disabled (spool at fail-safe), 1 = enable
inline constexpr uint16_t kCtlHold = 1u << 1;        ///< H: 1 = leave HOLD (hold set-point otherwise)
inline constexpr uint16_t kCtlDeviceMode = 1u << 2;  ///< M: 1 = DEVICE MODE ACTIVE (follow set-point)
inline constexpr uint16_t kCtlResetFault = 1u << 3;  ///< R: rising edge resets a fault

/// Control word for "follow the set-point" (D, H, M set).
inline constexpr uint16_t kCtlActive = kCtlDisable | kCtlHold | kCtlDeviceMode;

// ---- status word (node -> controller) ----
inline constexpr uint16_t kStsDisable = 1u << 0;       ///< D echo
inline constexpr uint16_t kStsHold = 1u << 1;          ///< H echo
inline constexpr uint16_t kStsDeviceMode = 1u << 2;    ///< M echo
inline constexpr uint16_t kStsReady = 1u << 3;         ///< R: ready (supply pressure ok, no fault)
inline constexpr uint16_t kStsFault = 1u << 4;         ///< a fault is latched (EMCY sent)
inline constexpr uint16_t kStsWarning = 1u << 5;       ///< warning (e.g. pressure sensor near range end)
inline constexpr uint16_t kStsHeartbeatLost = 1u << 6; ///< controller heartbeat timed out: fail-safe spool
inline constexpr uint16_t kStsStateShift = 8;          ///< bits 8..11: DeviceState
inline constexpr uint16_t kStsStateMask = 0x0F00;

/// CiA 408 device state machine states (status word bits 8..11).
enum class DeviceState : uint8_t {
  kNotReady = 0, kInit = 1, kDisabled = 2, kHold = 3, kDeviceModeActive = 4,
  kFaultReaction = 5, kFaultHold = 6, kFaultDisabled = 7
};

constexpr DeviceState state_of(uint16_t status_word) {
  return static_cast<DeviceState>((status_word & kStsStateMask) >> kStsStateShift);
}
constexpr uint16_t with_state(uint16_t status_word, DeviceState s) {
  return static_cast<uint16_t>((status_word & ~kStsStateMask) | (static_cast<uint16_t>(s) << kStsStateShift));
}

}  // namespace strider::protocol::cia408
