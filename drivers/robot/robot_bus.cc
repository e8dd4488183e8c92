#include "drivers/robot/robot_bus.h"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/robot/robot_config.h"
#include "drivers/protocol/codecs.h"
#include "drivers/protocol/frame_table.h"

namespace strider::drivers {
namespace {

using protocol::CodecError;
using protocol::NodeKind;

template <class Names>
int index_of(const Names& names, const std::string& name) {
  for (int i = 0; i < static_cast<int>(names.size()); ++i)
    if (names[i] == name) return i;
  return -1;
}

std::int64_t now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

RobotBus::RobotBus(const protocol::CanMap& map, std::vector<can::CanBus*> buses, const RobotBusSettings& settings)
    : map_(map), buses_(std::move(buses)), settings_(settings), nodes_(map.nodes.size()),
      node_joint_(map.nodes.size(), -1) {
  if (buses_.size() != map_.buses.size())
    throw std::invalid_argument("RobotBus: " + std::to_string(map_.buses.size()) + " buses in the CAN map, " +
                                std::to_string(buses_.size()) + " opened");
  node_by_id_.fill(-1);
  std::array<bool, robot::kNumHydraulicJoints> valve{};
  std::array<bool, robot::kNumFootMotors> foot{};
  for (std::size_t i = 0; i < map_.nodes.size(); ++i) {
    const protocol::NodeSpec& n = map_.nodes[i];
    node_by_id_[n.node_id & 0x7F] = static_cast<int>(i);
    if (n.kind == NodeKind::kValve) {
      node_joint_[i] = index_of(robot::kHydraulicJointNames, n.name);
      if (node_joint_[i] < 0) throw std::invalid_argument("CAN map: valve node '" + n.name + "' is not a hydraulic joint");
      valve[node_joint_[i]] = true;
    } else if (n.kind == NodeKind::kFootMotor) {
      node_joint_[i] = index_of(robot::kFootMotorJointNames, n.name);
      if (node_joint_[i] < 0) throw std::invalid_argument("CAN map: foot node '" + n.name + "' is not an ankle");
      foot[node_joint_[i]] = true;
    } else {
      imu_node_ = static_cast<int>(i);
    }
  }
  for (int j = 0; j < robot::kNumHydraulicJoints; ++j)
    if (!valve[j]) throw std::invalid_argument("CAN map: no valve node for " + std::string(robot::kHydraulicJointNames[j]));
  for (int j = 0; j < robot::kNumFootMotors; ++j)
    if (!foot[j]) throw std::invalid_argument("CAN map: no foot node for " + std::string(robot::kFootMotorJointNames[j]));
  if (imu_node_ < 0) throw std::invalid_argument("CAN map: no imu node");
  for (const protocol::LegSpec& leg : map_.legs) {
    std::array<int, protocol::kValvesPerLeg> slots{};
    for (int s = 0; s < protocol::kValvesPerLeg; ++s) slots[s] = node_joint_[leg.valve_nodes[s]];
    leg_joints_.push_back(slots);
    leg_ankle_.push_back(node_joint_[leg.foot_node]);
  }
  pollfds_.reserve(buses_.size());
}

void RobotBus::count(can::CanStatus s) {
  if (s == can::CanStatus::kOk) return;
  if (s == can::CanStatus::kNoBuffer) ++counters_.tx_no_buffer;
  else ++counters_.tx_errors;
}

void RobotBus::send(int bus, const can::CanFrame& f) { count(buses_[bus]->send(f)); }

void RobotBus::send_all(const can::CanFrame& f) { send_all({&f, 1}); }

void RobotBus::send_all(std::span<const can::CanFrame> frames) {
  std::array<can::CanStatus, 4> status{};
  for (int b = 0; b < static_cast<int>(buses_.size()); ++b) {
    for (std::size_t k = 0; k < frames.size(); k += status.size()) {
      const std::span<const can::CanFrame> part = frames.subspan(k, std::min(status.size(), frames.size() - k));
      buses_[b]->send_batch(part, status);
      for (std::size_t i = 0; i < part.size(); ++i) count(status[i]);
    }
  }
}

void RobotBus::reset_nodes(double t_s) {
  for (NodeHealth& n : nodes_) n = NodeHealth{};
  can::CanFrame f;
  if (protocol::encode(protocol::NmtMsg{protocol::NmtCommandCode::kResetCommunication, 0}, f) == CodecError::kOk)
    send_all(f);
  t_s_ = t_s;
}

void RobotBus::start_nodes() {
  can::CanFrame f;
  if (protocol::encode(protocol::NmtMsg{protocol::NmtCommandCode::kStart, 0}, f) == CodecError::kOk) send_all(f);
}

void RobotBus::stop_nodes() {
  can::CanFrame f;
  if (protocol::encode(protocol::NmtMsg{protocol::NmtCommandCode::kEnterPreOperational, 0}, f) == CodecError::kOk)
    send_all(f);
}

void RobotBus::start_cycle(std::int64_t cycle, double t_s) {
  cycle_ = cycle;
  t_s_ = t_s;
  ++counters_.cycles;
  sync_counter_ = protocol::next_counter(sync_counter_ == 0 ? protocol::kCounterMax : sync_counter_);
  for (NodeHealth& n : nodes_) ++n.missed_cycles;  // cleared by an accepted TPDO of this cycle
  // SYNC, then the heartbeat when due: one send_batch per bus.
  std::array<can::CanFrame, 2> out;
  std::size_t n = 0;
  if (protocol::encode(protocol::SyncMsg{sync_counter_}, out[n]) == CodecError::kOk) ++n;
  if (t_s + 1e-9 >= next_heartbeat_s_) {
    next_heartbeat_s_ = t_s + settings_.heartbeat_period_s;
    if (protocol::encode(protocol::HeartbeatMsg{protocol::NmtState::kOperational}, map_.controller_node_id, out[n]) ==
        CodecError::kOk)
      ++n;
  }
  send_all({out.data(), n});
  frame_.t_s = t_s;
}

bool RobotBus::collect(std::int64_t deadline_ns, const std::vector<bool>& expect, const std::atomic<bool>* abort) {
  constexpr std::int64_t kAbortCheckNs = 10'000'000;
  const auto complete = [&] {
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (expect[i] && nodes_[i].last_feedback_cycle != cycle_) return false;
    return true;
  };
  pollfd fds[8];
  const int nb = std::min<int>(static_cast<int>(buses_.size()), 8);
  // Only the buses poll(2) reports: every read here and in drain() goes on until the bus is
  // empty, so a backend holds no frame its descriptor does not show (frames a set-up call
  // held back are read by the first full drain).
  if (!drained_once_) drain(t_s_);
  for (int b = 0; b < nb; ++b)
    if (buses_[b]->native_handle() < 0) drain_bus(b, t_s_);  // a lost backend: reading it reconnects
  for (;;) {
    if (complete()) return true;
    std::int64_t left = deadline_ns - now_ns();
    if (left <= 0 || (abort && abort->load(std::memory_order_relaxed))) break;
    left = std::min(left, kAbortCheckNs);
    for (int b = 0; b < nb; ++b) fds[b] = pollfd{buses_[b]->native_handle(), POLLIN, 0};
    // ppoll: nanosecond timeout (poll(2)'s milliseconds would overshoot a sub-ms deadline).
    const timespec ts{static_cast<time_t>(left / 1'000'000'000), static_cast<long>(left % 1'000'000'000)};
    if (::ppoll(fds, static_cast<nfds_t>(nb), &ts, nullptr) <= 0) continue;
    for (int b = 0; b < nb; ++b)
      if (fds[b].revents != 0) drain_bus(b, t_s_);
  }
  ++counters_.incomplete_cycles;
  return false;
}

void RobotBus::drain(double t_s) {
  for (int b = 0; b < static_cast<int>(buses_.size()); ++b) drain_bus(b, t_s);
  drained_once_ = true;
}

void RobotBus::drain_bus(int b, double t_s) {
  can::CanFrame f;
  while (buses_[b]->poll(f) == can::CanStatus::kOk) handle(b, f, t_s);
}

void RobotBus::handle(int bus, const can::CanFrame& f, double t_s) {
  if (f.is_error() || f.is_rtr() || f.is_extended()) {
    ++counters_.unknown_frames;
    return;
  }
  const protocol::CobId cob = protocol::split_cob_id(f.id());
  const int node = node_by_id_[cob.node];
  // Own traffic of another master, NMT and SYNC: not for us.
  if (cob.function == 0x000 || (cob.function == 0x080 && cob.node == 0)) return;
  if (node < 0 || map_.nodes[node].bus != bus) {
    if (cob.function == 0x700 && cob.node == map_.controller_node_id) return;  // our heartbeat echoed
    if (cob.function == 0x200) return;                                         // leg commands
    ++counters_.unknown_frames;
    return;
  }
  NodeHealth& h = nodes_[node];
  const std::uint8_t id = map_.nodes[node].node_id;
  switch (cob.function) {
    case 0x700: {
      protocol::HeartbeatMsg m;
      if (counters_.rejected.count(protocol::decode(f, id, m)) != CodecError::kOk) break;
      if (m.state == protocol::NmtState::kBootUp && h.nmt == protocol::NmtState::kOperational) ++h.reboots;
      h.nmt = m.state;
      h.heard = true;
      if (m.state == protocol::NmtState::kBootUp) h.booted = true;
      h.last_heartbeat_s = t_s;
      return;
    }
    case 0x080: {
      protocol::EmcyMsg m;
      if (counters_.rejected.count(protocol::decode(f, id, m)) != CodecError::kOk) break;
      ++h.emcy_count;
      h.last_emcy = m;
      h.last_emcy_s = t_s;
      return;
    }
    case 0x180:
      on_feedback(node, f);
      return;
    default:
      ++counters_.unknown_frames;
      return;
  }
  ++h.rejected_frames;
}

void RobotBus::on_feedback(int node, const can::CanFrame& f) {
  NodeHealth& h = nodes_[node];
  const protocol::NodeSpec& spec = map_.nodes[node];
  const int j = node_joint_[node];
  // Feedback must answer this cycle's SYNC: another counter is stale, repeated or frozen.
  const auto check = [&](CodecError e, std::uint8_t counter) {
    if (e == CodecError::kOk && counter != sync_counter_)
      e = h.last_feedback_cycle == cycle_ ? CodecError::kRepeatedCounter : CodecError::kStaleCounter;
    if (counters_.rejected.count(e) == CodecError::kOk) return true;
    ++h.rejected_frames;
    h.last_feedback_reject = e;
    h.last_reject_cycle = cycle_;
    return false;
  };
  if (spec.kind == NodeKind::kValve) {
    protocol::ValveFeedback m;
    const CodecError e = protocol::decode(f, spec.node_id, m);  // before reading m.counter
    if (!check(e, m.counter)) return;
    frame_.q_rad[j] = m.pos_rad;
    frame_.qd_rad_s[j] = m.vel_radps;
    frame_.p_A_Pa[j] = m.p_A_Pa;
    frame_.p_B_Pa[j] = m.p_B_Pa;
    h.status_word = m.status_word;
  } else if (spec.kind == NodeKind::kFootMotor) {
    protocol::FootFeedback m;
    const CodecError e = protocol::decode(f, spec.node_id, m);  // before reading m.counter
    if (!check(e, m.counter)) return;
    frame_.ankle_q_rad[j] = m.pos_rad;
    frame_.ankle_qd_rad_s[j] = m.vel_radps;
    h.status_word = m.status_word;
  } else {
    protocol::ImuFeedback m;
    const CodecError e = protocol::decode(f, spec.node_id, m);  // before reading m.counter
    if (!check(e, m.counter)) return;
    frame_.imu.quat_WB = Eigen::Quaterniond(m.q_WI_wxyz[0], m.q_WI_wxyz[1], m.q_WI_wxyz[2], m.q_WI_wxyz[3]).normalized();
    frame_.imu.gyro_B_radps = Eigen::Vector3d(m.w_WI_I_radps[0], m.w_WI_I_radps[1], m.w_WI_I_radps[2]);
    frame_.imu.f_B_mps2 = Eigen::Vector3d(m.a_I_mps2[0], m.a_I_mps2[1], m.a_I_mps2[2]);
    h.status_word = m.status_word;
  }
  h.last_feedback_cycle = cycle_;
  h.missed_cycles = 0;
  ++h.feedback_frames;
}

void RobotBus::send_commands(const controller::ActuatorCommand& a, std::uint16_t valve_control,
                             std::uint16_t foot_control) {
  // Not finite -> 0 (counted); the encoder saturates the rest to the field ranges.
  const auto finite_or_zero = [this](double v) {
    if (std::isfinite(v)) return v;
    ++counters_.nonfinite_commands;
    return 0.0;
  };
  for (std::size_t l = 0; l < map_.legs.size(); ++l) {
    protocol::LegCommand m;
    for (int s = 0; s < protocol::kValvesPerLeg; ++s) {
      const int j = leg_joints_[l][s];
      m.valve[s].spool_setpoint = std::clamp(finite_or_zero(a.spool[j]), -1.0, 1.0);
      m.valve[s].tau_des_Nm = finite_or_zero(a.tau_des_Nm[j]);
      m.valve[s].control_word = valve_control;
    }
    m.foot.tau_cmd_Nm = finite_or_zero(a.ankle_tau_Nm[leg_ankle_[l]]);
    m.foot.control_word = foot_control;
    m.counter = sync_counter_;
    can::CanFrame f;
    const CodecError e = protocol::encode(m, map_.legs[l].group_id, f);
    if (e != CodecError::kOk) ++counters_.encode_errors;
    if (e == CodecError::kOk || e == CodecError::kOutOfRange) send(map_.legs[l].bus, f);
  }
}

bool RobotBus::all_nodes_in(protocol::NmtState state) const {
  return std::all_of(nodes_.begin(), nodes_.end(), [&](const NodeHealth& n) { return n.heard && n.nmt == state; });
}

bool RobotBus::all_nodes_booted() const {
  return std::all_of(nodes_.begin(), nodes_.end(), [](const NodeHealth& n) { return n.booted; });
}

}  // namespace strider::drivers
