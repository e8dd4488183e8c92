#include "drivers/can/virtual/virtual_can_bus.h"

#include <linux/can/error.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "drivers/can/virtual/hub.h"

namespace strider::can {
namespace {

constexpr int64_t kOpenBudgetNs = 10000000000LL;    // opening the bus: 10 s
constexpr int64_t kReconnectBudgetNs = 5000000LL;   // reconnecting from a running loop: 5 ms

int64_t mono_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

const std::vector<std::string> kKnownKeys = {"bitrate", "dbitrate", "txqueue", "seed", "drop", "corrupt",
                                              "delay_us", "own", "silent", "busoff", "fd", "linger_ms"};

HubSettings hub_settings(const CanUri& u) {
  HubSettings s;
  s.name = u.name;
  s.bitrate = u.number("bitrate", 1e6, 0, 1e6);
  s.dbitrate = u.number("dbitrate", 5e6, 0, 1.6e7);
  s.txqueue = static_cast<int>(u.number("txqueue", 256, 1, 1024));
  s.seed = static_cast<uint64_t>(u.number("seed", 1, 0, 9e15));
  s.linger_ms = static_cast<int>(u.number("linger_ms", 1000, 0, 3.6e6));
  s.rule0.drop = u.number("drop", 0, 0, 1);
  s.rule0.corrupt = u.number("corrupt", 0, 0, 1);
  s.rule0.delay_ns = static_cast<int64_t>(u.number("delay_us", 0, 0, 1e7) * 1000.0);
  s.rule0.enabled = s.rule0.drop > 0 || s.rule0.corrupt > 0 || s.rule0.delay_ns > 0;
  return s;
}

}  // namespace

VirtualCanBus::VirtualCanBus(const CanUri& uri) : uri_(uri), name_(uri.name) {
  uri_.reject_unknown(kKnownKeys);
  const HubSettings hs = hub_settings(uri_);  // validates every numeric key
  fd_ = uri_.flag("fd", true);
  own_ = uri_.flag("own", false);
  silent_ = uri_.flag("silent", false);
  filters_[0] = CanFilter{0, 0, false};
  if (!connect_or_spawn(kOpenBudgetNs)) {
    std::string why = connect_step_;
    if (connect_errno_ != 0) why += std::string(": ") + std::strerror(connect_errno_);
    throw std::runtime_error("CAN bus URI '" + uri_.text + "': cannot reach or start the virtual bus hub within 10 s (" + why + ")");
  }
  // Bus-wide options named in the URI are pushed to the (possibly already running) hub.
  wire::BusSettings bs;
  if (uri_.has("bitrate")) bs.bitrate = hs.bitrate;
  if (uri_.has("dbitrate")) bs.dbitrate = hs.dbitrate;
  if (uri_.has("txqueue")) bs.txqueue = hs.txqueue;
  if (uri_.has("seed")) bs.seed = static_cast<int64_t>(hs.seed);
  if ((bs.bitrate >= 0 || bs.dbitrate >= 0 || bs.txqueue > 0 || bs.seed >= 0) && set_bus_settings(bs) != CanStatus::kOk)
    throw std::runtime_error("CAN bus URI '" + uri_.text + "': hub did not accept the bus settings");
  if ((uri_.has("drop") || uri_.has("corrupt") || uri_.has("delay_us")) && set_fault_rule(0, hs.rule0) != CanStatus::kOk)
    throw std::runtime_error("CAN bus URI '" + uri_.text + "': hub did not accept the fault rule");
  if (uri_.flag("busoff", false) && set_bus_off(true) != CanStatus::kOk)
    throw std::runtime_error("CAN bus URI '" + uri_.text + "': hub did not accept busoff");
}

VirtualCanBus::~VirtualCanBus() {
  if (sock_ >= 0) ::close(sock_);
}

// Connects to the bus's hub, starting one if none listens. Every step is retried until a
// 10 s deadline, because on a loaded host each can fail transiently: two openers race to start
// the hub (one bind wins, the other hub exits), a freshly started hub that nobody reached within
// its linger time exits again, and a hub that is not scheduled may answer the hello late. The
// reason of the last failure is kept for the caller's error message.
bool VirtualCanBus::connect_or_spawn(int64_t budget_ns) {
  sockaddr_un addr;
  const std::size_t len = wire::socket_address(name_, &addr);
  const int64_t deadline = mono_ns() + budget_ns;
  int64_t next_spawn = 0;  // a hub is (re)started when none answered for 250 ms
  set_connect_error("no attempt within the time budget", 0);
  while (mono_ns() < deadline) {
    const int s = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    if (s < 0) {
      set_connect_error("socket(AF_UNIX)", errno);
      return false;
    }
    if (::connect(s, reinterpret_cast<const sockaddr*>(&addr), static_cast<socklen_t>(len)) == 0) {
      wire::Msg hello;
      hello.type = wire::Type::kHello;
      hello.pid = static_cast<int32_t>(::getpid());
      hello.flags = own_ ? wire::kFlagOwn : 0;
      if (::send(s, &hello, sizeof(hello), MSG_NOSIGNAL) == static_cast<ssize_t>(sizeof(hello))) {
        // The welcome carries the hub pid; frames cannot precede it (hub answers hello first).
        wire::Msg w;
        pollfd p{s, POLLIN, 0};
        const int64_t left_ms = (deadline - mono_ns()) / 1000000;
        if (::poll(&p, 1, static_cast<int>(left_ms > 0 ? left_ms : 0)) == 1 &&
            ::recv(s, &w, sizeof(w), 0) == static_cast<ssize_t>(sizeof(w)) && w.type == wire::Type::kWelcome) {
          sock_ = s;
          hub_pid_ = w.pid;
          connected_ = true;
          bus_off_ = false;
          return true;
        }
        set_connect_error("the hub accepted the connection but sent no welcome", 0);
      } else {
        set_connect_error("hello to the hub", errno);
      }
      ::close(s);  // e.g. the hub was exiting on its linger timeout: start another
    } else {
      set_connect_error("connect to the hub", errno);
      ::close(s);
    }
    const int64_t now = mono_ns();
    if (now >= next_spawn) {
      if (!spawn_hub(hub_settings(uri_))) {
        set_connect_error("starting the hub (fork)", errno);
        return false;
      }
      next_spawn = now + 250000000LL;
    }
    ::usleep(1000);
  }
  return false;
}

void VirtualCanBus::on_disconnect() {
  if (sock_ >= 0) ::close(sock_);
  sock_ = -1;
  connected_ = false;
  hub_pid_ = 0;
  base_tx_dropped_ += hub_tx_dropped_;
  base_rx_dropped_ += hub_rx_dropped_;
  hub_tx_dropped_ = hub_rx_dropped_ = 0;
}

// Recovery after the hub died: at most every 100 ms, one short reconnect attempt (starting a
// new hub); the caller's real-time loop is held for at most kReconnectBudgetNs.
bool VirtualCanBus::try_reconnect() {
  const int64_t now = mono_ns();
  if (now - last_reconnect_ns_ < 100000000LL) return false;
  last_reconnect_ns_ = now;
  return connect_or_spawn(kReconnectBudgetNs);
}

CanStatus VirtualCanBus::send_packet(const void* data, std::size_t bytes) {
  if (!connected_ && !try_reconnect()) return CanStatus::kDisconnected;
  const ssize_t r = ::send(sock_, data, bytes, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (r == static_cast<ssize_t>(bytes)) return CanStatus::kOk;
  if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) return CanStatus::kNoBuffer;
  if (r < 0 && (errno == EPIPE || errno == ECONNRESET || errno == ENOTCONN)) {
    on_disconnect();
    return CanStatus::kDisconnected;
  }
  ++counters_.io_errors;
  return CanStatus::kIoError;
}

CanStatus VirtualCanBus::send(const CanFrame& frame) {
  if (!valid_payload_len(frame.fd, frame.raw.len) || (frame.fd && !fd_)) return CanStatus::kInvalidFrame;
  if (bus_off_) return CanStatus::kBusOff;
  if (silent_) {  // a silenced node's controller accepts the frame but nothing reaches the bus
    ++counters_.tx_frames;
    return CanStatus::kOk;
  }
  wire::Msg m;
  m.type = wire::Type::kTx;
  m.fd = frame.fd ? 1 : 0;
  m.frame = frame.raw;
  const CanStatus s = send_msg(m);
  if (s == CanStatus::kOk) ++counters_.tx_frames;
  if (s == CanStatus::kNoBuffer) ++local_no_buffer_;
  return s;
}

std::size_t VirtualCanBus::send_batch(std::span<const CanFrame> frames, std::span<CanStatus> status) {
  std::size_t accepted = 0;
  std::size_t index[wire::kMaxBatchFrames];
  const std::size_t n = frames.size() < status.size() ? frames.size() : status.size();
  tx_batch_.type = wire::Type::kTxBatch;
  tx_batch_.count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const CanFrame& f = frames[i];
    // The checks of send(), frame by frame.
    if (!valid_payload_len(f.fd, f.raw.len) || (f.fd && !fd_)) {
      status[i] = CanStatus::kInvalidFrame;
      continue;
    }
    if (bus_off_) {
      status[i] = CanStatus::kBusOff;
      continue;
    }
    if (silent_) {
      status[i] = CanStatus::kOk;
      ++counters_.tx_frames;
      ++accepted;
      continue;
    }
    wire::BatchFrame& e = tx_batch_.frames[tx_batch_.count];
    e.frame = f.raw;
    e.fd = f.fd ? 1 : 0;
    index[tx_batch_.count++] = i;
    if (tx_batch_.count == wire::kMaxBatchFrames) send_tx_batch(index, status, accepted);
  }
  if (tx_batch_.count > 0) send_tx_batch(index, status, accepted);
  return accepted;
}

void VirtualCanBus::send_tx_batch(const std::size_t* index, std::span<CanStatus> status, std::size_t& accepted) {
  // One packet: the hub takes all of its frames or none (a full socket buffer refuses it whole).
  const CanStatus s = send_packet(&tx_batch_, tx_batch_.bytes());
  for (int k = 0; k < tx_batch_.count; ++k) status[index[k]] = s;
  if (s == CanStatus::kOk) {
    counters_.tx_frames += tx_batch_.count;
    accepted += tx_batch_.count;
  }
  if (s == CanStatus::kNoBuffer) local_no_buffer_ += tx_batch_.count;
  tx_batch_.count = 0;
}

CanStatus VirtualCanBus::read_one(CanFrame& out, int64_t timeout_ns, bool* got_frame) {
  *got_frame = false;
  wire::Packet& p = rx_packet_;  // holds the last batch until all of its frames are out
  if (p.msg.type == wire::Type::kRxBatch && rx_next_ < p.batch.count) {  // the rest of it first, in order
    const wire::BatchFrame& e = p.batch.frames[rx_next_++];
    out.raw = e.frame;
    out.fd = e.fd != 0;
    out.timestamp_ns = e.t_ns;
    *got_frame = true;
    return CanStatus::kOk;
  }
  if (!connected_ && !try_reconnect()) return CanStatus::kDisconnected;
  wire::Msg& m = p.msg;
  p.msg.type = wire::Type::kRx;  // nothing pending if the read below fails
  ssize_t r = ::recv(sock_, &p, sizeof(p), MSG_DONTWAIT);
  if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
    if (timeout_ns <= 0) return CanStatus::kTimeout;
    pollfd pfd{sock_, POLLIN, 0};
    timespec ts{static_cast<time_t>(timeout_ns / 1000000000LL), static_cast<long>(timeout_ns % 1000000000LL)};
    const int pr = ::ppoll(&pfd, 1, &ts, nullptr);
    if (pr == 0 || (pr < 0 && errno == EINTR)) return CanStatus::kTimeout;
    r = ::recv(sock_, &p, sizeof(p), MSG_DONTWAIT);
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return CanStatus::kTimeout;
  }
  if (r <= 0) {  // EOF or reset: the hub died
    on_disconnect();
    return CanStatus::kDisconnected;
  }
  if (m.type == wire::Type::kRxBatch) {
    const int count = wire::Batch::count_for(static_cast<std::size_t>(r));
    if (count <= 0 || count != p.batch.count) {  // malformed: ignored
      p.batch.count = 0;
      return CanStatus::kTimeout;
    }
    hub_tx_dropped_ = p.batch.tx_dropped;
    hub_rx_dropped_ = p.batch.rx_dropped;
    rx_next_ = 0;
    return read_one(out, 0, got_frame);  // the first frame (no recursion beyond one level)
  }
  if (r != static_cast<ssize_t>(sizeof(m))) return CanStatus::kTimeout;
  hub_tx_dropped_ = m.tx_dropped;
  hub_rx_dropped_ = m.rx_dropped;
  switch (m.type) {
    case wire::Type::kRx:
      out.raw = m.frame;
      out.fd = m.fd != 0;
      out.timestamp_ns = m.t_ns;
      *got_frame = true;
      return CanStatus::kOk;
    case wire::Type::kError:
      ++counters_.error_frames;
      if (m.frame.can_id & CAN_ERR_BUSOFF) {
        bus_off_ = true;
        ++counters_.bus_off_events;
      }
      if ((m.frame.can_id & CAN_ERR_MASK & err_mask_) != 0) {
        out.raw = m.frame;
        out.fd = false;
        out.timestamp_ns = m.t_ns;
        *got_frame = true;
      }
      return CanStatus::kOk;
    case wire::Type::kBusOn: bus_off_ = false; return CanStatus::kOk;
    case wire::Type::kAck: ++acks_; return CanStatus::kOk;
    default: return CanStatus::kOk;  // kTxDropped: totals already taken
  }
}

CanStatus VirtualCanBus::receive(CanFrame& out, int64_t timeout_ns) {
  if (stash_count_ > 0) {
    out = stash_[stash_head_];
    stash_head_ = (stash_head_ + 1) % stash_.size();
    --stash_count_;
    ++counters_.rx_frames;
    return CanStatus::kOk;
  }
  const int64_t deadline = mono_ns() + (timeout_ns > 0 ? timeout_ns : 0);
  for (;;) {
    const int64_t left = deadline - mono_ns();
    bool got = false;
    const CanStatus s = read_one(out, left > 0 ? left : 0, &got);
    if (s != CanStatus::kOk) return s;
    if (got && (out.is_error() || passes_filters(out.raw.can_id, {filters_.data(), n_filters_}))) {
      if (!out.is_error()) ++counters_.rx_frames;
      return CanStatus::kOk;
    }
  }
}

CanStatus VirtualCanBus::wait_ack(int64_t timeout_ns) {
  const uint64_t want = acks_ + 1;
  const int64_t deadline = mono_ns() + timeout_ns;
  while (acks_ < want) {
    const int64_t left = deadline - mono_ns();
    if (left <= 0) return CanStatus::kTimeout;
    CanFrame f;
    bool got = false;
    const CanStatus s = read_one(f, left, &got);
    if (s == CanStatus::kDisconnected) return s;
    if (got && (f.is_error() || passes_filters(f.raw.can_id, {filters_.data(), n_filters_}))) {
      if (stash_count_ < stash_.size()) {
        stash_[(stash_head_ + stash_count_) % stash_.size()] = f;
        ++stash_count_;
      } else {
        ++counters_.rx_overflow;
      }
    }
  }
  return CanStatus::kOk;
}

CanBusStatus VirtualCanBus::status() const {
  CanBusStatus st;
  st.state = bus_off_ ? BusState::kBusOff : BusState::kErrorActive;
  st.connected = connected_;
  st.counters = counters_;
  st.counters.tx_no_buffer = local_no_buffer_ + base_tx_dropped_ + hub_tx_dropped_;
  st.counters.rx_overflow += base_rx_dropped_ + hub_rx_dropped_;
  return st;
}

CanStatus VirtualCanBus::set_filters(std::span<const CanFilter> filters) {
  if (filters.size() > filters_.size()) return CanStatus::kInvalidFrame;
  for (std::size_t i = 0; i < filters.size(); ++i) filters_[i] = filters[i];
  n_filters_ = filters.size();
  return CanStatus::kOk;
}

CanStatus VirtualCanBus::set_error_mask(uint32_t can_err_mask) {
  err_mask_ = can_err_mask & CAN_ERR_MASK;
  return CanStatus::kOk;
}

CanStatus VirtualCanBus::set_receive_own(bool on) {
  own_ = on;
  wire::Msg m;
  m.type = wire::Type::kSetOwn;
  m.on = on ? 1 : 0;
  const CanStatus s = send_msg(m);
  return s == CanStatus::kOk ? wait_ack(2000000000LL) : s;
}

CanStatus VirtualCanBus::set_fault_rule(int slot, const VirtualFaultRule& rule) {
  if (slot < 0 || slot >= kVirtualFaultRules) return CanStatus::kInvalidFrame;
  wire::Msg m;
  m.type = wire::Type::kSetRule;
  m.slot = slot;
  m.rule = rule;
  const CanStatus s = send_msg(m);
  return s == CanStatus::kOk ? wait_ack(2000000000LL) : s;
}

CanStatus VirtualCanBus::set_bus_settings(const wire::BusSettings& settings) {
  wire::Msg m;
  m.type = wire::Type::kSetBus;
  m.bus = settings;
  const CanStatus s = send_msg(m);
  return s == CanStatus::kOk ? wait_ack(2000000000LL) : s;
}

CanStatus VirtualCanBus::set_bus_off(bool on, pid_t pid) {
  wire::Msg m;
  m.type = wire::Type::kSetBusOff;
  m.target_pid = static_cast<int32_t>(pid);
  m.on = on ? 1 : 0;
  const CanStatus s = send_msg(m);
  return s == CanStatus::kOk ? wait_ack(2000000000LL) : s;
}

}  // namespace strider::can
