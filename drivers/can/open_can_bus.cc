#include "drivers/can/open_can_bus.h"

#include <stdexcept>

#include "drivers/can/can_uri.h"
#include "drivers/can/socketcan/socketcan_bus.h"
#include "drivers/can/virtual/virtual_can_bus.h"

namespace strider::can {

std::unique_ptr<CanBus> open_can_bus(const std::string& uri) {
  const CanUri u = parse_can_uri(uri);
  if (u.scheme == "socketcan") return std::make_unique<SocketCanBus>(u);
  if (u.scheme == "virtual") return std::make_unique<VirtualCanBus>(u);
  throw std::invalid_argument("CAN bus URI '" + uri + "': unknown scheme '" + u.scheme +
                              "' (expected socketcan:IFACE or virtual:NAME[?key=value&...])");
}

}  // namespace strider::can
