#pragma once
// The strider DDS topics (ARCHITECTURE.md, DDS): name, message, QoS, writer and reader types.
// Types are defined once in strider.idl (module strider_msgs); the messages here are their
// plain C++ mirrors. Commands and faults are reliable keep-all on writer and reader; state,
// controller and timing are best effort keep-last 1 (docs/telemetry.md).
#include "daemon/telemetry/controller_state_msg.h"
#include "daemon/telemetry/daemon_timing_msg.h"
#include "daemon/telemetry/fault_event.h"
#include "daemon/telemetry/operator_command.h"
#include "daemon/telemetry/robot_state_msg.h"
#include "daemon/telemetry/topic_reader.h"
#include "daemon/telemetry/topic_writer.h"

namespace strider::dds {

/// OperatorCommand: reliable, keep-all, volatile. Operators / the scenario runner write,
/// striderd's command intake (telemetry thread) reads.
inline constexpr const char* kCommandTopic = "strider/command";
using CommandWriter = TopicWriter<OperatorCommandMsg>;
using CommandReader = TopicReader<OperatorCommandMsg>;

/// FaultEvent: reliable, keep-all, transient-local: a reader started later still gets every
/// event of the writer's lifetime, so publish transitions (raised / cleared), never a fault's
/// state at a fixed rate. striderd writes; monitors and recorders read.
/// Cyclone 0.10 acknowledges a late reader's history on receipt but delivers it only once that
/// reader is in sync, and drops it if the writer goes away first: a fault writer should live
/// as long as its process, not exit right after wait_for_acks.
inline constexpr const char* kFaultTopic = "strider/faults";
using FaultWriter = TopicWriter<FaultEventMsg>;
using FaultReader = TopicReader<FaultEventMsg>;

/// RobotState: best effort, keep-last 1, volatile, 500 Hz (dds.state_decimation). striderd's
/// telemetry thread writes; a reader that takes less often sees the latest sample only unless
/// it asks for a deeper history (TopicReader's history_depth, e.g. a recorder).
inline constexpr const char* kStateTopic = "strider/state";
using StateWriter = TopicWriter<RobotStateMsg>;
using StateReader = TopicReader<RobotStateMsg>;

/// ControllerState: best effort, keep-last 1, volatile, 100 Hz.
inline constexpr const char* kControllerTopic = "strider/controller";
using ControllerWriter = TopicWriter<ControllerStateMsg>;
using ControllerReader = TopicReader<ControllerStateMsg>;

/// DaemonTiming: best effort, keep-last 1, volatile, 1 Hz.
inline constexpr const char* kTimingTopic = "strider/timing";
using TimingWriter = TopicWriter<DaemonTimingMsg>;
using TimingReader = TopicReader<DaemonTimingMsg>;

}  // namespace strider::dds
