#include "control/yaml/strict_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace strider::yaml {

namespace detail {
struct MapData {
  std::vector<std::pair<std::string, YAML::Node>> entries;  ///< file order, keys unique
};
struct NodeData {
  YAML::Node node;
};
}  // namespace detail

namespace {

std::string join_key(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

/// Where a value sits: its file and key path. Every message goes through fail().
struct Where {
  const std::string& file;
  std::string path;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(file + ": " + (path.empty() ? std::string("<root>") : path) + ": " + what);
  }
};

/// A quoted scalar ('...' or "...") is a string: yaml-cpp tags it "!", a plain scalar "?".
bool quoted(const YAML::Node& n) { return n.Tag() == "!"; }

/// What was found, for "..., got <this>".
std::string got(const YAML::Node& n) {
  if (n.IsNull()) return "nothing (null)";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  if (quoted(n)) return "the quoted string '" + n.Scalar() + "'";
  return "'" + n.Scalar() + "'";
}

std::string elements(std::size_t n) { return std::to_string(n) + (n == 1 ? " element" : " elements"); }

std::shared_ptr<const detail::MapData> map_data(const Where& w, const YAML::Node& n) {
  auto data = std::make_shared<detail::MapData>();
  if (n.IsNull()) return data;
  if (!n.IsMap()) w.fail("expected a mapping, got " + got(n));
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) w.fail("expected scalar keys, got " + got(kv.first));
    const std::string key = kv.first.Scalar();
    const bool seen = std::any_of(data->entries.begin(), data->entries.end(),
                                  [&](const auto& e) { return e.first == key; });
    if (seen) Where{w.file, join_key(w.path, key)}.fail("duplicate key");
    data->entries.emplace_back(key, kv.second);
  }
  return data;
}

double read_number(const Where& w, const YAML::Node& n, const Range& range, std::string_view expected) {
  const std::string expect = "expected " + std::string(expected);
  double v = 0.0;
  if (!n.IsScalar() || quoted(n) || !YAML::convert<double>::decode(n, v)) w.fail(expect + ", got " + got(n));
  if (!range.contains(v)) w.fail(expect + ", got " + n.Scalar());
  return v;
}

long long read_integer(const Where& w, const YAML::Node& n, long long lo, long long hi) {
  const std::string expect = "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
  long long v = 0;
  if (!n.IsScalar() || quoted(n) || !YAML::convert<long long>::decode(n, v)) w.fail(expect + ", got " + got(n));
  if (v < lo || v > hi) w.fail(expect + ", got " + n.Scalar());
  return v;
}

bool read_boolean(const Where& w, const YAML::Node& n) {
  bool v = false;
  if (!n.IsScalar() || quoted(n) || !YAML::convert<bool>::decode(n, v)) w.fail("expected true or false, got " + got(n));
  return v;
}

std::string read_string(const Where& w, const YAML::Node& n, bool allow_empty) {
  const char* expect = allow_empty ? "expected a string, got " : "expected a non-empty string, got ";
  if (!n.IsScalar() || (!allow_empty && n.Scalar().empty())) w.fail(expect + got(n));
  return n.Scalar();
}

std::string read_one_of(const Where& w, const YAML::Node& n, const std::vector<std::string>& names) {
  if (n.IsScalar() && std::find(names.begin(), names.end(), n.Scalar()) != names.end()) return n.Scalar();
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : " | ") + name;
  w.fail("expected " + list + ", got " + got(n));
}

void read_numbers(const Where& w, const YAML::Node& n, std::span<double> out, const Range& range,
                  std::string_view expected) {
  const std::string expect =
      "expected a list of " + std::to_string(out.size()) + " numbers (each " + std::string(expected) + ")";
  if (!n.IsSequence()) w.fail(expect + ", got " + got(n));
  if (n.size() != out.size()) w.fail(expect + ", got " + elements(n.size()));
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = read_number(Where{w.file, w.path + "[" + std::to_string(k) + "]"}, n[k], range, expected);
}

}  // namespace

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return std::string(buf, r.ptr);
}

bool Range::contains(double v) const {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

// ---- YamlFile -------------------------------------------------------------------------

YamlFile::YamlFile(std::string source, std::shared_ptr<const detail::NodeData> root)
    : source_(std::move(source)), root_(std::move(root)) {}

YamlFile YamlFile::load(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(path + ": cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  return parse(text.str(), path);
}

YamlFile YamlFile::parse(const std::string& text, const std::string& source) {
  auto root = std::make_shared<detail::NodeData>();
  try {
    root->node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::string at = e.mark.is_null() ? std::string()
                                            : "line " + std::to_string(e.mark.line + 1) + ", column " +
                                                  std::to_string(e.mark.column + 1) + ": ";
    throw std::runtime_error(source + ": cannot parse: " + at + e.msg);
  }
  return YamlFile(source, std::move(root));
}

MapReader YamlFile::root() const { return MapReader(source_, "", map_data(Where{source_, ""}, root_->node)); }

// ---- MapReader ------------------------------------------------------------------------

MapReader::MapReader(std::string file, std::string path, std::shared_ptr<const detail::MapData> data)
    : file_(std::move(file)), path_(std::move(path)), data_(std::move(data)) {}

std::string MapReader::key_path(std::string_view key) const { return key.empty() ? path_ : join_key(path_, key); }

void MapReader::fail(std::string_view key, const std::string& what) const { Where{file_, key_path(key)}.fail(what); }

bool MapReader::has(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  return std::any_of(data_->entries.begin(), data_->entries.end(), [&](const auto& e) { return e.first == key; });
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  for (const auto& e : data_->entries) out.push_back(e.first);
  return out;
}

std::size_t MapReader::entry(std::string_view key) {
  if (!has(key)) fail(key, "missing (required)");
  const auto& es = data_->entries;
  return static_cast<std::size_t>(
      std::find_if(es.begin(), es.end(), [&](const auto& e) { return e.first == key; }) - es.begin());
}

double MapReader::number(std::string_view key, const Range& range, std::string_view expected) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  return read_number(Where{file_, key_path(key)}, n, range, expected);
}

double MapReader::positive(std::string_view key, std::string_view unit) {
  return number(key, Range{0.0, Range{}.hi, true, false}, "a number > 0 (" + std::string(unit) + ")");
}

double MapReader::non_negative(std::string_view key, std::string_view unit) {
  return number(key, Range{0.0, Range{}.hi}, "a number >= 0 (" + std::string(unit) + ")");
}

long long MapReader::integer_in(std::string_view key, long long lo, long long hi) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  return read_integer(Where{file_, key_path(key)}, n, lo, hi);
}

bool MapReader::boolean(std::string_view key) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  return read_boolean(Where{file_, key_path(key)}, n);
}

std::string MapReader::string(std::string_view key, bool allow_empty) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  return read_string(Where{file_, key_path(key)}, n, allow_empty);
}

std::string MapReader::one_of(std::string_view key, const std::vector<std::string>& names) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  return read_one_of(Where{file_, key_path(key)}, n, names);
}

void MapReader::numbers(std::string_view key, std::span<double> out, const Range& range, std::string_view expected) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  read_numbers(Where{file_, key_path(key)}, n, out, range, expected);
}

Eigen::Vector3d MapReader::vec3(std::string_view key, double lo, double hi, std::string_view expected) {
  Eigen::Vector3d v;
  numbers(key, std::span<double>(v.data(), 3), Range{lo, hi}, expected);
  return v;
}

std::string MapReader::resolved_path(std::string_view key, bool allow_empty) {
  const std::string value = string(key, allow_empty);
  if (value.empty()) return value;
  std::filesystem::path p(value);
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

std::string MapReader::existing_file(std::string_view key, std::string_view what, bool allow_empty) {
  const std::string path = resolved_path(key, allow_empty);
  if (path.empty()) return path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const bool exists = std::filesystem::exists(path, ec);
    fail(key, "expected " + std::string(what) + ", got " + path + (exists ? " (not a regular file)" : " (no such file)"));
  }
  return path;
}

MapReader MapReader::map(std::string_view key) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  return MapReader(file_, key_path(key), map_data(Where{file_, key_path(key)}, n));
}

SequenceReader MapReader::sequence(std::string_view key) {
  const YAML::Node& n = data_->entries[entry(key)].second;
  if (!n.IsNull() && !n.IsSequence()) fail(key, "expected a list, got " + got(n));
  return SequenceReader(file_, key_path(key), std::make_shared<detail::NodeData>(detail::NodeData{n}));
}

MapReader MapReader::optional_map(std::string_view key) {
  if (has(key)) return map(key);
  return MapReader(file_, key_path(key), std::make_shared<detail::MapData>());
}

SequenceReader MapReader::optional_sequence(std::string_view key) {
  if (has(key)) return sequence(key);
  return SequenceReader(file_, key_path(key), std::make_shared<detail::NodeData>());
}

void MapReader::finish() const {
  for (const auto& e : data_->entries) {
    if (std::find(known_.begin(), known_.end(), e.first) != known_.end()) continue;
    std::string list;
    for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
    fail(e.first, known_.empty() ? std::string("unknown key (this mapping takes none)")
                                 : "unknown key (expected one of: " + list + ")");
  }
}

// ---- SequenceReader -------------------------------------------------------------------

SequenceReader::SequenceReader(std::string file, std::string path, std::shared_ptr<const detail::NodeData> data)
    : file_(std::move(file)), path_(std::move(path)), data_(std::move(data)) {}

std::size_t SequenceReader::size() const { return data_->node.size(); }

std::string SequenceReader::element_path(std::size_t i) const { return path_ + "[" + std::to_string(i) + "]"; }

void SequenceReader::fail(const std::string& what) const { Where{file_, path_}.fail(what); }

void SequenceReader::fail(std::size_t i, const std::string& what) const { Where{file_, element_path(i)}.fail(what); }

std::size_t SequenceReader::checked(std::size_t i) const {
  if (i >= size()) throw std::out_of_range(element_path(i) + ": past the end of a list of " + elements(size()));
  return i;
}

MapReader SequenceReader::map(std::size_t i) const {
  const Where w{file_, element_path(i)};
  return MapReader(file_, w.path, map_data(w, data_->node[checked(i)]));
}

std::string SequenceReader::string(std::size_t i) const {
  return read_string(Where{file_, element_path(i)}, data_->node[checked(i)], false);
}

double SequenceReader::number(std::size_t i, double lo, double hi, std::string_view expected) const {
  return read_number(Where{file_, element_path(i)}, data_->node[checked(i)], Range{lo, hi}, expected);
}

}  // namespace strider::yaml
