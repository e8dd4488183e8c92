#pragma once
// ControllerSettings from YAML (config/controller/*.yaml, docs/controller-config.md).
// The file is a set of overrides on the compiled defaults: an absent key keeps the
// value of ControllerSettings{}, so a sparse file is valid. Unknown keys, wrong
// types, wrong list lengths and out-of-range values throw std::runtime_error
// "<file>: <key path>: expected <what>[, got <value>]", e.g. "a.yaml: mpc.q_diag[5]:
// expected a finite number >= 0, got -1". After reading, the settings' own
// validate() functions run; their errors are rethrown prefixed with the file.
// Set-up only: allocates and throws, never call from a real-time thread.
#include <cstddef>
#include <string>
#include <vector>

#include "control/controller/controller_settings.h"

namespace strider::controller {

/// Reads the YAML file at path (overrides on ControllerSettings{}). Throws std::runtime_error naming file and key.
ControllerSettings load_controller_settings(const std::string& path);

/// Same for YAML text; source names the text in error messages (usually the file name).
ControllerSettings parse_controller_settings(const std::string& yaml_text, const std::string& source);

/// Every tunable as YAML, one commented key per line, in the order of the binding table;
/// parse_controller_settings(dump_controller_settings(s), ...) == s bit for bit (shortest round-trip decimals).
std::string dump_controller_settings(const ControllerSettings& s);

/// Key paths ("mpc.q_diag", "estimator.base.max_dt_s", ...) of every bound field, in table order.
std::vector<std::string> controller_setting_keys();

/// Key path, address and size (bytes) of one bound field of a given ControllerSettings object.
struct BoundField {
  std::string key;
  const void* address;
  std::size_t bytes;
};
/// Every bound field of s in table order (table-coverage tests: each byte of s that is not padding is bound).
std::vector<BoundField> controller_setting_fields(const ControllerSettings& s);

/// Key paths whose values differ between a and b (exact comparison, element-wise for vectors), with
/// both values: "thoc.kp_height: 300 vs 250". Empty when a and b agree on every bound field.
std::vector<std::string> differing_controller_settings(const ControllerSettings& a, const ControllerSettings& b);

}  // namespace strider::controller
