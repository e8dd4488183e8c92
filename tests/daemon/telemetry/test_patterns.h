#pragma once
// The i-th command / fault event the DDS tests send, and exact (bitwise) comparison of what
// arrived. Shared by the test binary and dds_test_sender, so both sides agree on the data.
#include <string>

#include "daemon/telemetry/fault_event.h"
#include "daemon/telemetry/operator_command.h"

namespace strider::dds::test {

/// Command i from `sender`: seq i, every mode in turn, doubles with full mantissas, signed
/// zero and extremes (a transport must not round or canonicalize them).
OperatorCommandMsg command_pattern(const std::string& sender, int i);
/// Fault event i from `source`.
FaultEventMsg fault_pattern(const std::string& source, int i);

/// Empty if equal field by field (doubles compared bit for bit), else what differs.
std::string compare(const OperatorCommandMsg& expected, const OperatorCommandMsg& got);
std::string compare(const FaultEventMsg& expected, const FaultEventMsg& got);

}  // namespace strider::dds::test
