#include "drivers/can/can_bus.h"

namespace strider::can {

const char* to_string(CanStatus s) {
  switch (s) {
    case CanStatus::kOk: return "ok";
    case CanStatus::kTimeout: return "timeout";
    case CanStatus::kNoBuffer: return "no_buffer";
    case CanStatus::kBusOff: return "bus_off";
    case CanStatus::kInvalidFrame: return "invalid_frame";
    case CanStatus::kDisconnected: return "disconnected";
    case CanStatus::kIoError: return "io_error";
  }
  return "unknown";
}

std::size_t CanBus::send_batch(std::span<const CanFrame> frames, std::span<CanStatus> status) {
  std::size_t accepted = 0;
  for (std::size_t i = 0; i < frames.size() && i < status.size(); ++i) {
    status[i] = send(frames[i]);
    if (status[i] == CanStatus::kOk) ++accepted;
  }
  return accepted;
}

bool passes_filters(uint32_t can_id, std::span<const CanFilter> filters) {
  for (const CanFilter& f : filters) {
    const bool match = (can_id & f.mask) == (f.id & f.mask);
    if (match != f.inverted) return true;
  }
  return false;
}

}  // namespace strider::can
