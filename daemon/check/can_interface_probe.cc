#include "daemon/check/can_interface_probe.h"

#include <linux/can/netlink.h>
#include <linux/if.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

namespace strider::daemon::check {
namespace {

std::string sysfs(const std::string& iface, const char* file, bool* ok = nullptr) {
  std::ifstream in("/sys/class/net/" + iface + "/" + file);
  if (ok) *ok = static_cast<bool>(in);
  std::string s;
  std::getline(in, s);
  return s;
}

const char* can_state_name(std::uint32_t s) {
  switch (s) {
    case CAN_STATE_ERROR_ACTIVE: return "error-active";
    case CAN_STATE_ERROR_WARNING: return "error-warning";
    case CAN_STATE_ERROR_PASSIVE: return "error-passive";
    case CAN_STATE_BUS_OFF: return "bus-off";
    case CAN_STATE_STOPPED: return "stopped";
    case CAN_STATE_SLEEPING: return "sleeping";
    default: return "unknown";
  }
}

// Walks the attributes in [data, data + len) calling f(type, payload, payload_len).
template <class F>
void for_each_attr(const unsigned char* data, int len, F f) {
  while (len >= static_cast<int>(sizeof(rtattr))) {
    const auto* a = reinterpret_cast<const rtattr*>(data);
    if (a->rta_len < sizeof(rtattr) || static_cast<int>(a->rta_len) > len) return;
    f(a->rta_type & NLA_TYPE_MASK, data + RTA_LENGTH(0), static_cast<int>(a->rta_len - RTA_LENGTH(0)));
    const int step = static_cast<int>(RTA_ALIGN(a->rta_len));
    data += step;
    len -= step;
  }
}

// RTM_GETLINK for `iface`: kind and the CAN attributes (IFLA_LINKINFO / IFLA_INFO_DATA).
void netlink_can_details(const std::string& iface, CanLinkInfo& info) {
  const int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) return;
  struct {
    nlmsghdr nh;
    ifinfomsg ifi;
    unsigned char attrs[64];
  } req{};
  req.nh.nlmsg_type = RTM_GETLINK;
  req.nh.nlmsg_flags = NLM_F_REQUEST;
  req.nh.nlmsg_seq = 1;
  req.ifi.ifi_family = AF_UNSPEC;
  auto* name = reinterpret_cast<rtattr*>(req.attrs);
  const std::size_t n = std::min<std::size_t>(iface.size(), IFNAMSIZ - 1);
  name->rta_type = IFLA_IFNAME;
  name->rta_len = static_cast<unsigned short>(RTA_LENGTH(n + 1));
  std::memcpy(RTA_DATA(name), iface.data(), n);
  req.nh.nlmsg_len = static_cast<std::uint32_t>(NLMSG_LENGTH(sizeof(ifinfomsg)) + RTA_ALIGN(name->rta_len));
  unsigned char buf[16384];
  if (send(fd, &req, req.nh.nlmsg_len, 0) < 0) {
    close(fd);
    return;
  }
  const ssize_t got = recv(fd, buf, sizeof buf, 0);
  close(fd);
  if (got < static_cast<ssize_t>(sizeof(nlmsghdr))) return;
  const auto* nh = reinterpret_cast<const nlmsghdr*>(buf);
  if (nh->nlmsg_type != RTM_NEWLINK || nh->nlmsg_len > static_cast<std::uint32_t>(got)) return;
  const auto* attrs = buf + NLMSG_LENGTH(sizeof(ifinfomsg));
  const int attrs_len = static_cast<int>(nh->nlmsg_len - NLMSG_LENGTH(sizeof(ifinfomsg)));
  for_each_attr(attrs, attrs_len, [&](int type, const unsigned char* p, int len) {
    if (type != IFLA_LINKINFO) return;
    for_each_attr(p, len, [&](int t2, const unsigned char* p2, int len2) {
      if (t2 == IFLA_INFO_KIND) info.kind.assign(reinterpret_cast<const char*>(p2), strnlen(reinterpret_cast<const char*>(p2), len2));
      if (t2 != IFLA_INFO_DATA) return;
      for_each_attr(p2, len2, [&](int t3, const unsigned char* p3, int len3) {
        can_bittiming bt{};
        if ((t3 == IFLA_CAN_BITTIMING || t3 == IFLA_CAN_DATA_BITTIMING) && len3 >= static_cast<int>(sizeof bt)) {
          std::memcpy(&bt, p3, sizeof bt);
          (t3 == IFLA_CAN_BITTIMING ? info.bitrate : info.dbitrate) = bt.bitrate;
        }
        if (t3 == IFLA_CAN_STATE && len3 >= 4) {
          std::uint32_t s = 0;
          std::memcpy(&s, p3, 4);
          info.can_state = can_state_name(s);
        }
      });
    });
  });
}

}  // namespace

CanLinkInfo read_can_link(const std::string& iface) {
  CanLinkInfo info;
  bool ok = false;
  const std::string type = sysfs(iface, "type", &ok);
  if (!ok) return info;
  info.present = true;
  info.arp_type = std::atoi(type.c_str());
  info.up = (std::strtoul(sysfs(iface, "flags").c_str(), nullptr, 16) & IFF_UP) != 0;
  info.operstate = sysfs(iface, "operstate");
  info.mtu = std::atoi(sysfs(iface, "mtu").c_str());
  netlink_can_details(iface, info);
  return info;
}

CheckItem judge_can_bus(const std::string& bus_name, const std::string& uri, std::uint32_t bitrate,
                        std::uint32_t dbitrate, const CanLinkInfo& link) {
  CheckItem it{"can:" + bus_name, Status::kPass, true, "", "\"uri\": " + json_string(uri)};
  if (uri.rfind("virtual:", 0) == 0) {
    it.reason = uri + ": the userspace virtual bus (this host only, no kernel interface; strider-plant is the robot)";
    return it;
  }
  if (uri.rfind("socketcan:", 0) != 0) {
    it.status = Status::kFail;
    it.reason = uri + ": not a bus URI (expected socketcan:IFACE or virtual:NAME)";
    return it;
  }
  std::string iface = uri.substr(10);
  iface = iface.substr(0, iface.find('?'));
  it.detail += ", \"interface\": " + json_string(iface) + ", \"present\": " + (link.present ? "true" : "false") +
               ", \"up\": " + (link.up ? "true" : "false") + ", \"operstate\": " + json_string(link.operstate) +
               ", \"mtu\": " + std::to_string(link.mtu) + ", \"kind\": " + json_string(link.kind) +
               ", \"bitrate\": " + std::to_string(link.bitrate) + ", \"dbitrate\": " + std::to_string(link.dbitrate) +
               ", \"can_state\": " + json_string(link.can_state);
  const std::string want = std::to_string(bitrate / 1000) + " kbit/s, FD data " + std::to_string(dbitrate / 1000) + " kbit/s";
  const std::string fix = ": systemctl start strider-can@" + iface + " (" + want + ")";
  it.status = Status::kFail;
  if (!link.present) it.reason = iface + " not present" + fix;
  else if (link.arp_type != 280) it.reason = iface + " is not a CAN interface (type " + std::to_string(link.arp_type) + ")";
  else if (!link.up) it.reason = iface + " is down" + fix;
  else if (link.mtu != 72) it.reason = iface + " has MTU " + std::to_string(link.mtu) + ", not CAN FD (72)" + fix;
  else if (link.kind == "vcan") {
    it.status = Status::kPass;
    it.reason = iface + ": vcan (kernel virtual CAN: up, FD, no bit timing), a workstation loopback test";
  } else if (link.bitrate != bitrate || link.dbitrate != dbitrate) {
    it.reason = iface + " runs " + std::to_string(link.bitrate / 1000) + " kbit/s, FD data " +
                std::to_string(link.dbitrate / 1000) + " kbit/s, the CAN map wants " + want + fix;
  } else if (!link.can_state.empty() && link.can_state != "error-active") {
    it.reason = iface + " is " + link.can_state + ": check wiring and termination (docs/deployment.md)";
  } else {
    it.status = Status::kPass;
    it.reason = iface + ": up, " + want + (link.can_state.empty() ? "" : ", " + link.can_state);
  }
  return it;
}

}  // namespace strider::daemon::check
