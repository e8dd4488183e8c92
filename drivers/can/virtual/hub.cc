#include "drivers/can/virtual/hub.h"

#include <fcntl.h>
#include <linux/can/error.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>

#include "drivers/can/frame_timing.h"

namespace strider::can {
namespace {

constexpr int kMaxNodes = 62;
constexpr int kMaxQueue = 1024;
constexpr int kDelayRing = 8192;
constexpr int kRecvPackets = 8;  // packets per recvmmsg

int64_t mono_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}
int64_t real_ns() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

struct QueuedFrame {
  canfd_frame frame;
  uint8_t fd;
  int64_t arrival_ns;  // monotonic time the hub read it
};

struct Node {
  int fd = -1;
  int32_t pid = 0;
  bool own = false;
  bool bus_off = false;
  bool closing = false;  // socket gone, queued frames still to send
  uint32_t generation = 0;  // incremented when the slot takes a new connection
  uint64_t tx_dropped = 0;
  uint64_t rx_dropped = 0;
  QueuedFrame queue[kMaxQueue];
  int head = 0;
  int count = 0;
  wire::Batch out;  // delivered frames not yet sent (flush)
};

struct Delayed {
  int64_t deliver_mono_ns;
  int sender;
  uint32_t generation;
  canfd_frame frame;
  uint8_t fd;
};

class Hub {
 public:
  explicit Hub(const HubSettings& s) : s_(s) {
    rules_[0] = s.rule0;
    rng_ = s.seed == 0 ? 0x9E3779B97F4A7C15ULL : s.seed;
  }
  [[noreturn]] void run(int listen_fd);

 private:
  double uniform() {  // xorshift64*, deterministic per seed
    rng_ ^= rng_ >> 12;
    rng_ ^= rng_ << 25;
    rng_ ^= rng_ >> 27;
    return static_cast<double>((rng_ * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
  }
  bool matches(const VirtualFaultRule& r, const canfd_frame& f, int32_t pid) const {
    return r.enabled && (f.can_id & r.mask) == (r.id & r.mask) && (r.sender_pid == 0 || r.sender_pid == pid);
  }
  // Control messages keep their place after the frames already delivered to that node.
  void send_to(int n, wire::Msg& m) {
    Node& node = nodes_[n];
    if (node.fd < 0) return;
    flush(n);
    m.tx_dropped = node.tx_dropped;
    m.rx_dropped = node.rx_dropped;
    if (::send(node.fd, &m, sizeof(m), MSG_DONTWAIT | MSG_NOSIGNAL) < 0) ++node.rx_dropped;
  }
  // Delivered frames wait in the node's outgoing batch until the hub is about to sleep (or the
  // batch is full, or a control message follows): one packet per node per wakeup.
  void flush(int n) {
    Node& node = nodes_[n];
    wire::Batch& b = node.out;
    if (b.count == 0) return;
    b.type = wire::Type::kRxBatch;
    b.tx_dropped = node.tx_dropped;
    b.rx_dropped = node.rx_dropped;
    if (node.fd >= 0 && ::send(node.fd, &b, b.bytes(), MSG_DONTWAIT | MSG_NOSIGNAL) < 0) node.rx_dropped += b.count;
    b.count = 0;
  }
  void flush_all() {
    for (int i = 0; i < kMaxNodes; ++i) flush(i);
  }
  // A node that closed or died: its socket goes, frames already queued still go out (as a
  // kernel qdisc would send them); the slot is reused once the queue is empty.
  void drop_node(int n) {
    nodes_[n].out.count = 0;
    ::close(nodes_[n].fd);
    nodes_[n].fd = -1;
    nodes_[n].closing = nodes_[n].count > 0;
  }
  int find_pid(int32_t pid) const {
    for (int i = 0; i < kMaxNodes; ++i)
      if (nodes_[i].fd >= 0 && nodes_[i].pid == pid) return i;
    return -1;
  }
  void set_bus_off(int n, bool on);
  void handle(int n, const wire::Msg& m);
  void enqueue(int n, const canfd_frame& frame, uint8_t fd, int64_t now);
  void receive_from(int n);
  bool start_next(int64_t now);
  void finish_in_flight();
  void deliver(const Delayed& d);
  void advance(int64_t now);

  HubSettings s_;
  VirtualFaultRule rules_[kVirtualFaultRules];
  uint64_t rng_;
  Node nodes_[kMaxNodes];
  // The frame currently on the emulated bus.
  bool in_flight_ = false;
  QueuedFrame flight_{};
  int flight_sender_ = -1;
  int64_t flight_end_ns_ = 0;
  int64_t bus_free_ns_ = 0;
  // Frames between end of transmission and delivery (fault delay), in delivery order.
  Delayed delayed_[kDelayRing];
  int d_head_ = 0;
  int d_count_ = 0;
  int64_t last_delivery_ns_ = 0;
  int64_t real_minus_mono_ = 0;
  // recvmmsg buffers.
  wire::Packet rx_[kRecvPackets];
  iovec rx_iov_[kRecvPackets];
  mmsghdr rx_hdr_[kRecvPackets];
};

void Hub::set_bus_off(int n, bool on) {
  Node& node = nodes_[n];
  if (node.bus_off == on) return;
  node.bus_off = on;
  wire::Msg m;
  if (on) {
    node.count = 0;  // a bus-off controller's queue is flushed
    m.type = wire::Type::kError;
    m.frame.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
    m.frame.len = CAN_ERR_DLC;
  } else {
    m.type = wire::Type::kBusOn;
  }
  m.t_ns = real_ns();
  send_to(n, m);
}

void Hub::enqueue(int n, const canfd_frame& frame, uint8_t fd, int64_t now) {
  Node& node = nodes_[n];
  for (const VirtualFaultRule& r : rules_)
    if (r.silent && matches(r, frame, node.pid)) return;  // a silenced node transmits nothing
  if (node.bus_off || node.count >= s_.txqueue || node.count >= kMaxQueue) {
    ++node.tx_dropped;
    wire::Msg notice;
    notice.type = wire::Type::kTxDropped;
    notice.frame = frame;
    notice.on = node.bus_off ? 1 : 0;
    send_to(n, notice);
    return;
  }
  QueuedFrame& q = node.queue[(node.head + node.count) % kMaxQueue];
  q.frame = frame;
  q.fd = fd;
  q.arrival_ns = now;
  ++node.count;
}

void Hub::handle(int n, const wire::Msg& m) {
  Node& node = nodes_[n];
  const int64_t now = mono_ns();
  wire::Msg ack;
  ack.type = wire::Type::kAck;
  switch (m.type) {
    case wire::Type::kTx:
      enqueue(n, m.frame, m.fd, now);
      advance(now);  // without emulation (or on an idle bus) the frame goes out at once
      return;
    case wire::Type::kHello: {
      node.pid = m.pid;
      node.own = (m.flags & wire::kFlagOwn) != 0;
      wire::Msg w;
      w.type = wire::Type::kWelcome;
      w.pid = static_cast<int32_t>(::getpid());
      send_to(n, w);
      return;
    }
    case wire::Type::kSetOwn: node.own = m.on != 0; break;
    case wire::Type::kSetBus:
      if (m.bus.bitrate >= 0) s_.bitrate = m.bus.bitrate;
      if (m.bus.dbitrate >= 0) s_.dbitrate = m.bus.dbitrate;
      if (m.bus.txqueue > 0) s_.txqueue = m.bus.txqueue < kMaxQueue ? m.bus.txqueue : kMaxQueue;
      if (m.bus.seed >= 0) rng_ = m.bus.seed == 0 ? 0x9E3779B97F4A7C15ULL : static_cast<uint64_t>(m.bus.seed);
      break;
    case wire::Type::kSetRule:
      if (m.slot >= 0 && m.slot < kVirtualFaultRules) rules_[m.slot] = m.rule;
      break;
    case wire::Type::kSetBusOff: {
      if (m.target_pid == kEveryOtherNode) {  // fault tests: the rest of the bus (e.g. the controller)
        for (int i = 0; i < kMaxNodes; ++i)
          if (i != n && nodes_[i].fd >= 0) set_bus_off(i, m.on != 0);
        break;
      }
      const int target = m.target_pid == 0 ? n : find_pid(m.target_pid);
      if (target >= 0) set_bus_off(target, m.on != 0);
      break;
    }
    default: return;
  }
  send_to(n, ack);
}

// Arbitration: among the queue heads, the lowest identifier wins (ties: lowest node slot).
bool Hub::start_next(int64_t now) {
  int best = -1;
  for (int i = 0; i < kMaxNodes; ++i) {
    const Node& node = nodes_[i];
    if ((node.fd < 0 && !node.closing) || node.count == 0) continue;
    if (best < 0) {
      best = i;
      continue;
    }
    const canfd_frame& a = node.queue[node.head].frame;
    const canfd_frame& b = nodes_[best].queue[nodes_[best].head].frame;
    if ((a.can_id & CAN_EFF_MASK) < (b.can_id & CAN_EFF_MASK)) best = i;
  }
  if (best < 0) return false;
  Node& node = nodes_[best];
  flight_ = node.queue[node.head];
  node.head = (node.head + 1) % kMaxQueue;
  if (--node.count == 0) node.closing = false;
  flight_sender_ = best;
  const int64_t start = flight_.arrival_ns > bus_free_ns_ ? flight_.arrival_ns : bus_free_ns_;
  const FrameBits bits = frame_bits(flight_.fd != 0, flight_.fd != 0 && (flight_.frame.flags & CANFD_BRS),
                                    flight_.frame.len, (flight_.frame.can_id & CAN_EFF_FLAG) != 0);
  flight_end_ns_ = start + frame_time_ns(bits, s_.bitrate, s_.dbitrate);
  in_flight_ = true;
  (void)now;
  return true;
}

void Hub::finish_in_flight() {
  in_flight_ = false;
  bus_free_ns_ = flight_end_ns_;
  const int32_t pid = flight_sender_ >= 0 ? nodes_[flight_sender_].pid : 0;
  int64_t delay = 0;
  for (const VirtualFaultRule& r : rules_) {
    if (!matches(r, flight_.frame, pid)) continue;
    if (r.drop > 0 && uniform() < r.drop) return;
    if (r.corrupt > 0 && uniform() < r.corrupt && flight_.frame.len > 0) {
      const unsigned bit = static_cast<unsigned>(uniform() * 8.0 * flight_.frame.len) % (8u * flight_.frame.len);
      flight_.frame.data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    }
    if (r.delay_ns > delay) delay = r.delay_ns;
  }
  Delayed d;
  d.deliver_mono_ns = flight_end_ns_ + delay;
  if (d.deliver_mono_ns < last_delivery_ns_) d.deliver_mono_ns = last_delivery_ns_;  // keep order
  last_delivery_ns_ = d.deliver_mono_ns;
  d.sender = flight_sender_;
  d.generation = nodes_[flight_sender_].generation;
  d.frame = flight_.frame;
  d.fd = flight_.fd;
  if (d_count_ >= kDelayRing) {
    if (flight_sender_ >= 0) ++nodes_[flight_sender_].tx_dropped;
    return;
  }
  delayed_[(d_head_ + d_count_) % kDelayRing] = d;
  ++d_count_;
}

void Hub::deliver(const Delayed& d) {
  const int64_t t_ns = d.deliver_mono_ns + real_minus_mono_;
  for (int i = 0; i < kMaxNodes; ++i) {
    Node& node = nodes_[i];
    if (node.fd < 0) continue;
    const bool is_sender = i == d.sender && node.generation == d.generation;  // slot may have been reused
    if (is_sender && !node.own) continue;
    if (node.out.count == wire::kMaxBatchFrames) flush(i);
    wire::BatchFrame& e = node.out.frames[node.out.count++];
    e.frame = d.frame;
    e.fd = d.fd;
    e.flags = is_sender ? wire::kFlagEcho : 0;
    e.t_ns = t_ns;
  }
}

// Reads every packet node n has sent: frames are queued for the bus in order, control
// messages applied. recvmmsg takes up to kRecvPackets per call; fewer means the socket is empty
// (no extra failing read to find that out).
void Hub::receive_from(int n) {
  for (;;) {
    for (int k = 0; k < kRecvPackets; ++k) {
      rx_iov_[k] = {&rx_[k], sizeof(wire::Packet)};
      rx_hdr_[k] = {};
      rx_hdr_[k].msg_hdr.msg_iov = &rx_iov_[k];
      rx_hdr_[k].msg_hdr.msg_iovlen = 1;
    }
    const int got = ::recvmmsg(nodes_[n].fd, rx_hdr_, kRecvPackets, MSG_DONTWAIT, nullptr);
    if (got < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
      // A peer that closed with unread data reports ECONNRESET once; what it sent before
      // is still queued and is read (and transmitted) before the EOF.
      if (errno == ECONNRESET) continue;
      drop_node(n);
      return;
    }
    for (int k = 0; k < got; ++k) {
      const std::size_t len = rx_hdr_[k].msg_len;
      const wire::Packet& p = rx_[k];
      if (len == 0) {  // EOF (no node sends empty packets): the node died or closed
        drop_node(n);
        return;
      }
      if (p.msg.type == wire::Type::kTxBatch) {
        const int count = wire::Batch::count_for(len);
        if (count < 0 || count != p.batch.count) continue;  // malformed packet: ignore
        const int64_t now = mono_ns();
        for (int f = 0; f < count; ++f) {  // as `count` kTx messages arriving at once
          enqueue(n, p.batch.frames[f].frame, p.batch.frames[f].fd, now);
          advance(now);
        }
      } else if (len == sizeof(wire::Msg)) {
        handle(n, p.msg);
      }  // else: malformed packet size, ignored
    }
    if (got < kRecvPackets) return;
  }
}

// Advances the emulated bus to `now`: finishes frames whose bit time is over, delivers due
// frames, starts the next (zero-duration frames, emulation off, go straight through).
void Hub::advance(int64_t now) {
  for (bool progress = true; progress;) {
    progress = false;
    if (in_flight_ && flight_end_ns_ <= now) {
      finish_in_flight();
      progress = true;
    }
    while (d_count_ > 0 && delayed_[d_head_].deliver_mono_ns <= now) {
      deliver(delayed_[d_head_]);
      d_head_ = (d_head_ + 1) % kDelayRing;
      --d_count_;
      progress = true;
    }
    if (!in_flight_ && start_next(now)) progress = true;
  }
}

void Hub::run(int listen_fd) {
  prctl(PR_SET_TIMERSLACK, 1UL);  // ns-accurate frame timing instead of the default 50 us slack
  prctl(PR_SET_NAME, "strider-vcan");
  real_minus_mono_ = real_ns() - mono_ns();
  int64_t idle_since = mono_ns();
  // A fresh hub waits at least 5 s for its first node: the opener that started it may not be
  // scheduled again for a while on a loaded host, and must find the hub still there.
  int64_t linger_ns = std::max<int64_t>(static_cast<int64_t>(s_.linger_ms) * 1000000LL, 5000000000LL);
  pollfd pfds[kMaxNodes + 1];
  int map[kMaxNodes + 1];
  for (;;) {
    // Advance the emulated bus: finish frames whose bit time is over, deliver due frames,
    // start the next frame (zero-duration frames when emulation is off go straight through).
    const int64_t now = mono_ns();
    advance(now);
    int64_t wake = -1;
    if (in_flight_) wake = flight_end_ns_;
    if (d_count_ > 0 && (wake < 0 || delayed_[d_head_].deliver_mono_ns < wake)) wake = delayed_[d_head_].deliver_mono_ns;

    int nfds = 0;
    pfds[nfds] = {listen_fd, POLLIN, 0};
    map[nfds++] = -1;
    int connected = 0;
    for (int i = 0; i < kMaxNodes; ++i) {
      if (nodes_[i].fd < 0) continue;
      ++connected;
      pfds[nfds] = {nodes_[i].fd, POLLIN, 0};
      map[nfds++] = i;
    }
    if (connected > 0) {
      idle_since = now;
      linger_ns = static_cast<int64_t>(s_.linger_ms) * 1000000LL;
    } else if (now - idle_since > linger_ns && !in_flight_ && d_count_ == 0) {
      _exit(0);
    }
    if (connected == 0 && wake < 0) wake = idle_since + linger_ns + 1000000;
    flush_all();  // everything delivered in this pass, one packet per node
    timespec ts;
    timespec* tsp = nullptr;
    if (wake >= 0) {
      const int64_t dt = wake > now ? wake - now : 0;
      ts.tv_sec = dt / 1000000000LL;
      ts.tv_nsec = dt % 1000000000LL;
      tsp = &ts;
    }
    if (::ppoll(pfds, static_cast<nfds_t>(nfds), tsp, nullptr) < 0 && errno != EINTR) _exit(3);

    for (int k = 0; k < nfds; ++k) {
      if (pfds[k].revents == 0) continue;
      if (map[k] < 0) {
        const int c = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (c < 0) continue;
        int slot = -1;
        for (int i = 0; i < kMaxNodes && slot < 0; ++i)
          if (nodes_[i].fd < 0 && !nodes_[i].closing) slot = i;
        if (slot < 0) {
          ::close(c);
          continue;
        }
        const int buf = 4 << 20;  // room for thousands of queued frames per slow reader
        ::setsockopt(c, SOL_SOCKET, SO_SNDBUF, &buf, sizeof(buf));
        Node& node = nodes_[slot];
        node.fd = c;
        ++node.generation;
        node.pid = 0;
        node.own = false;
        node.bus_off = false;
        node.tx_dropped = node.rx_dropped = 0;
        node.head = node.count = 0;
        node.out.count = 0;
        continue;
      }
      receive_from(map[k]);
    }
  }
}

}  // namespace

bool spawn_hub(const HubSettings& settings) {
  // Everything the hub needs is allocated here, before fork: the child never allocates.
  auto hub = std::make_unique<Hub>(settings);
  sockaddr_un addr;
  const std::size_t addr_len = wire::socket_address(settings.name, &addr);
  const pid_t child = ::fork();
  if (child < 0) return false;
  if (child == 0) {
    if (::fork() != 0) _exit(0);  // grandchild runs the hub, re-parented to init
    ::setsid();
    const int devnull = ::open("/dev/null", O_RDWR);
    if (devnull >= 0) {
      ::dup2(devnull, 0);
      ::dup2(devnull, 1);
      ::dup2(devnull, 2);
    }
    ::close_range(3, ~0U, 0);  // hold none of the opener's descriptors (test pipes, sockets)
    const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    if (fd < 0) _exit(1);
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), static_cast<socklen_t>(addr_len)) != 0) _exit(0);
    if (::listen(fd, 64) != 0) _exit(1);
    hub->run(fd);
  }
  int st = 0;
  ::waitpid(child, &st, 0);
  return true;
}

}  // namespace strider::can
