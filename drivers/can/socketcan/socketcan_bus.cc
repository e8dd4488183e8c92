#include "drivers/can/socketcan/socketcan_bus.h"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace strider::can {
namespace {

[[noreturn]] void fail(const CanUri& u, const std::string& call, int err) {
  throw std::runtime_error("CAN bus URI '" + u.text + "': " + call + " failed: " + std::strerror(err) +
                           (err == EAFNOSUPPORT ? " (this kernel has no CAN support; use virtual:NAME)" : ""));
}

// Error classes always requested from the kernel so that bus-off and controller state are tracked.
constexpr uint32_t kTrackedErrors = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED | CAN_ERR_TX_TIMEOUT;

}  // namespace

SocketCanBus::SocketCanBus(const CanUri& uri) : name_(uri.name) {
  uri.reject_unknown({"fd", "own"});
  sock_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (sock_ < 0) fail(uri, "socket(PF_CAN, SOCK_RAW, CAN_RAW)", errno);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, name_.c_str(), IFNAMSIZ - 1);
  if (::ioctl(sock_, SIOCGIFINDEX, &ifr) < 0) {
    const int e = errno;
    ::close(sock_);
    fail(uri, "ioctl(SIOCGIFINDEX, " + name_ + ")", e);
  }
  const int ifindex = ifr.ifr_ifindex;
  // FD only if asked and the interface carries FD frames (MTU CANFD_MTU).
  if (uri.flag("fd", true) && ::ioctl(sock_, SIOCGIFMTU, &ifr) == 0 && ifr.ifr_mtu == static_cast<int>(CANFD_MTU)) {
    const int on = 1;
    fd_ = ::setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on)) == 0;
  }
  const int on = 1;
  ::setsockopt(sock_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on));
  if (apply_error_filter() != CanStatus::kOk) fail(uri, "setsockopt(CAN_RAW_ERR_FILTER)", errno);
  if (set_receive_own(uri.flag("own", false)) != CanStatus::kOk) fail(uri, "setsockopt(CAN_RAW_RECV_OWN_MSGS)", errno);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(sock_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) < 0) {
    const int e = errno;
    ::close(sock_);
    fail(uri, "bind(" + name_ + ")", e);
  }
}

SocketCanBus::~SocketCanBus() {
  if (sock_ >= 0) ::close(sock_);
}

CanStatus SocketCanBus::apply_error_filter() {
  const can_err_mask_t mask = kTrackedErrors | user_err_mask_;
  return ::setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof(mask)) == 0 ? CanStatus::kOk
                                                                                         : CanStatus::kIoError;
}

CanStatus SocketCanBus::send(const CanFrame& frame) {
  if (!valid_payload_len(frame.fd, frame.raw.len) || (frame.fd && !fd_)) return CanStatus::kInvalidFrame;
  if (bus_off_) return CanStatus::kBusOff;
  const std::size_t size = frame.fd ? CANFD_MTU : CAN_MTU;  // can_frame is canfd_frame's prefix
  const ssize_t r = ::write(sock_, &frame.raw, size);
  if (r == static_cast<ssize_t>(size)) {
    ++counters_.tx_frames;
    return CanStatus::kOk;
  }
  if (r < 0 && (errno == ENOBUFS || errno == EAGAIN || errno == EWOULDBLOCK)) {
    ++counters_.tx_no_buffer;  // queue full (txqueuelen): drop, count, carry on
    return CanStatus::kNoBuffer;
  }
  if (r < 0 && (errno == ENETDOWN || errno == ENXIO || errno == ENODEV)) return CanStatus::kDisconnected;
  ++counters_.io_errors;
  return CanStatus::kIoError;
}

CanStatus SocketCanBus::read_one(CanFrame& out) {
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(uint32_t)) + 64];
  iovec iov{&out.raw, sizeof(out.raw)};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof(control);
  const ssize_t r = ::recvmsg(sock_, &msg, MSG_DONTWAIT);
  if (r < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return CanStatus::kTimeout;
    if (errno == ENETDOWN) return CanStatus::kDisconnected;
    ++counters_.io_errors;
    return CanStatus::kIoError;
  }
  if (r != static_cast<ssize_t>(CAN_MTU) && r != static_cast<ssize_t>(CANFD_MTU)) {
    ++counters_.io_errors;
    return CanStatus::kIoError;
  }
  out.fd = r == static_cast<ssize_t>(CANFD_MTU);
  if (!out.fd) out.raw.flags = 0;  // can_frame's __pad / len8_dlc are not FD flags
  out.timestamp_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof(ts));
      out.timestamp_ns = ts.tv_sec * 1000000000LL + ts.tv_nsec;
    }
  }
  if (out.timestamp_ns == 0) {
    timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    out.timestamp_ns = ts.tv_sec * 1000000000LL + ts.tv_nsec;
  }
  return CanStatus::kOk;
}

CanStatus SocketCanBus::receive(CanFrame& out, int64_t timeout_ns) {
  timespec start;
  clock_gettime(CLOCK_MONOTONIC, &start);
  const int64_t deadline = start.tv_sec * 1000000000LL + start.tv_nsec + (timeout_ns > 0 ? timeout_ns : 0);
  for (;;) {
    const CanStatus s = read_one(out);
    if (s == CanStatus::kOk) {
      if (!out.is_error()) {
        ++counters_.rx_frames;
        return s;
      }
      // Error frame: track the controller state, deliver only the classes the caller asked for.
      ++counters_.error_frames;
      const uint32_t cls = out.raw.can_id & CAN_ERR_MASK;
      if (cls & CAN_ERR_BUSOFF) {
        if (!bus_off_) ++counters_.bus_off_events;
        bus_off_ = true;
        state_ = BusState::kBusOff;
      }
      if (cls & CAN_ERR_RESTARTED) {
        bus_off_ = false;
        state_ = BusState::kErrorActive;
      }
      if ((cls & CAN_ERR_CRTL) && out.raw.len > 1) {
        const uint8_t c = out.raw.data[1];
        if (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) state_ = BusState::kErrorPassive;
        else if (c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) state_ = BusState::kErrorWarning;
        else if (c & CAN_ERR_CRTL_ACTIVE) state_ = BusState::kErrorActive;
      }
      if (cls & user_err_mask_) return s;
      continue;
    }
    if (s != CanStatus::kTimeout) return s;
    timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    const int64_t left = deadline - (now.tv_sec * 1000000000LL + now.tv_nsec);
    if (left <= 0) return CanStatus::kTimeout;
    pollfd p{sock_, POLLIN, 0};
    timespec ts{static_cast<time_t>(left / 1000000000LL), static_cast<long>(left % 1000000000LL)};
    if (::ppoll(&p, 1, &ts, nullptr) == 0) return CanStatus::kTimeout;
  }
}

CanBusStatus SocketCanBus::status() const {
  CanBusStatus st;
  st.state = state_;
  st.connected = sock_ >= 0;
  st.counters = counters_;
  return st;
}

CanStatus SocketCanBus::set_filters(std::span<const CanFilter> filters) {
  std::array<can_filter, 64> kf{};
  if (filters.size() > kf.size()) return CanStatus::kInvalidFrame;
  for (std::size_t i = 0; i < filters.size(); ++i) {
    kf[i].can_id = filters[i].id | (filters[i].inverted ? CAN_INV_FILTER : 0);
    kf[i].can_mask = filters[i].mask;
  }
  const socklen_t len = static_cast<socklen_t>(filters.size() * sizeof(can_filter));
  return ::setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.empty() ? nullptr : kf.data(), len) == 0
             ? CanStatus::kOk
             : CanStatus::kIoError;
}

CanStatus SocketCanBus::set_error_mask(uint32_t can_err_mask) {
  user_err_mask_ = can_err_mask & CAN_ERR_MASK;
  return apply_error_filter();
}

CanStatus SocketCanBus::set_receive_own(bool on) {
  const int v = on ? 1 : 0;
  return ::setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &v, sizeof(v)) == 0 ? CanStatus::kOk
                                                                                     : CanStatus::kIoError;
}

}  // namespace strider::can
