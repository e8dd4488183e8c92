#pragma once
// can-utils candump log lines ("candump -L"): "(1702540800.123456) vcan0 123#DEADBEEF",
// 29-bit ids as 8 hex digits, remote frames "123#R", CAN FD "123##<flags><data>" with one hex
// digit of CANFD_* flags, error frames with CAN_ERR_FLAG in the 8-digit id. Not real-time
// (formatting uses std::string).
#include <string>

#include "drivers/can/can_frame.h"

namespace strider::can {

/// One log line: its timestamp (CLOCK_REALTIME ns), interface name and frame.
struct CandumpRecord {
  int64_t timestamp_ns = 0;
  std::string iface;
  CanFrame frame;
};

/// Formats frame as a candump log line (no trailing newline); timestamp in microseconds.
std::string format_candump_line(const CanFrame& frame, const std::string& iface);

/// Parses one log line; returns false (and a reason in *error if given) for a malformed line.
bool parse_candump_line(const std::string& line, CandumpRecord& out, std::string* error = nullptr);

}  // namespace strider::can
