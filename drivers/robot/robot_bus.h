#pragma once
// RobotBus: striderd's side of the robot's CAN buses (docs/can-protocol.md): the CANopen
// master for the valve nodes, foot motors and IMU of config/can/can_map.yaml.
//  - NMT: reset-communication / start / enter-pre-operational to all nodes; boot-up and
//    heartbeats consumed per node (NMT state, age); the controller heartbeat produced.
//  - One servo cycle: start_cycle() sends SYNC (counter 1..240) on every bus; collect()
//    drains the buses until every node's TPDO1 with that counter arrived (or a deadline)
//    and decodes them into a controller::SensorFrame (SI units, controller joint order);
//    send_commands() encodes the two leg commands from a controller::ActuatorCommand.
//  - Every bad frame is rejected by the codecs and counted (per node and per CodecError);
//    feedback with another cycle's counter (stale, repeated, frozen) is rejected, so a
//    node whose counter freezes counts as missing. EMCY frames are decoded and kept.
//  - Sends never block: a full TX queue (ENOBUFS / EAGAIN) is counted, never waited on.
// Construction and set_*() are set-up; everything else is real-time safe (no allocation,
// lock or exception; the only blocking call is poll(2) on the bus descriptors in collect()).
#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "control/controller/stage_types.h"
#include "drivers/can/can_bus.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/codec_error.h"
#include "drivers/protocol/messages.h"

namespace strider::drivers {

struct RobotBusSettings {
  double heartbeat_period_s = 0.02;        ///< controller heartbeat producer period (50 Hz)
  double node_heartbeat_timeout_s = 0.05;  ///< a node is lost after this long without its heartbeat
};

/// What the master knows of one node (indexed like CanMap::nodes).
struct NodeHealth {
  protocol::NmtState nmt = protocol::NmtState::kBootUp;  ///< from its last heartbeat / boot-up
  bool heard = false;              ///< any heartbeat or boot-up seen since the last reset_nodes()
  bool booted = false;             ///< boot-up (heartbeat state 0) seen since the last reset_nodes()
  std::uint64_t reboots = 0;       ///< boot-ups of this node after it reported operational (it restarted on its own)
  double last_heartbeat_s = -1.0;  ///< bus time of its last heartbeat
  std::int64_t last_feedback_cycle = -1;  ///< cycle of its last accepted TPDO1
  int missed_cycles = 0;           ///< consecutive cycles without an accepted TPDO1
  std::uint16_t status_word = 0;   ///< CiA 408 status word of its last TPDO1
  std::uint64_t feedback_frames = 0;      ///< accepted TPDO1s
  std::uint64_t rejected_frames = 0;      ///< its frames the codecs rejected (any reason)
  protocol::CodecError last_feedback_reject = protocol::CodecError::kOk;  ///< why its last refused TPDO1 was refused
  std::int64_t last_reject_cycle = -1;    ///< cycle of that refusal
  std::uint64_t emcy_count = 0;
  protocol::EmcyMsg last_emcy{};
  double last_emcy_s = -1.0;
};

/// Bus-level counters (monotonic).
struct RobotBusCounters {
  std::uint64_t cycles = 0;
  std::uint64_t incomplete_cycles = 0;     ///< collect() deadlines with feedback missing
  std::uint64_t unknown_frames = 0;        ///< COB-IDs no node of the map uses
  std::uint64_t tx_no_buffer = 0;          ///< sends refused for a full TX queue (ENOBUFS / EAGAIN)
  std::uint64_t tx_errors = 0;             ///< other send failures (bus-off, disconnected, ...)
  std::uint64_t encode_errors = 0;         ///< leg command fields saturated to their range or replaced (not finite)
  std::uint64_t nonfinite_commands = 0;    ///< spool / torque set-points that were NaN or inf (sent as 0)
  protocol::CodecErrorCounts rejected;     ///< by reason, over all nodes
};

class RobotBus {
 public:
  /// `buses[i]` is the open bus for map.buses[i] (not owned, must outlive this). Throws
  /// std::invalid_argument if the map lacks a valve for a hydraulic joint, a foot motor or the IMU.
  RobotBus(const protocol::CanMap& map, std::vector<can::CanBus*> buses, const RobotBusSettings& settings);

  /// NMT reset communication to all nodes (they answer with boot-up) and forget their state.
  void reset_nodes(double t_s);
  /// NMT start (operational) / enter pre-operational to all nodes.
  void start_nodes();
  void stop_nodes();

  /// Begin servo cycle `cycle` at bus time t_s: SYNC with the next counter on every bus, and
  /// the controller heartbeat when due.
  void start_cycle(std::int64_t cycle, double t_s);
  /// Drain frames until every node with `expect[i]` answered this cycle, CLOCK_MONOTONIC
  /// deadline_ns passed or `*abort` became true (checked at least every 10 ms: a long lockstep
  /// wait ends promptly on shutdown). Decodes feedback into frame(); true when all expected came.
  bool collect(std::int64_t deadline_ns, const std::vector<bool>& expect, const std::atomic<bool>* abort = nullptr);
  /// Handle pending frames without waiting (heartbeats / EMCY between cycles).
  void drain(double t_s);

  /// Encode and send both leg commands: spool set-points, desired torques and foot torques
  /// of `a`, with the given CiA 408 control words, answering the current cycle's counter.
  /// Whatever `a` holds, no spool set-point outside [-1, 1] reaches the bus: values beyond
  /// are saturated, NaN / inf are sent as 0 (spool centred, no torque) and counted.
  void send_commands(const controller::ActuatorCommand& a, std::uint16_t valve_control,
                     std::uint16_t foot_control);

  /// Latest feedback (values of a node that did not answer keep their last value).
  const controller::SensorFrame& frame() const { return frame_; }
  /// Cycle in which the IMU's / each node's last TPDO1 was accepted (-1: never).
  std::int64_t imu_cycle() const { return nodes_[imu_node_].last_feedback_cycle; }
  const std::vector<NodeHealth>& nodes() const { return nodes_; }
  const protocol::CanMap& map() const { return map_; }
  const RobotBusCounters& counters() const { return counters_; }
  std::uint8_t sync_counter() const { return sync_counter_; }
  std::int64_t cycle() const { return cycle_; }
  /// True when every node reported `state` in its last heartbeat.
  bool all_nodes_in(protocol::NmtState state) const;
  /// True when a boot-up was seen from every node since reset_nodes().
  bool all_nodes_booted() const;
  /// Bus status of bus b (bus-off, counters).
  can::CanBusStatus bus_status(int b) const { return buses_[b]->status(); }

 private:
  void drain_bus(int bus, double t_s);  // every pending frame of one bus
  void handle(int bus, const can::CanFrame& f, double t_s);
  void on_feedback(int node, const can::CanFrame& f);
  void count(can::CanStatus s);  // a refused send into counters_
  void send(int bus, const can::CanFrame& f);
  void send_all(const can::CanFrame& f);
  void send_all(std::span<const can::CanFrame> frames);  // on every bus, one send_batch per bus

  protocol::CanMap map_;
  std::vector<can::CanBus*> buses_;
  RobotBusSettings settings_;
  std::vector<NodeHealth> nodes_;
  std::vector<int> node_joint_;               ///< node -> hydraulic joint / ankle index, -1 for the IMU
  std::array<int, 128> node_by_id_{};         ///< CANopen node id -> node index (-1: none)
  int imu_node_ = -1;
  std::vector<std::array<int, protocol::kValvesPerLeg>> leg_joints_;  ///< per leg, slot -> joint index
  std::vector<int> leg_ankle_;                ///< per leg, ankle index
  std::vector<int> pollfds_;                  ///< bus descriptors (reserved at construction)
  controller::SensorFrame frame_;
  RobotBusCounters counters_;
  std::uint8_t sync_counter_ = 0;
  std::int64_t cycle_ = -1;
  double t_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  bool drained_once_ = false;  ///< every bus read until empty at least once (collect polls only signalled ones)
};

}  // namespace strider::drivers
