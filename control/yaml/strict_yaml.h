#pragma once
// The strict YAML reader behind every configuration loader (robot, controller, CAN map,
// scenarios, striderd). A YamlFile is the parsed document; a MapReader walks one mapping,
// knows its key path, reads typed values and at finish() rejects every key nobody asked for.
// Every error is a std::runtime_error "FILE: key.path: expected ..., got ...", e.g.
//   config/striderd.yaml: threads.servo.priority: expected an integer in 1..99, got 120
//   FILE: key.path: missing (required)
//   FILE: key.path: unknown key (expected one of: a, b, c)
// Sequence elements are named "key[3].sub". NaN and +-inf are never a valid number; a quoted
// scalar ("300") is a string, never a number or a boolean; a null mapping or list is empty.
// Set-up code only: allocates and throws, never call it from a real-time thread.
#include <Eigen/Core>

#include <array>
#include <concepts>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace strider::yaml {

namespace detail {
struct MapData;   // a mapping's entries (yaml-cpp nodes), defined in strict_yaml.cc
struct NodeData;  // one yaml-cpp node (a document root or a list)
}  // namespace detail

/// Allowed interval of a number (closed unless an end is marked open). NaN and +-inf are
/// outside every Range, so an infinite bound only means "unbounded on this side".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const;
};

class MapReader;
class SequenceReader;

/// v as the shortest text that reads back exactly, %g style ("0.0006", "2", "1e-05"), for messages.
std::string number_text(double v);

/// A parsed YAML document and the name its messages use.
class YamlFile {
 public:
  /// Reads and parses `path`. Throws "path: cannot read: <reason>" or
  /// "path: cannot parse: line L, column C: <yaml-cpp message>".
  static YamlFile load(const std::string& path);
  /// Parses `text`; `source` names it in messages and its directory anchors relative paths.
  static YamlFile parse(const std::string& text, const std::string& source);

  const std::string& source() const { return source_; }
  /// The top-level mapping ("<root>" in messages); an empty document is an empty mapping.
  MapReader root() const;

 private:
  YamlFile(std::string source, std::shared_ptr<const detail::NodeData> root);
  std::string source_;
  std::shared_ptr<const detail::NodeData> root_;
};

/// One mapping of a YamlFile. Getters take a key of this mapping; each key they (or has())
/// ask for becomes known to finish(). "expected" texts are what follows "expected" in the
/// message, e.g. "a spool bandwidth in [1, 2000] Hz".
class MapReader {
 public:
  const std::string& file() const { return file_; }
  /// Key path of this mapping: "" at the root, "threads.servo", "command[2]".
  const std::string& path() const { return path_; }
  /// Key path of one of its keys: "threads.servo.priority".
  std::string key_path(std::string_view key) const;
  /// Throws "FILE: key_path(key): what"; key "" names this mapping itself.
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

  /// Whether the mapping has `key` (which becomes known to finish()).
  bool has(std::string_view key);
  /// Its keys in file order (for mappings of named entries such as CAN buses).
  std::vector<std::string> keys() const;

  // ---- required values: "missing (required)" when the key is absent --------------------
  double number(std::string_view key, const Range& range, std::string_view expected);
  /// A number in the closed interval [lo, hi].
  double number(std::string_view key, double lo, double hi, std::string_view expected) {
    return number(key, Range{lo, hi}, expected);
  }
  /// > 0: "expected a number > 0 (<unit>)".
  double positive(std::string_view key, std::string_view unit);
  /// >= 0: "expected a number >= 0 (<unit>)".
  double non_negative(std::string_view key, std::string_view unit);
  /// An integer in lo..hi (decimal or 0x hex): "expected an integer in lo..hi".
  template <std::integral T>
  T integer(std::string_view key, T lo, T hi) {
    return static_cast<T>(integer_in(key, static_cast<long long>(lo), static_cast<long long>(hi)));
  }
  /// true / false (YAML 1.1 spellings: yes / no, on / off too).
  bool boolean(std::string_view key);
  /// A non-empty string (allow_empty: "" too).
  std::string string(std::string_view key, bool allow_empty = false);
  /// One of `names`: "expected a | b, got 'c'".
  std::string one_of(std::string_view key, const std::vector<std::string>& names);
  /// A list of exactly out.size() numbers, each in `range`: "expected a list of N numbers (each <expected>)".
  void numbers(std::string_view key, std::span<double> out, const Range& range, std::string_view expected);
  template <std::size_t N>
  std::array<double, N> array(std::string_view key, double lo, double hi, std::string_view expected) {
    std::array<double, N> out{};
    numbers(key, out, Range{lo, hi}, expected);
    return out;
  }
  /// [x, y, z], each component in [lo, hi].
  Eigen::Vector3d vec3(std::string_view key, double lo, double hi, std::string_view expected);
  /// A path relative to this file's directory (absolute paths kept), made absolute and
  /// normalised; not checked. allow_empty: "" stays "" (e.g. "none").
  std::string resolved_path(std::string_view key, bool allow_empty = false);
  /// resolved_path() naming an existing regular file: "expected <what>, got <path> (no such file)".
  std::string existing_file(std::string_view key, std::string_view what, bool allow_empty = false);
  /// A nested mapping (null reads as empty).
  MapReader map(std::string_view key);
  /// A nested list (null reads as empty).
  SequenceReader sequence(std::string_view key);

  // ---- optional values: an absent key gives the fallback, a present one is checked -------
  double optional_number(std::string_view key, const Range& range, std::string_view expected, double fallback) {
    return has(key) ? number(key, range, expected) : fallback;
  }
  double optional_number(std::string_view key, double lo, double hi, std::string_view expected, double fallback) {
    return optional_number(key, Range{lo, hi}, expected, fallback);
  }
  template <std::integral T>
  T optional_integer(std::string_view key, T lo, T hi, T fallback) {
    return has(key) ? integer(key, lo, hi) : fallback;
  }
  bool optional_boolean(std::string_view key, bool fallback) { return has(key) ? boolean(key) : fallback; }
  std::string optional_string(std::string_view key, const std::string& fallback) {
    return has(key) ? string(key) : fallback;
  }
  std::string optional_one_of(std::string_view key, const std::vector<std::string>& names,
                              const std::string& fallback) {
    return has(key) ? one_of(key, names) : fallback;
  }
  /// Overwrites `out` only when the key is present.
  void optional_numbers(std::string_view key, std::span<double> out, const Range& range, std::string_view expected) {
    if (has(key)) numbers(key, out, range, expected);
  }
  /// An absent mapping reads as empty: its optional getters give their fallbacks.
  MapReader optional_map(std::string_view key);
  SequenceReader optional_sequence(std::string_view key);

  /// Throws on the first key of this mapping no getter or has() asked for:
  /// "FILE: path.key: unknown key (expected one of: a, b, c)" (the known keys, in asking order).
  void finish() const;

 private:
  friend class YamlFile;
  friend class SequenceReader;
  MapReader(std::string file, std::string path, std::shared_ptr<const detail::MapData> data);
  long long integer_in(std::string_view key, long long lo, long long hi);
  /// Index of `key`'s entry (the key becomes known); throws "missing (required)" when absent.
  std::size_t entry(std::string_view key);

  std::string file_;
  std::string path_;
  std::shared_ptr<const detail::MapData> data_;
  std::vector<std::string> known_;
};

/// One list of a YamlFile; element i is named "path[i]".
class SequenceReader {
 public:
  std::size_t size() const;
  const std::string& path() const { return path_; }
  std::string element_path(std::size_t i) const;
  /// Throws "FILE: path: what" (the list itself).
  [[noreturn]] void fail(const std::string& what) const;
  /// Throws "FILE: path[i]: what".
  [[noreturn]] void fail(std::size_t i, const std::string& what) const;

  MapReader map(std::size_t i) const;
  std::string string(std::size_t i) const;
  double number(std::size_t i, double lo, double hi, std::string_view expected) const;

 private:
  friend class MapReader;
  SequenceReader(std::string file, std::string path, std::shared_ptr<const detail::NodeData> data);
  /// i, or std::out_of_range (a caller bug, not a file error) when i >= size().
  std::size_t checked(std::size_t i) const;

  std::string file_;
  std::string path_;
  std::shared_ptr<const detail::NodeData> data_;
};

}  // namespace strider::yaml
