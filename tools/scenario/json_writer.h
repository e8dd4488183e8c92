#pragma once
// Minimal streaming JSON writer for reports (no dependency, numbers printed
// with enough digits to round-trip; NaN/Inf written as null).
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace strider::scenario {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& k);
  JsonWriter& value(double v);
  JsonWriter& value(bool v);
  JsonWriter& value(const std::string& v);
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  JsonWriter& value(const std::optional<double>& v);
  JsonWriter& null();
  /// Inside an object: append already-formatted members (`"a": 1, "b": {...}`) verbatim.
  JsonWriter& raw_members(const std::string& members);

 private:
  void separator();
  void write_string(const std::string& v);
  std::ostream& out_;
  std::vector<bool> first_;   // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace strider::scenario
