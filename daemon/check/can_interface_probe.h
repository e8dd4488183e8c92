#pragma once
// State of the CAN interfaces striderd will open, for `striderd --check`: for each bus of the
// CAN map, the URI the daemon derives from the config's base bus (protocol::bus_uri). A
// SocketCAN interface must exist, be a CAN device, be up, carry CAN FD frames (MTU 72) and,
// for a real controller, run the map's bitrate and data bitrate in error-active state
// (rtnetlink IFLA_CAN_*); a vcan has no bit timing. A virtual: URI is the userspace bus.
// Set-up code.
#include <cstdint>
#include <string>

#include "daemon/check/check_report.h"

namespace strider::daemon::check {

/// What the kernel says about one network interface (sysfs + rtnetlink).
struct CanLinkInfo {
  bool present = false;
  int arp_type = -1;               ///< /sys/class/net/IF/type; 280 = ARPHRD_CAN
  bool up = false;                 ///< IFF_UP
  std::string operstate;           ///< up, down, unknown (vcan), ...
  int mtu = 0;                     ///< 72 = CAN FD, 16 = classic CAN
  std::string kind;                ///< IFLA_INFO_KIND: can, vcan, ...
  std::uint32_t bitrate = 0;       ///< IFLA_CAN_BITTIMING, bit/s (0 = none, e.g. vcan)
  std::uint32_t dbitrate = 0;      ///< IFLA_CAN_DATA_BITTIMING, bit/s
  std::string can_state;           ///< IFLA_CAN_STATE: error-active, error-warning, error-passive, bus-off, ...
};

/// Reads /sys/class/net/IFACE and asks rtnetlink for the link's CAN details.
CanLinkInfo read_can_link(const std::string& iface);

/// The item "can:<bus name>" for `uri` (virtual:... or socketcan:IFACE[?...]) at the map's
/// bitrate / dbitrate. `link` is consulted for socketcan URIs only.
CheckItem judge_can_bus(const std::string& bus_name, const std::string& uri, std::uint32_t bitrate,
                        std::uint32_t dbitrate, const CanLinkInfo& link);

}  // namespace strider::daemon::check
