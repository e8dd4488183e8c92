#pragma once
// The strider DDS topics (ARCHITECTURE.md, DDS): name, message, QoS, writer and reader types.
// Types are defined once in strider.idl (module strider_msgs); the messages here are their
// plain C++ mirrors. Every topic is reliable and keep-all on both writer and reader.
#include "daemon/telemetry/fault_event.h"
#include "daemon/telemetry/operator_command.h"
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

}  // namespace strider::dds
