#pragma once
// Factory: the backend named by a URI. Set-up code; throws std::invalid_argument for a
// malformed or unknown URI and std::runtime_error if the backend cannot open.
//   socketcan:IFACE[?fd=0|1&own=0|1]   kernel SocketCAN (can0, vcan0)
//   virtual:NAME[?bitrate=..&dbitrate=..&drop=..&corrupt=..&delay_us=..&silent=1&busoff=1&own=1&txqueue=..&seed=..]
#include <memory>
#include <string>

#include "drivers/can/can_bus.h"

namespace strider::can {

std::unique_ptr<CanBus> open_can_bus(const std::string& uri);

}  // namespace strider::can
