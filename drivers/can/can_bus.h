#pragma once
// CanBus: the one interface striderd, the plant and the tools use for a CAN / CAN FD bus.
// Backends are chosen by URI (open_can_bus.h): "socketcan:IFACE" (kernel raw socket) and
// "virtual:NAME[?options]" (userspace bus on this host, docs/can-protocol.md).
// send / receive / poll / status are real-time safe: no allocation, no lock, no throw;
// they return CanStatus. Filter and option setters are set-up calls.
#include <cstdint>
#include <span>
#include <string>

#include "drivers/can/can_frame.h"

namespace strider::can {

/// Result of a bus operation.
enum class CanStatus : uint8_t {
  kOk = 0,
  kTimeout,       ///< receive: nothing arrived before the timeout (timeout 0: nothing pending)
  kNoBuffer,      ///< send: transmit queue full (ENOBUFS / EAGAIN); frame dropped and counted
  kBusOff,        ///< send refused: controller is bus-off
  kInvalidFrame,  ///< frame length or FD use not allowed on this bus
  kDisconnected,  ///< backend lost (interface down, virtual hub gone and not yet back)
  kIoError        ///< any other OS error (counted)
};
const char* to_string(CanStatus s);

/// SocketCAN-style acceptance filter: a frame passes if (id & mask) == (filter.id & mask),
/// ids including CAN_EFF_FLAG / CAN_RTR_FLAG bits as in struct can_filter; inverted negates.
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;
  bool inverted = false;
};

/// True if frame can_id passes any of the filters (an empty list passes nothing, like SocketCAN).
bool passes_filters(uint32_t can_id, std::span<const CanFilter> filters);

/// Fault confinement state (ISO 11898-1).
enum class BusState : uint8_t { kErrorActive, kErrorWarning, kErrorPassive, kBusOff };

/// Counters since open; monotonic.
struct CanCounters {
  uint64_t tx_frames = 0;       ///< frames accepted for transmission
  uint64_t rx_frames = 0;       ///< data frames delivered to the caller
  uint64_t tx_no_buffer = 0;    ///< frames dropped for a full transmit queue (ENOBUFS)
  uint64_t rx_overflow = 0;     ///< frames lost because this node read too slowly
  uint64_t error_frames = 0;    ///< error frames seen (delivered or not)
  uint64_t bus_off_events = 0;  ///< transitions into bus-off
  uint64_t io_errors = 0;       ///< other OS errors
};

/// Status snapshot.
struct CanBusStatus {
  BusState state = BusState::kErrorActive;
  bool connected = true;
  CanCounters counters;
};

/// A node on one CAN bus.
class CanBus {
 public:
  virtual ~CanBus() = default;

  /// Queues one frame for transmission; never blocks. Real-time safe.
  virtual CanStatus send(const CanFrame& frame) = 0;
  /// Queues frames[0..n) in order, each as send(frames[i]) would, never blocking; status[i]
  /// receives frame i's result (status.size() >= frames.size()). Returns the number accepted.
  /// Default: a loop over send(); the virtual bus hands them to its hub in one message
  /// (docs/can-protocol.md). Real-time safe.
  virtual std::size_t send_batch(std::span<const CanFrame> frames, std::span<CanStatus> status);
  /// Waits up to timeout_ns (0: just poll) for the next frame passing the filters; error frames
  /// are delivered only if enabled by set_error_mask. Real-time safe (blocking only in poll(2)).
  virtual CanStatus receive(CanFrame& out, int64_t timeout_ns) = 0;
  /// Non-blocking receive. Real-time safe.
  CanStatus poll(CanFrame& out) { return receive(out, 0); }
  /// Status and counters. Real-time safe.
  virtual CanBusStatus status() const = 0;

  /// Replaces the acceptance filters (default: one filter passing everything). Set-up.
  virtual CanStatus set_filters(std::span<const CanFilter> filters) = 0;
  /// Error classes (CAN_ERR_* of <linux/can/error.h>) delivered as error frames; default 0. Set-up.
  virtual CanStatus set_error_mask(uint32_t can_err_mask) = 0;
  /// Receive own transmitted frames too (CAN_RAW_RECV_OWN_MSGS); default off. Set-up.
  virtual CanStatus set_receive_own(bool on) = 0;

  /// Bus name used in candump logs (interface name or virtual bus name).
  virtual const std::string& name() const = 0;
  /// True if CAN FD frames may be sent.
  virtual bool fd_enabled() const = 0;
  /// File descriptor that becomes readable when receive() may return a frame (for poll loops).
  /// Virtual bus: frames that arrived during a set-up call are held back; poll() once after
  /// set-up before relying on this descriptor's readiness.
  virtual int native_handle() const = 0;
};

}  // namespace strider::can
