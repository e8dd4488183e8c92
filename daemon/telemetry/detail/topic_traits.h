#pragma once
// Internal to strider_dds: for each message type, its idlc C struct, topic descriptor, topic
// name and QoS. Adding a topic: IDL type, C++ message, msg_convert, a specialization
// here, an alias in topics.h and an explicit instantiation in topic_writer.cc / topic_reader.cc.
#include "daemon/telemetry/detail/endpoint.h"
#include "daemon/telemetry/detail/msg_convert.h"
#include "daemon/telemetry/topics.h"

namespace strider::dds::detail {

template <class Msg>
struct TopicTraits;

template <>
struct TopicTraits<OperatorCommandMsg> {
  using CType = strider_msgs_OperatorCommand;
  static const dds_topic_descriptor_t& type() { return strider_msgs_OperatorCommand_desc; }
  static constexpr const char* kName = kCommandTopic;
  static constexpr TopicQos kQos{true, 0, Durability::kVolatile};
  static constexpr int kTakeBatch = 16;  ///< samples per dds_take (~90 bytes each)
};

template <>
struct TopicTraits<FaultEventMsg> {
  using CType = strider_msgs_FaultEvent;
  static const dds_topic_descriptor_t& type() { return strider_msgs_FaultEvent_desc; }
  static constexpr const char* kName = kFaultTopic;
  static constexpr TopicQos kQos{true, 0, Durability::kTransientLocal};
  static constexpr int kTakeBatch = 8;  ///< samples per dds_take (~180 bytes each)
};

template <>
struct TopicTraits<RobotStateMsg> {
  using CType = strider_msgs_RobotState;
  static const dds_topic_descriptor_t& type() { return strider_msgs_RobotState_desc; }
  static constexpr const char* kName = kStateTopic;
  static constexpr TopicQos kQos{false, 1, Durability::kVolatile};
  static constexpr int kTakeBatch = 16;  ///< samples per dds_take (~600 bytes each)
};

template <>
struct TopicTraits<ControllerStateMsg> {
  using CType = strider_msgs_ControllerState;
  static const dds_topic_descriptor_t& type() { return strider_msgs_ControllerState_desc; }
  static constexpr const char* kName = kControllerTopic;
  static constexpr TopicQos kQos{false, 1, Durability::kVolatile};
  static constexpr int kTakeBatch = 16;  ///< ~300 bytes each
};

template <>
struct TopicTraits<DaemonTimingMsg> {
  using CType = strider_msgs_DaemonTiming;
  static const dds_topic_descriptor_t& type() { return strider_msgs_DaemonTiming_desc; }
  static constexpr const char* kName = kTimingTopic;
  static constexpr TopicQos kQos{false, 1, Durability::kVolatile};
  static constexpr int kTakeBatch = 4;  ///< ~500 bytes each
};

}  // namespace strider::dds::detail
