#pragma once
// Messages between virtual-bus nodes and their hub process over an abstract-namespace
// AF_UNIX SOCK_SEQPACKET socket "\0strider-vcan/<name>". One message per packet: a fixed-size
// Msg (control, single frame), or a Batch of 1..kMaxBatchFrames frames (its size says how many).
// Both start with the Type, so a reader dispatches on the first two bytes.
#include <linux/can.h>
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/can/virtual/fault_rule.h"

namespace strider::can::wire {

enum class Type : uint16_t {
  // node -> hub
  kHello = 1,    ///< pid, flags (kFlagOwn), bus settings if has_bus
  kTx,           ///< frame to transmit
  kSetOwn,       ///< on: receive own frames
  kSetBus,       ///< bitrate, dbitrate, txqueue, seed (values < 0 unchanged)
  kSetRule,      ///< rule slot, rule
  kSetBusOff,    ///< target_pid (0 = sender), on
  kTxBatch,      ///< Batch: frames to transmit, in order (as that many kTx)
  // hub -> node
  kWelcome = 100,  ///< hub pid in pid
  kRx,             ///< delivered frame; flags kFlagEcho if own frame
  kTxDropped,      ///< a frame of this node was dropped (queue full or bus-off)
  kError,          ///< error frame for this node (CAN_ERR_FLAG frame)
  kBusOn,          ///< node left bus-off
  kAck,            ///< a kSet* message was applied
  kRxBatch         ///< Batch: frames delivered to this node, in bus order
};

inline constexpr uint8_t kFlagOwn = 1;   ///< hello: receive own frames
inline constexpr uint8_t kFlagEcho = 2;  ///< rx: this is the receiver's own frame

struct BusSettings {
  double bitrate = -1;   ///< nominal bit/s; 0 disables timing emulation
  double dbitrate = -1;  ///< FD data bit/s
  int32_t txqueue = -1;  ///< per-node transmit queue length in frames
  int64_t seed = -1;     ///< fault RNG seed
};

struct Msg {
  Type type = Type::kTx;
  uint8_t fd = 0;
  uint8_t flags = 0;
  int32_t pid = 0;
  int64_t t_ns = 0;          ///< kRx: delivery time CLOCK_REALTIME ns
  uint64_t tx_dropped = 0;   ///< hub -> node: totals for this node
  uint64_t rx_dropped = 0;
  canfd_frame frame{};
  BusSettings bus{};
  VirtualFaultRule rule{};
  int32_t slot = 0;
  int32_t target_pid = 0;
  uint8_t on = 0;
};

/// Frames per Batch packet: a leg bus's whole cycle (SYNC, 5 TPDOs, command) fits several times.
inline constexpr int kMaxBatchFrames = 32;

struct BatchFrame {
  canfd_frame frame{};
  uint8_t fd = 0;
  uint8_t flags = 0;   ///< kRxBatch: kFlagEcho if the receiver's own frame
  int64_t t_ns = 0;    ///< kRxBatch: delivery time CLOCK_REALTIME ns
};

/// Several frames in one packet; only the first `count` entries are sent (bytes()).
struct Batch {
  Type type = Type::kTxBatch;
  uint16_t count = 0;
  uint64_t tx_dropped = 0;  ///< hub -> node: totals for this node
  uint64_t rx_dropped = 0;
  BatchFrame frames[kMaxBatchFrames];

  std::size_t bytes() const { return offsetof(Batch, frames) + count * sizeof(BatchFrame); }
  /// Entries in a received packet of `len` bytes, or -1 if len is not a whole Batch.
  static int count_for(std::size_t len) {
    const std::size_t head = offsetof(Batch, frames);
    if (len <= head || (len - head) % sizeof(BatchFrame) != 0) return -1;
    const std::size_t n = (len - head) / sizeof(BatchFrame);
    return n <= static_cast<std::size_t>(kMaxBatchFrames) ? static_cast<int>(n) : -1;
  }
};

/// Receive buffer for either message kind; read msg.type first (Msg and Batch both start
/// with it: a common initial sequence).
union Packet {
  Msg msg;
  Batch batch;
  Packet() : msg() {}
};

/// Abstract socket address bytes for bus `name` (leading NUL, no terminator); returns its length.
std::size_t socket_address(const std::string& name, void* sockaddr_un_out);

}  // namespace strider::can::wire
