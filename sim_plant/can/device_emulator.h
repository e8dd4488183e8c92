#pragma once
// CAN device emulation of the robot's nodes (config/can/can_map.yaml) on top of a
// PlantSim: valve nodes, foot motors and the IMU answer as the real devices would.
//  - NMT (CiA 301): boot-up heartbeat, pre-operational; Start -> operational; Stop; resets.
//  - Heartbeat producer every heartbeat_period_s; controller heartbeat (0x700 + controller
//    id) consumed: when it stops for heartbeat_timeout_s a node goes to its fail-safe
//    (spool 0 / motor torque 0), sets kStsHeartbeatLost and sends EMCY 0x8130 once.
//  - Valve nodes follow CiA 408 (cia408.h): the spool set-point of the leg command is used
//    only when operational and the control word is kCtlActive (DEVICE MODE ACTIVE);
//    otherwise HOLD / disabled -> spool 0.
//  - On SYNC each operational node sends its TPDO1 (feedback) from the plant's sensors; the
//    TPDOs of one bus (and the producer heartbeats) go out in one CanBus::send_batch.
//  - Fault tests (node_fault.h): a node can be silenced, send garbage (random, wrong DLC,
//    out-of-range field, frozen counter), freeze its values, answer late, offset its
//    pressures or (the IMU) bias its rate gyro.
// poll()/on_sync() are allocation-free after construction.
#include <poll.h>

#include <array>
#include <vector>

#include "drivers/can/can_bus.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/messages.h"
#include "sim_plant/can/node_fault.h"
#include "sim_plant/plant/plant_types.h"

namespace strider::plant {

struct EmulatorOptions {
  double heartbeat_period_s = 0.02;    ///< node heartbeat producer period (50 Hz, docs/can-protocol.md)
  double heartbeat_timeout_s = 0.05;   ///< controller heartbeat consumer time-out (2.5 controller periods)
};

class DeviceEmulator {
 public:
  /// `buses[i]` is the open bus for map.buses[i] (not owned). Throws on a map that does not
  /// name every plant joint. Sends nothing until start(t).
  DeviceEmulator(const protocol::CanMap& map, std::vector<can::CanBus*> buses, const EmulatorOptions& options = {});

  /// Power-on at t_s: every node sends its boot-up heartbeat and enters pre-operational.
  void start(double t_s);

  /// Handle every pending frame on every bus at plant time t_s. Returns the number of SYNC
  /// frames seen on bus `sync_bus` (the lockstep clock); sync_counter() is the last one.
  int poll(double t_s, int sync_bus = 0);
  /// Wait up to timeout_ns for a frame on bus `bus`, then poll(). Returns SYNCs seen on it.
  int wait(double t_s, int bus, int64_t timeout_ns);
  /// Wait up to timeout_ns for a frame on any bus, then poll() (sync_bus 0).
  void wait_any(double t_s, int64_t timeout_ns);
  /// SYNC frames received on bus `bus` since construction (the lockstep clock: the plant steps
  /// once every bus has seen the cycle's SYNC, so every node answered it from the same sample).
  long syncs_seen(int bus) const { return syncs_seen_[bus]; }
  /// The smallest syncs_seen() over the buses.
  long syncs_seen_on_all() const;
  /// Lockstep: once a SYNC completes a cycle (every bus has seen it), poll() handles no more
  /// frames until consume_cycle(): the plant steps first, so a leg command that answers this
  /// cycle's feedback can never act in this cycle's period (deterministic timing).
  void set_cycle_hold(bool on) { cycle_hold_ = on; }
  bool cycle_ready() const { return syncs_seen_on_all() > cycles_consumed_; }
  /// Lockstep: the cycle is stepped. Frames await_commands() kept are handled, in order, by
  /// the next poll() / wait_any().
  void consume_cycle() {
    ++cycles_consumed_;
    answered_counter_ = sync_counter_;
  }
  /// Lockstep: true when every leg's latest command answers the SYNC of the cycle consumed last
  /// (the command its nodes apply over the coming period), or no cycle was consumed yet.
  bool commands_current() const;
  /// Lockstep, a cycle ready but commands_current() false: reads the buses for up to timeout_ns
  /// of wall time for the missing leg commands. The kernel's vcan loopback can deliver a frame
  /// after one its sender wrote later (per-CPU receive backlogs, docs/vcan.md), so a leg
  /// command can arrive after the next SYNC. Every other frame read meanwhile is kept (up to
  /// kMaxKeptFrames, then the buses wait) and handled after consume_cycle(). True if they came;
  /// false at the timeout or as soon as a bus brings two more SYNCs (the controller moved on).
  bool await_commands(double t_s, int64_t timeout_ns);
  /// Lockstep, a cycle ready: true when some bus has already carried a later SYNC. A controller
  /// in lockstep sends the next SYNC only after every reply to this one, so that one no longer
  /// waits for the plant (its reply timeout, its fallback clock): a missing command then is not
  /// late but not coming, and is not waited for.
  bool controller_ahead() const;
  /// The SYNC counter whose answer the next step needs (0: none).
  uint8_t answered_counter() const { return answered_counter_; }
  static constexpr std::size_t kMaxKeptFrames = 256;

  /// Producer heartbeats and the controller-heartbeat watchdog at time t_s.
  void service(double t_s);

  /// Commands for the plant from the latest leg commands, fail-safe applied.
  const ActuatorCommands& commands() const { return commands_; }

  /// Fault injection: node (by name) silent, or sending random payloads in its frames.
  void set_silent(const std::string& node, bool on);
  void set_garbage(const std::string& node, bool on);
  /// Fault injection: replaces node's fault (throws naming the node if the map has none).
  void set_fault(const std::string& node, const NodeFault& fault);
  const NodeFault& fault(const std::string& node) const;
  /// Fault injection: the node restarts as after a power glitch (boot-up heartbeat, then
  /// pre-operational: no feedback until the controller starts it again).
  void reboot(const std::string& node);
  /// Fault injection: node sends one EMCY frame (CiA 301) with this error code, error
  /// register and strider fault code, as a node reporting an internal fault does.
  void send_emcy(const std::string& node, std::uint16_t error_code, std::uint8_t error_register, std::uint8_t fault_code);

  /// Feed the sensor readings and the valves' spool positions (LVDT, normalised) the next
  /// SYNC answers with (call after each plant step).
  void set_sensors(const SensorReadings& s, const std::array<double, kNumHydraulic>& spool_measured) {
    sensors_ = s;
    spool_measured_ = spool_measured;
  }

  protocol::NmtState nmt_state(int node) const { return nodes_[node].nmt; }
  uint8_t sync_counter() const { return sync_counter_; }
  const protocol::CanMap& map() const { return map_; }

 private:
  struct Node {
    protocol::NmtState nmt = protocol::NmtState::kBootUp;
    uint16_t control_word = 0;
    bool heartbeat_lost = false;
    NodeFault fault;
    int plant_index = -1;   ///< hydraulic joint, ankle index, or -1 (IMU)
    double spool = 0.0;     ///< latest valve set-point / motor torque
    // Fault state: the readings a stuck node repeats, the counter a frozen one repeats, the
    // TPDO1 a delayed one has not sent yet.
    bool held_valid = false;
    SensorReadings held{};
    double held_spool = 0.0;
    uint8_t last_counter = 0;
    bool has_pending = false;
    can::CanFrame pending{};
  };
  static constexpr int kMaxPollBuses = 8;
  // Reads the buses that fds (n_fds entries, from fill_pollfds) report readable and those
  // marked unread_, until each is empty or the cycle hold stops it.
  int poll_ready(double t_s, int sync_bus, const pollfd* fds, int n_fds);
  int fill_pollfds(pollfd* fds);
  void mark_all_unread();
  void handle(int bus, const can::CanFrame& f, double t_s, int& syncs, int sync_bus);
  // A leg command answering answered_counter_ on `bus` (the one await_commands() waits for).
  bool is_awaited_command(int bus, const can::CanFrame& f) const;
  void on_sync(int bus, uint8_t counter);
  void send(int node, can::CanFrame& f);
  // Applies node's fault injection to f; false if the node is silenced (nothing to send).
  bool outgoing(int node, can::CanFrame& f);
  // A TPDO1 through the node's feedback faults (shape-keeping garbage, one-cycle delay), then
  // outgoing(); false if nothing goes out this cycle.
  bool feedback_out(int node, can::CanFrame& f, uint8_t counter);
  // Sends out_[0..n) on `bus` in one CanBus::send_batch (one hub message on the virtual bus).
  void send_out(int bus, std::size_t n);
  void reboot(int node);
  void update_commands();
  uint16_t status_word(const Node& n) const;

  protocol::CanMap map_;
  std::vector<can::CanBus*> buses_;
  EmulatorOptions options_;
  std::vector<Node> nodes_;
  ActuatorCommands commands_{};
  SensorReadings sensors_{};
  std::array<double, kNumHydraulic> spool_measured_{};
  double last_controller_heartbeat_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  uint8_t sync_counter_ = 0;
  std::vector<long> syncs_seen_;
  std::vector<can::CanFrame> out_;          ///< one bus's frames of one SYNC / heartbeat round (nodes_.size())
  std::vector<can::CanStatus> out_status_;
  /// Per bus: 1 if it may hold frames its descriptor does not signal (read stopped by the cycle
  /// hold, a set-up call's stash, the rest of a batch packet); 0 after a read found it empty.
  std::vector<char> unread_;
  bool cycle_hold_ = false;
  long cycles_consumed_ = 0;
  uint8_t answered_counter_ = 0;       ///< SYNC counter of the cycle consumed last (0: none)
  std::vector<uint8_t> leg_counter_;   ///< per leg, counter of its latest command (0: none)
  struct KeptFrame {
    int bus = 0;
    can::CanFrame frame{};
  };
  std::vector<KeptFrame> kept_;        ///< read by await_commands(), not handled yet (reserved kMaxKeptFrames)
  uint32_t garbage_state_ = 0x12345678u;
};

}  // namespace strider::plant
