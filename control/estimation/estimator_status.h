#pragma once
// Status codes returned by every real-time estimator update (STYLE.md 6: the
// real-time path never throws; it reports and counts).
#include <cstdint>

namespace strider::estimation {

enum class EstimatorStatus : std::uint8_t {
  kOk = 0,
  kInitialized,  ///< first valid sample (or first after a reset) initialised the state; outputs valid
  kBadInput,     ///< NaN/Inf or out-of-range input: tick skipped, state unchanged, counted
  kReset,        ///< numerical fault in the state, or too many consecutive bad inputs: state restored, counted
};

/// Short name for logs and telemetry ("ok", "initialized", "bad_input", "reset"). Real-time safe.
const char* to_string(EstimatorStatus s);

}  // namespace strider::estimation
