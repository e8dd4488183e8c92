#include "control/estimation/estimator_status.h"

namespace strider::estimation {

const char* to_string(EstimatorStatus s) {
  switch (s) {
    case EstimatorStatus::kOk: return "ok";
    case EstimatorStatus::kInitialized: return "initialized";
    case EstimatorStatus::kBadInput: return "bad_input";
    case EstimatorStatus::kReset: return "reset";
  }
  return "unknown";
}

}  // namespace strider::estimation
