#pragma once
// Runs one CAN frame through every strider decoder (drivers/protocol/codecs.h) and checks what
// each accepts against the protocol's ranges (docs/can-protocol.md). Shared by the libFuzzer
// target fuzz_can_codecs and the random-frame unit test test_codec_fuzz.
#include <cstddef>

#include "drivers/can/can_frame.h"

namespace strider::fuzz {

/// Called with a description when an accepted message breaks a range; must not return normally
/// in a fuzzer (abort), may record and return in a unit test.
using ViolationHandler = void (*)(const char* what);

/// Number of decoders that accepted `f` (0..8); calls `on_violation` for each accepted message
/// with a field out of its range.
std::size_t decode_all(const can::CanFrame& f, ViolationHandler on_violation);

}  // namespace strider::fuzz
