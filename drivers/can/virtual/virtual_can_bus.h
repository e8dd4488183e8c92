#pragma once
// "virtual:NAME[?options]" backend: one node on a userspace CAN bus shared by processes
// on this host through a hub process (hub.h) on an abstract AF_UNIX socket (loopback only).
// URI options: bitrate, dbitrate (bit/s; bitrate=0 disables timing emulation), txqueue
// (frames), seed, drop, corrupt (probabilities), delay_us (bus-wide fault rule 0), own
// (receive own frames), silent (this node transmits nothing), busoff (start bus-off),
// fd (allow CAN FD, default 1), linger_ms (hub lifetime without nodes).
// Bus and fault options in a URI are applied to the hub at open (last opener wins).
#include <sys/types.h>

#include <array>
#include <string>
#include <vector>

#include "drivers/can/can_bus.h"
#include "drivers/can/can_uri.h"
#include "drivers/can/virtual/fault_rule.h"
#include "drivers/can/virtual/wire.h"

namespace strider::can {

class VirtualCanBus final : public CanBus {
 public:
  /// Connects (starting the hub if none runs); throws std::runtime_error naming the URI on failure.
  explicit VirtualCanBus(const CanUri& uri);
  ~VirtualCanBus() override;
  VirtualCanBus(const VirtualCanBus&) = delete;
  VirtualCanBus& operator=(const VirtualCanBus&) = delete;

  CanStatus send(const CanFrame& frame) override;
  /// Up to wire::kMaxBatchFrames frames per hub message (fewer context switches than send()).
  std::size_t send_batch(std::span<const CanFrame> frames, std::span<CanStatus> status) override;
  CanStatus receive(CanFrame& out, int64_t timeout_ns) override;
  CanBusStatus status() const override;
  CanStatus set_filters(std::span<const CanFilter> filters) override;
  CanStatus set_error_mask(uint32_t can_err_mask) override;
  CanStatus set_receive_own(bool on) override;
  const std::string& name() const override { return name_; }
  bool fd_enabled() const override { return fd_; }
  /// Readable when the hub sent a packet; frames of a batch packet already read are not
  /// signalled (as with set-up calls): receive until kTimeout before polling this descriptor.
  int native_handle() const override { return sock_; }

  // ---- fault injection and bus settings (set-up / test calls; wait for the hub's ack) ----
  /// Installs rule `slot` (0..7) on the hub.
  CanStatus set_fault_rule(int slot, const VirtualFaultRule& rule);
  /// Sets bitrate / dbitrate / txqueue / seed on the hub (negative values unchanged).
  CanStatus set_bus_settings(const wire::BusSettings& settings);
  /// Puts node `pid` (0: this node, kEveryOtherNode: every node but this one) into or out of bus-off.
  CanStatus set_bus_off(bool on, pid_t pid = 0);
  /// Process id of the hub serving this bus (0 if disconnected).
  pid_t hub_pid() const { return hub_pid_; }

 private:
  // Connects to (or starts) the hub, retrying for up to budget_ns; on failure the failed step
  // and its errno are in connect_step_ / connect_errno_ (no allocation: called from IO paths).
  bool connect_or_spawn(int64_t budget_ns);
  void set_connect_error(const char* step, int err) {
    connect_step_ = step;
    connect_errno_ = err;
  }
  bool try_reconnect();
  CanStatus send_msg(const wire::Msg& m) { return send_packet(&m, sizeof(m)); }
  CanStatus send_packet(const void* data, std::size_t bytes);
  // Sends tx_batch_ (its entries are frames[index[k]]) and records each frame's status.
  void send_tx_batch(const std::size_t* index, std::span<CanStatus> status, std::size_t& accepted);
  CanStatus wait_ack(int64_t timeout_ns);
  // Reads one hub message (waiting up to timeout_ns); returns kOk with a frame in out,
  // kTimeout, or kDisconnected. Control messages are consumed; acks counted.
  CanStatus read_one(CanFrame& out, int64_t timeout_ns, bool* got_frame);
  void on_disconnect();

  CanUri uri_;
  std::string name_;
  bool fd_ = true;
  bool own_ = false;
  bool silent_ = false;
  int sock_ = -1;
  pid_t hub_pid_ = 0;
  uint32_t err_mask_ = 0;
  std::array<CanFilter, 64> filters_{};
  std::size_t n_filters_ = 1;
  // The frames of the last kRxBatch packet not yet handed out (the hub sends a node every
  // frame of one of its wakeups in one packet), and the batch being sent.
  wire::Packet rx_packet_{};
  int rx_next_ = 0;
  wire::Batch tx_batch_{};
  // Frames that arrived while a set-up call waited for its ack.
  std::array<CanFrame, 256> stash_{};
  std::size_t stash_head_ = 0, stash_count_ = 0;
  uint64_t acks_ = 0;
  bool bus_off_ = false;
  bool connected_ = false;
  int64_t last_reconnect_ns_ = 0;
  const char* connect_step_ = "";
  int connect_errno_ = 0;
  CanCounters counters_{};
  uint64_t local_no_buffer_ = 0;
  uint64_t hub_tx_dropped_ = 0, hub_rx_dropped_ = 0;
  uint64_t base_tx_dropped_ = 0, base_rx_dropped_ = 0;  // totals of earlier hub sessions
};

}  // namespace strider::can
