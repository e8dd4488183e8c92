#include "tools/scenario/json_writer.h"

#include <cmath>
#include <cstdio>

namespace strider::scenario {

void JsonWriter::separator() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ << ',';
    first_.back() = false;
    out_ << '\n' << std::string(2 * first_.size(), ' ');
  }
}

JsonWriter& JsonWriter::raw_members(const std::string& members) {
  separator();
  out_ << members;
  return *this;
}

JsonWriter& JsonWriter::begin_object() { separator(); out_ << '{'; first_.push_back(true); return *this; }
JsonWriter& JsonWriter::begin_array() { separator(); out_ << '['; first_.push_back(true); return *this; }
JsonWriter& JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ << '\n' << std::string(2 * first_.size(), ' ');
  out_ << '}';
  if (first_.empty()) out_ << '\n';
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ << '\n' << std::string(2 * first_.size(), ' ');
  out_ << ']';
  return *this;
}
JsonWriter& JsonWriter::key(const std::string& k) {
  separator();
  write_string(k);
  out_ << ": ";
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::value(double v) {
  separator();
  if (!std::isfinite(v)) {
    out_ << "null";
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    out_ << buf;
  }
  return *this;
}
JsonWriter& JsonWriter::value(bool v) { separator(); out_ << (v ? "true" : "false"); return *this; }
JsonWriter& JsonWriter::null() { separator(); out_ << "null"; return *this; }
JsonWriter& JsonWriter::value(const std::optional<double>& v) { return v ? value(*v) : null(); }
JsonWriter& JsonWriter::value(const std::string& v) {
  separator();
  write_string(v);
  return *this;
}

void JsonWriter::write_string(const std::string& v) {
  out_ << '"';
  for (const char c : v) {
    switch (c) {
      case '"': out_ << "\\\""; break;
      case '\\': out_ << "\\\\"; break;
      case '\n': out_ << "\\n"; break;
      case '\t': out_ << "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out_ << buf;
        } else {
          out_ << c;
        }
    }
  }
  out_ << '"';
}

}  // namespace strider::scenario
