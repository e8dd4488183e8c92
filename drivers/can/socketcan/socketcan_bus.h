#pragma once
// "socketcan:IFACE[?fd=1&own=0]" backend: a non-blocking CAN_RAW socket on a kernel CAN
// interface (can0 on the robot, vcan0 on a workstation). CAN FD via CAN_RAW_FD_FRAMES when
// fd=1 (default) and the interface's MTU allows it; kernel receive timestamps (SO_TIMESTAMPNS);
// error frames through CAN_RAW_ERR_FILTER (bus-off always tracked, delivered if enabled);
// ENOBUFS on send counted and returned as kNoBuffer, never fatal.
#include <array>
#include <string>

#include "drivers/can/can_bus.h"
#include "drivers/can/can_uri.h"

namespace strider::can {

class SocketCanBus final : public CanBus {
 public:
  /// Opens and binds the socket; throws std::runtime_error naming the URI and the failing call.
  explicit SocketCanBus(const CanUri& uri);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  CanStatus send(const CanFrame& frame) override;
  CanStatus receive(CanFrame& out, int64_t timeout_ns) override;
  CanBusStatus status() const override;
  CanStatus set_filters(std::span<const CanFilter> filters) override;
  CanStatus set_error_mask(uint32_t can_err_mask) override;
  CanStatus set_receive_own(bool on) override;
  const std::string& name() const override { return name_; }
  bool fd_enabled() const override { return fd_; }
  int native_handle() const override { return sock_; }

 private:
  CanStatus read_one(CanFrame& out);
  CanStatus apply_error_filter();

  std::string name_;
  int sock_ = -1;
  bool fd_ = false;
  uint32_t user_err_mask_ = 0;
  bool bus_off_ = false;
  BusState state_ = BusState::kErrorActive;
  CanCounters counters_{};
};

}  // namespace strider::can
