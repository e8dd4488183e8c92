#pragma once
// The strider telemetry messages as one-line JSON objects (field names as in strider.idl;
// numbers with 10 significant digits, non-finite ones as null). Used by --once --json and by
// `record` (one object per line, with "topic" first).
#include <string>

#include "daemon/telemetry/topics.h"

namespace strider::monitor {

std::string to_json(const dds::RobotStateMsg& m);
std::string to_json(const dds::ControllerStateMsg& m);
std::string to_json(const dds::DaemonTimingMsg& m);
std::string to_json(const dds::FaultEventMsg& m);

/// {"topic": "<topic>", ...the message's members}: one line of a recording.
template <class Msg>
std::string record_line(const char* topic, const Msg& m) {
  return "{\"topic\": \"" + std::string(topic) + "\", " + to_json(m).substr(1);
}

}  // namespace strider::monitor
