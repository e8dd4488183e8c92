#include "sim_plant/can/device_emulator.h"

#include <poll.h>

#include <algorithm>
#include <ctime>
#include <stdexcept>

#include "drivers/protocol/cia408.h"
#include "drivers/protocol/codecs.h"

namespace strider::plant {
namespace {

constexpr timespec kZero{0, 0};

bool is_sync(const can::CanFrame& f) { return !f.is_error() && !f.is_rtr() && !f.is_extended() && f.id() == 0x080; }

using protocol::NmtCommandCode;
using protocol::NmtState;
namespace cia408 = protocol::cia408;

template <class Names>
int index_of(const Names& names, const std::string& name) {
  for (int i = 0; i < static_cast<int>(names.size()); ++i)
    if (names[i] == name) return i;
  return -1;
}

}  // namespace

DeviceEmulator::DeviceEmulator(const protocol::CanMap& map, std::vector<can::CanBus*> buses,
                               const EmulatorOptions& options)
    : map_(map), buses_(std::move(buses)), options_(options), nodes_(map.nodes.size()),
      syncs_seen_(map.buses.size(), 0), out_(map.nodes.size()), out_status_(map.nodes.size()),
      unread_(map.buses.size(), 1), leg_counter_(map.legs.size(), 0) {
  kept_.reserve(kMaxKeptFrames);
  if (buses_.size() != map_.buses.size()) throw std::runtime_error("DeviceEmulator: one open bus per CAN map bus needed");
  std::array<bool, kNumHydraulic> hyd{};
  std::array<bool, kNumAnkles> ank{};
  for (std::size_t i = 0; i < map_.nodes.size(); ++i) {
    const auto& spec = map_.nodes[i];
    if (spec.kind == protocol::NodeKind::kValve) {
      nodes_[i].plant_index = index_of(robot::kHydraulicJointNames, spec.name);
      if (nodes_[i].plant_index < 0) throw std::runtime_error("CAN map: valve node '" + spec.name + "' is not a hydraulic joint");
      hyd[nodes_[i].plant_index] = true;
    } else if (spec.kind == protocol::NodeKind::kFootMotor) {
      nodes_[i].plant_index = index_of(robot::kFootMotorJointNames, spec.name);
      if (nodes_[i].plant_index < 0) throw std::runtime_error("CAN map: foot node '" + spec.name + "' is not an ankle");
      ank[nodes_[i].plant_index] = true;
    }
  }
  for (int i = 0; i < kNumHydraulic; ++i)
    if (!hyd[i]) throw std::runtime_error("CAN map: no valve node for " + std::string(robot::kHydraulicJointNames[i]));
  for (int i = 0; i < kNumAnkles; ++i)
    if (!ank[i]) throw std::runtime_error("CAN map: no foot node for " + std::string(robot::kFootMotorJointNames[i]));
}

void DeviceEmulator::start(double t_s) {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    nodes_[i].nmt = NmtState::kBootUp;
    can::CanFrame f;
    if (protocol::encode(protocol::HeartbeatMsg{NmtState::kBootUp}, map_.nodes[i].node_id, f) == protocol::CodecError::kOk)
      send(static_cast<int>(i), f);
    nodes_[i].nmt = NmtState::kPreOperational;
  }
  last_controller_heartbeat_s_ = t_s;
  next_heartbeat_s_ = t_s + options_.heartbeat_period_s;
  update_commands();
}

bool DeviceEmulator::outgoing(int node, can::CanFrame& f) {
  Node& n = nodes_[node];
  if (n.fault.silent) return false;
  if (n.fault.garbage == GarbageKind::kRandom) {
    for (unsigned k = 0; k < f.raw.len; ++k) {
      garbage_state_ = garbage_state_ * 1664525u + 1013904223u;  // LCG: deterministic garbage
      f.raw.data[k] = static_cast<uint8_t>(garbage_state_ >> 24);
    }
  }
  return true;
}

void DeviceEmulator::send(int node, can::CanFrame& f) {
  if (outgoing(node, f)) buses_[map_.nodes[node].bus]->send(f);
}

void DeviceEmulator::send_out(int bus, std::size_t n) {
  if (n > 0) buses_[bus]->send_batch({out_.data(), n}, {out_status_.data(), n});
}

int DeviceEmulator::poll(double t_s, int sync_bus) {
  // One poll(2) says which sockets hold frames; only those (and buses that may still hold
  // frames already read, unread_) are read: no failing read per quiet bus.
  pollfd fds[kMaxPollBuses];
  const int n = fill_pollfds(fds);
  if (::ppoll(fds, static_cast<nfds_t>(n), &kZero, nullptr) < 0) mark_all_unread();
  return poll_ready(t_s, sync_bus, fds, n);
}

int DeviceEmulator::poll_ready(double t_s, int sync_bus, const pollfd* fds, int n_fds) {
  int syncs = 0;
  can::CanFrame f;
  const auto held = [&] { return cycle_hold_ && cycle_ready(); };
  // Frames await_commands() read ahead come first: they precede what the sockets still hold.
  std::size_t k = 0;
  for (; k < kept_.size() && !held(); ++k) handle(kept_[k].bus, kept_[k].frame, t_s, syncs, sync_bus);
  kept_.erase(kept_.begin(), kept_.begin() + static_cast<std::ptrdiff_t>(k));
  for (int b = 0; b < static_cast<int>(buses_.size()) && !held(); ++b) {
    const bool signalled = b < n_fds && fds[b].revents != 0;
    if (!unread_[b] && !signalled) continue;
    unread_[b] = 1;  // until this bus's read ends with nothing left
    can::CanStatus st = can::CanStatus::kOk;
    while (!held() && (st = buses_[b]->poll(f)) == can::CanStatus::kOk) handle(b, f, t_s, syncs, sync_bus);
    if (st != can::CanStatus::kOk) unread_[b] = 0;
  }
  update_commands();
  return syncs;
}

bool DeviceEmulator::is_awaited_command(int bus, const can::CanFrame& f) const {
  if (f.is_error() || f.is_rtr() || f.is_extended()) return false;
  for (const auto& leg : map_.legs) {
    if (leg.bus != bus || f.id() != 0x200u + leg.group_id) continue;
    protocol::LegCommand m;
    return protocol::decode(f, leg.group_id, m) == protocol::CodecError::kOk && m.counter == answered_counter_;
  }
  return false;
}

bool DeviceEmulator::await_commands(double t_s, int64_t timeout_ns) {
  timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  const int64_t deadline = now.tv_sec * 1'000'000'000LL + now.tv_nsec + std::max<int64_t>(timeout_ns, 0);
  pollfd fds[kMaxPollBuses];
  std::array<int, kMaxPollBuses> syncs_kept{};  // per bus, SYNCs in kept_ (read ahead of the step)
  for (const KeptFrame& k : kept_)
    if (is_sync(k.frame) && k.bus < kMaxPollBuses) ++syncs_kept[k.bus];
  for (;;) {
    // Every bus, signalled or not: a backend may hold frames its descriptor does not show. A
    // controller in lockstep sends at most one more SYNC per bus before the plant replies to it;
    // a second one kept means it stopped waiting (controller_ahead()): the command is not coming.
    bool moved_on = false;
    for (int b = 0; b < static_cast<int>(buses_.size()); ++b) {
      can::CanFrame f;
      while (kept_.size() < kMaxKeptFrames && buses_[b]->poll(f) == can::CanStatus::kOk) {
        if (is_awaited_command(b, f)) {
          int syncs = 0;
          handle(b, f, t_s, syncs, 0);
        } else {
          kept_.push_back({b, f});  // handled after the step, in order
          if (is_sync(f) && b < kMaxPollBuses) ++syncs_kept[b];
        }
      }
      unread_[b] = 1;  // what is left (kept_ full) is read after the step
      moved_on = moved_on || (b < kMaxPollBuses && syncs_kept[b] >= 2);
    }
    if (commands_current()) {
      update_commands();
      return true;
    }
    if (moved_on) return false;
    clock_gettime(CLOCK_MONOTONIC, &now);
    const int64_t left = deadline - (now.tv_sec * 1'000'000'000LL + now.tv_nsec);
    if (left <= 0) return false;
    const int64_t wait = std::min<int64_t>(left, 10'000'000);
    const int n = fill_pollfds(fds);
    const timespec ts{static_cast<time_t>(wait / 1'000'000'000), static_cast<long>(wait % 1'000'000'000)};
    ::ppoll(fds, static_cast<nfds_t>(n), &ts, nullptr);
  }
}

int DeviceEmulator::fill_pollfds(pollfd* fds) {
  const int n = std::min<int>(static_cast<int>(buses_.size()), kMaxPollBuses);
  for (int b = 0; b < n; ++b) {
    fds[b] = pollfd{buses_[b]->native_handle(), POLLIN, 0};
    if (fds[b].fd < 0) unread_[b] = 1;  // a disconnected bus is read anyway: that reconnects it
  }
  return n;
}

void DeviceEmulator::mark_all_unread() { std::fill(unread_.begin(), unread_.end(), 1); }

int DeviceEmulator::wait(double t_s, int bus, int64_t timeout_ns) {
  int syncs = 0;
  can::CanFrame f;
  if (buses_[bus]->receive(f, timeout_ns) == can::CanStatus::kOk) handle(bus, f, t_s, syncs, bus);
  unread_[bus] = 1;
  return syncs + poll(t_s, bus);
}

void DeviceEmulator::wait_any(double t_s, int64_t timeout_ns) {
  pollfd fds[kMaxPollBuses];
  const int n = fill_pollfds(fds);
  poll_ready(t_s, 0, fds, 0);  // frames the backends already hold are not signalled on the descriptors
  if (cycle_hold_ && cycle_ready()) return;
  const timespec ts{static_cast<time_t>(timeout_ns / 1'000'000'000), static_cast<long>(timeout_ns % 1'000'000'000)};
  if (::ppoll(fds, static_cast<nfds_t>(n), &ts, nullptr) < 0) mark_all_unread();
  poll_ready(t_s, 0, fds, n);
}

bool DeviceEmulator::commands_current() const {
  if (answered_counter_ == 0) return true;
  for (const uint8_t c : leg_counter_)
    if (c != answered_counter_) return false;
  return true;
}

bool DeviceEmulator::controller_ahead() const {
  return !syncs_seen_.empty() && *std::max_element(syncs_seen_.begin(), syncs_seen_.end()) > cycles_consumed_ + 1;
}

long DeviceEmulator::syncs_seen_on_all() const {
  return syncs_seen_.empty() ? 0 : *std::min_element(syncs_seen_.begin(), syncs_seen_.end());
}

void DeviceEmulator::handle(int bus, const can::CanFrame& f, double t_s, int& syncs, int sync_bus) {
  if (f.is_error() || f.is_rtr() || f.is_extended()) return;
  const uint32_t id = f.id();
  if (id == 0x000) {  // NMT
    protocol::NmtMsg m;
    if (protocol::decode(f, m) != protocol::CodecError::kOk) return;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      if (map_.nodes[i].bus != bus || (m.node_id != 0 && m.node_id != map_.nodes[i].node_id)) continue;
      Node& n = nodes_[i];
      switch (m.command) {
        case NmtCommandCode::kStart: n.nmt = NmtState::kOperational; break;
        case NmtCommandCode::kStop: n.nmt = NmtState::kStopped; break;
        case NmtCommandCode::kEnterPreOperational: n.nmt = NmtState::kPreOperational; break;
        case NmtCommandCode::kResetNode:
        case NmtCommandCode::kResetCommunication: reboot(static_cast<int>(i)); break;
      }
    }
    return;
  }
  if (id == 0x080) {  // SYNC
    protocol::SyncMsg m;
    if (protocol::decode(f, m) != protocol::CodecError::kOk) return;
    ++syncs_seen_[bus];
    if (bus == sync_bus) {
      ++syncs;
      sync_counter_ = m.counter;
    }
    on_sync(bus, m.counter);
    return;
  }
  if (id == 0x700u + map_.controller_node_id) {  // controller heartbeat
    protocol::HeartbeatMsg m;
    if (protocol::decode(f, map_.controller_node_id, m) != protocol::CodecError::kOk) return;
    last_controller_heartbeat_s_ = t_s;
    for (auto& n : nodes_) n.heartbeat_lost = false;
    return;
  }
  for (std::size_t l = 0; l < map_.legs.size(); ++l) {  // leg command (multicast RPDO)
    const auto& leg = map_.legs[l];
    if (leg.bus != bus || id != 0x200u + leg.group_id) continue;
    protocol::LegCommand m;
    if (protocol::decode(f, leg.group_id, m) != protocol::CodecError::kOk) return;
    leg_counter_[l] = m.counter;
    for (int s = 0; s < protocol::kValvesPerLeg; ++s) {
      Node& n = nodes_[leg.valve_nodes[s]];
      n.spool = m.valve[s].spool_setpoint;
      n.control_word = m.valve[s].control_word;
      commands_.tau_des_Nm[n.plant_index] = m.valve[s].tau_des_Nm;
    }
    Node& foot = nodes_[leg.foot_node];
    foot.spool = m.foot.tau_cmd_Nm;
    foot.control_word = m.foot.control_word;
    return;
  }
}

uint16_t DeviceEmulator::status_word(const Node& n) const {
  uint16_t w = static_cast<uint16_t>(n.control_word & (cia408::kStsDisable | cia408::kStsHold | cia408::kStsDeviceMode));
  cia408::DeviceState st = cia408::DeviceState::kDisabled;
  if (n.heartbeat_lost) {
    w |= cia408::kStsHeartbeatLost | cia408::kStsFault;
    st = cia408::DeviceState::kFaultHold;
  } else {
    w |= cia408::kStsReady;
    if ((n.control_word & cia408::kCtlDisable) != 0)
      st = (n.control_word & cia408::kCtlActive) == cia408::kCtlActive ? cia408::DeviceState::kDeviceModeActive
                                                                         : cia408::DeviceState::kHold;
  }
  return cia408::with_state(w, st);
}

void DeviceEmulator::on_sync(int bus, uint8_t counter) {
  std::size_t n_out = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto& spec = map_.nodes[i];
    Node& n = nodes_[i];
    if (spec.bus != bus || n.nmt != NmtState::kOperational) continue;
    // A stuck node repeats the readings of its fault's onset (its counter still advances).
    if (n.fault.stuck && !n.held_valid) {
      n.held = sensors_;
      n.held_spool = n.plant_index >= 0 && spec.kind == protocol::NodeKind::kValve ? spool_measured_[n.plant_index] : 0.0;
      n.held_valid = true;
    }
    if (!n.fault.stuck) n.held_valid = false;
    const SensorReadings& s = n.fault.stuck ? n.held : sensors_;
    can::CanFrame f;
    protocol::CodecError e = protocol::CodecError::kNotFinite;
    if (spec.kind == protocol::NodeKind::kValve) {
      const int j = n.plant_index;
      const double dp = n.fault.pressure_offset_Pa;
      const double spool = n.fault.stuck ? n.held_spool : spool_measured_[j];
      protocol::ValveFeedback m{s.q_rad[j], s.qd_rad_s[j], s.p_A_Pa[j] + dp, s.p_B_Pa[j] + dp, spool, status_word(n), counter};
      e = protocol::encode(m, spec.node_id, f);
    } else if (spec.kind == protocol::NodeKind::kFootMotor) {
      const int j = n.plant_index;
      protocol::FootFeedback m{s.ankle_q_rad[j], s.ankle_qd_rad_s[j], commands_.ankle_tau_Nm[j], status_word(n), counter};
      e = protocol::encode(m, spec.node_id, f);
    } else {
      protocol::ImuFeedback m;
      m.q_WI_wxyz = {s.quat_WB.w(), s.quat_WB.x(), s.quat_WB.y(), s.quat_WB.z()};
      for (int k = 0; k < 3; ++k) {
        m.w_WI_I_radps[k] = s.gyro_B_radps[k] + (k == 0 ? n.fault.gyro_bias_x_radps : 0.0);
        m.a_I_mps2[k] = s.f_B_mps2[k];
      }
      m.status_word = status_word(n);
      m.counter = counter;
      e = protocol::encode(m, spec.node_id, f);
    }
    // kOutOfRange: saturated but valid; kNotFinite: do not send.
    if ((e == protocol::CodecError::kOk || e == protocol::CodecError::kOutOfRange) &&
        feedback_out(static_cast<int>(i), f, counter))
      out_[n_out++] = f;
  }
  send_out(bus, n_out);  // in node order, as one burst
}

// A TPDO1 through the node's feedback faults: garbage kinds that keep the frame's shape, then
// a one-cycle delay (this cycle's frame waits for the next SYNC; the one held goes now), then
// outgoing() (silence, random garbage). True if f is to go out in this SYNC's burst.
bool DeviceEmulator::feedback_out(int node, can::CanFrame& f, uint8_t counter) {
  Node& n = nodes_[node];
  const auto kind = map_.nodes[node].kind;
  const protocol::FrameKind fk = kind == protocol::NodeKind::kValve       ? protocol::FrameKind::kValveFeedback
                                 : kind == protocol::NodeKind::kFootMotor ? protocol::FrameKind::kFootFeedback
                                                                          : protocol::FrameKind::kImuFeedback;
  if (n.fault.garbage != GarbageKind::kFrozenCounter) n.last_counter = counter;
  if (n.fault.garbage != GarbageKind::kNone && n.fault.garbage != GarbageKind::kRandom)
    corrupt_feedback(n.fault.garbage, protocol::frame_spec(fk), n.last_counter, f);
  if (n.fault.delayed) {
    std::swap(f, n.pending);
    const bool had = n.has_pending;
    n.has_pending = true;
    if (!had) return false;
  } else if (n.has_pending) {
    n.has_pending = false;  // the fault ended: the late frame is dropped
  }
  return outgoing(node, f);
}

void DeviceEmulator::service(double t_s) {
  if (t_s + 1e-12 >= next_heartbeat_s_) {
    next_heartbeat_s_ += options_.heartbeat_period_s;
    for (int b = 0; b < static_cast<int>(buses_.size()); ++b) {
      std::size_t n_out = 0;
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        can::CanFrame f;
        if (map_.nodes[i].bus == b &&
            !nodes_[i].fault.heartbeat_silent &&
            protocol::encode(protocol::HeartbeatMsg{nodes_[i].nmt}, map_.nodes[i].node_id, f) == protocol::CodecError::kOk &&
            outgoing(static_cast<int>(i), f))
          out_[n_out++] = f;
      }
      send_out(b, n_out);
    }
  }
  // Controller heartbeat consumer: operational nodes go to their fail-safe on their own.
  if (t_s - last_controller_heartbeat_s_ > options_.heartbeat_timeout_s) {
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      Node& n = nodes_[i];
      if (n.heartbeat_lost || n.nmt != NmtState::kOperational) continue;
      n.heartbeat_lost = true;
      can::CanFrame f;
      if (protocol::encode(protocol::EmcyMsg{0x8130, 0x11, 1}, map_.nodes[i].node_id, f) == protocol::CodecError::kOk)
        send(static_cast<int>(i), f);
    }
  }
  update_commands();
}

void DeviceEmulator::update_commands() {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    const bool active = n.nmt == NmtState::kOperational && !n.heartbeat_lost &&
                        (n.control_word & cia408::kCtlActive) == cia408::kCtlActive;
    const auto kind = map_.nodes[i].kind;
    if (kind == protocol::NodeKind::kValve) {
      commands_.spool[n.plant_index] = active ? n.spool : 0.0;  // fail-safe: spool centred
      if (!active) commands_.tau_des_Nm[n.plant_index] = 0.0;
    } else if (kind == protocol::NodeKind::kFootMotor) {
      commands_.ankle_tau_Nm[n.plant_index] = active ? n.spool : 0.0;  // fail-safe: limp
    }
  }
}

void DeviceEmulator::reboot(int i) {
  Node& n = nodes_[i];
  Node fresh;
  fresh.fault = n.fault;
  fresh.plant_index = n.plant_index;
  n = fresh;
  can::CanFrame hb;
  if (protocol::encode(protocol::HeartbeatMsg{NmtState::kBootUp}, map_.nodes[i].node_id, hb) == protocol::CodecError::kOk)
    send(i, hb);
  n.nmt = NmtState::kPreOperational;
}

void DeviceEmulator::reboot(const std::string& node) {
  const int i = map_.find_node(node);
  if (i < 0) throw std::runtime_error("DeviceEmulator: no node '" + node + "'");
  reboot(i);
}

void DeviceEmulator::send_emcy(const std::string& node, std::uint16_t error_code, std::uint8_t error_register,
                               std::uint8_t fault_code) {
  const int i = map_.find_node(node);
  if (i < 0) throw std::runtime_error("DeviceEmulator: no node '" + node + "'");
  can::CanFrame f;
  if (protocol::encode(protocol::EmcyMsg{error_code, error_register, fault_code}, map_.nodes[i].node_id, f) == protocol::CodecError::kOk)
    send(i, f);
}

void DeviceEmulator::set_silent(const std::string& node, bool on) {
  NodeFault f = fault(node);
  f.silent = on;
  set_fault(node, f);
}

void DeviceEmulator::set_garbage(const std::string& node, bool on) {
  NodeFault f = fault(node);
  f.garbage = on ? GarbageKind::kRandom : GarbageKind::kNone;
  set_fault(node, f);
}

void DeviceEmulator::set_fault(const std::string& node, const NodeFault& fault) {
  const int i = map_.find_node(node);
  if (i < 0) throw std::runtime_error("DeviceEmulator: no node '" + node + "'");
  nodes_[i].fault = fault;
}

const NodeFault& DeviceEmulator::fault(const std::string& node) const {
  const int i = map_.find_node(node);
  if (i < 0) throw std::runtime_error("DeviceEmulator: no node '" + node + "'");
  return nodes_[i].fault;
}

}  // namespace strider::plant
