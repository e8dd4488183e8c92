// The strict YAML reader: typed getters accept what they document and reject everything
// else with "FILE: key.path: expected ..., got ..."; finish() rejects unknown keys.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "control/yaml/strict_yaml.h"

namespace strider::yaml {
namespace {

/// The message read() throws on `text` (parsed as "f.yaml"), "" if it does not throw.
std::string error_of(const std::string& text, const std::function<void(MapReader&)>& read) {
  try {
    MapReader r = YamlFile::parse(text, "f.yaml").root();
    read(r);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(StrictYaml, MessageNamesFileKeyPathAndExpectation) {
  // The example of the error format, exactly.
  const std::string text = "threads:\n  servo:\n    priority: 120\n";
  try {
    MapReader root = YamlFile::parse(text, "config/striderd.yaml").root();
    root.map("threads").map("servo").integer("priority", 1, 99);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "config/striderd.yaml: threads.servo.priority: expected an integer in 1..99, got 120");
  }
  EXPECT_EQ(error_of("a: {}\n", [](MapReader& r) { r.map("a").number("b", 0, 1, "a fraction in [0, 1]"); }),
            "f.yaml: a.b: missing (required)");
  EXPECT_EQ(error_of("x: 1\ny: 2\nz: 3\n", [](MapReader& r) {
              r.number("x", 0, 9, "n");
              r.has("y");
              r.finish();
            }),
            "f.yaml: z: unknown key (expected one of: x, y)");
}

TEST(StrictYaml, NumbersAreFiniteInRangeAndNotQuoted) {
  const auto num = [](const std::string& value) {
    return error_of("v: " + value + "\n", [](MapReader& r) { r.number("v", Range{}, "a finite number"); });
  };
  EXPECT_EQ(num("1.5e3"), "");
  EXPECT_EQ(num(".nan"), "f.yaml: v: expected a finite number, got .nan");
  EXPECT_EQ(num(".inf"), "f.yaml: v: expected a finite number, got .inf");
  EXPECT_EQ(num("-.inf"), "f.yaml: v: expected a finite number, got -.inf");
  EXPECT_EQ(num("\"5\""), "f.yaml: v: expected a finite number, got the quoted string '5'");
  EXPECT_EQ(num("fast"), "f.yaml: v: expected a finite number, got 'fast'");
  EXPECT_EQ(num("[1]"), "f.yaml: v: expected a finite number, got a list");
  EXPECT_EQ(num("{a: 1}"), "f.yaml: v: expected a finite number, got a mapping");
  EXPECT_EQ(num(""), "f.yaml: v: expected a finite number, got nothing (null)");

  MapReader r = YamlFile::parse("a: 0.25\nb: 0\nc: -2\n", "f.yaml").root();
  EXPECT_DOUBLE_EQ(r.number("a", 0.0, 0.25, "x"), 0.25);  // closed ends
  EXPECT_EQ(error_of("b: 0\n", [](MapReader& m) { m.positive("b", "s"); }), "f.yaml: b: expected a number > 0 (s), got 0");
  EXPECT_EQ(error_of("c: -2\n", [](MapReader& m) { m.non_negative("c", "N"); }),
            "f.yaml: c: expected a number >= 0 (N), got -2");
  EXPECT_EQ(error_of("d: 1\n", [](MapReader& m) { m.number("d", Range{0.0, 1.0, false, true}, "in [0, 1)"); }),
            "f.yaml: d: expected in [0, 1), got 1");
}

TEST(StrictYaml, IntegersBooleansStringsChoices) {
  MapReader r = YamlFile::parse("id: 0x11\nn: -3\non: yes\noff: false\ns: can0\nk: lockstep\n", "f.yaml").root();
  EXPECT_EQ(r.integer("id", 1, 127), 17);
  EXPECT_EQ(r.integer("n", -5, 5), -3);
  EXPECT_TRUE(r.boolean("on"));
  EXPECT_FALSE(r.boolean("off"));
  EXPECT_EQ(r.string("s"), "can0");
  EXPECT_EQ(r.one_of("k", {"realtime", "lockstep"}), "lockstep");

  EXPECT_EQ(error_of("n: 2.5\n", [](MapReader& m) { m.integer("n", 1, 1000); }),
            "f.yaml: n: expected an integer in 1..1000, got '2.5'");
  EXPECT_EQ(error_of("n: \"7\"\n", [](MapReader& m) { m.integer("n", 1, 10); }),
            "f.yaml: n: expected an integer in 1..10, got the quoted string '7'");
  EXPECT_EQ(error_of("b: 3\n", [](MapReader& m) { m.boolean("b"); }), "f.yaml: b: expected true or false, got '3'");
  EXPECT_EQ(error_of("b: \"true\"\n", [](MapReader& m) { m.boolean("b"); }),
            "f.yaml: b: expected true or false, got the quoted string 'true'");
  EXPECT_EQ(error_of("s: \"\"\n", [](MapReader& m) { m.string("s"); }),
            "f.yaml: s: expected a non-empty string, got the quoted string ''");
  EXPECT_EQ(error_of("s: \"\"\n", [](MapReader& m) { EXPECT_EQ(m.string("s", true), ""); }), "");
  EXPECT_EQ(error_of("s: [a]\n", [](MapReader& m) { m.string("s"); }), "f.yaml: s: expected a non-empty string, got a list");
  EXPECT_EQ(error_of("k: sometimes\n", [](MapReader& m) { m.one_of("k", {"realtime", "lockstep"}); }),
            "f.yaml: k: expected realtime | lockstep, got 'sometimes'");
}

TEST(StrictYaml, FixedSizeListsNameTheElement) {
  MapReader r = YamlFile::parse("f: [1, 2, 3]\ng: [0.5, 0.25]\n", "f.yaml").root();
  EXPECT_EQ(r.vec3("f", -10, 10, "a force in N"), Eigen::Vector3d(1, 2, 3));
  const std::array<double, 2> g = r.array<2>("g", 0, 1, "a fraction");
  EXPECT_EQ(g[1], 0.25);
  EXPECT_EQ(error_of("f: [1, 2]\n", [](MapReader& m) { m.vec3("f", -1e3, 1e3, "a force in N"); }),
            "f.yaml: f: expected a list of 3 numbers (each a force in N), got 2 elements");
  EXPECT_EQ(error_of("f: {x: 1}\n", [](MapReader& m) { m.vec3("f", -1e3, 1e3, "a force in N"); }),
            "f.yaml: f: expected a list of 3 numbers (each a force in N), got a mapping");
  EXPECT_EQ(error_of("a:\n  f: [1, x, 3]\n", [](MapReader& m) { m.map("a").vec3("f", -1e3, 1e3, "a force in N"); }),
            "f.yaml: a.f[1]: expected a force in N, got 'x'");
}

TEST(StrictYaml, NestedMapsAndSequencesCarryTheirPaths) {
  const std::string text = "items:\n  - {t: 0}\n  - {u: 1}\nnames: [a, b]\ngroup:\n  sub:\n    x: 5\n";
  EXPECT_EQ(error_of(text, [](MapReader& r) {
              SequenceReader items = r.sequence("items");
              ASSERT_EQ(items.size(), 2u);
              items.map(0).number("t", 0, 1, "t");
              items.map(1).number("t", 0, 1, "t");
              EXPECT_THROW(items.map(2), std::out_of_range);  // a caller bug, not a file error
            }),
            "f.yaml: items[1].t: missing (required)");
  EXPECT_EQ(error_of(text, [](MapReader& r) { r.map("group").map("sub").number("x", 0, 1, "a fraction"); }),
            "f.yaml: group.sub.x: expected a fraction, got 5");
  EXPECT_EQ(error_of(text, [](MapReader& r) {
              SequenceReader names = r.sequence("names");
              EXPECT_EQ(names.string(1), "b");
              names.fail(1, "names no node");
            }),
            "f.yaml: names[1]: names no node");
  EXPECT_EQ(error_of("items: [3]\n", [](MapReader& r) { r.sequence("items").map(0); }),
            "f.yaml: items[0]: expected a mapping, got '3'");
  EXPECT_EQ(error_of("items: {a: 1}\n", [](MapReader& r) { r.sequence("items"); }),
            "f.yaml: items: expected a list, got a mapping");
  EXPECT_EQ(error_of("group: 3\n", [](MapReader& r) { r.map("group"); }), "f.yaml: group: expected a mapping, got '3'");
  EXPECT_EQ(error_of("- 1\n", [](MapReader&) {}), "f.yaml: <root>: expected a mapping, got a list");
  EXPECT_EQ(error_of("group:\n  sub:\n    y: 1\n", [](MapReader& r) {
              MapReader sub = r.map("group").map("sub");
              sub.optional_number("x", 0, 1, "x", 0.5);
              sub.finish();
            }),
            "f.yaml: group.sub.y: unknown key (expected one of: x)");
}

TEST(StrictYaml, OptionalGettersFallBackOnlyWhenAbsent) {
  MapReader r = YamlFile::parse("a: 2\nempty:\nv: [1, 2]\n", "f.yaml").root();
  EXPECT_EQ(r.optional_number("a", 0, 5, "a", 1.0), 2.0);
  EXPECT_EQ(r.optional_number("b", 0, 5, "b", 1.0), 1.0);
  EXPECT_EQ(r.optional_integer("n", 0, 5, 4), 4);
  EXPECT_TRUE(r.optional_boolean("flag", true));
  EXPECT_EQ(r.optional_string("s", "x"), "x");
  EXPECT_EQ(r.optional_one_of("k", {"p", "q"}, "q"), "q");
  double v[2] = {7, 8}, w[2] = {7, 8};
  r.optional_numbers("v", v, Range{}, "a number");
  r.optional_numbers("w", w, Range{}, "a number");
  EXPECT_EQ(v[1], 2.0);
  EXPECT_EQ(w[1], 8.0);
  MapReader absent = r.optional_map("nothing");  // absent: empty, so only fallbacks
  EXPECT_EQ(absent.optional_number("x", 0, 1, "x", 0.5), 0.5);
  EXPECT_EQ(absent.path(), "nothing");
  EXPECT_EQ(r.map("empty").keys().size(), 0u);  // a null mapping is empty
  EXPECT_EQ(r.optional_sequence("none").size(), 0u);
  r.finish();  // every key was asked for
  // Present but bad is an error even for an optional key.
  EXPECT_EQ(error_of("a: 9\n", [](MapReader& m) { m.optional_number("a", 0, 5, "a number in [0, 5]", 1.0); }),
            "f.yaml: a: expected a number in [0, 5], got 9");
}

TEST(StrictYaml, DuplicateAndNonScalarKeysAreErrors) {
  EXPECT_EQ(error_of("a:\n  x: 1\n  x: 2\n", [](MapReader& r) { r.map("a"); }), "f.yaml: a.x: duplicate key");
  EXPECT_EQ(error_of("? [1, 2]\n: 3\n", [](MapReader&) {}), "f.yaml: <root>: expected scalar keys, got a list");
}

TEST(StrictYaml, NumberTextIsShortAndExact) {
  EXPECT_EQ(number_text(0.0006), "0.0006");
  EXPECT_EQ(number_text(2.0), "2");
  EXPECT_EQ(number_text(1e-5), "1e-05");
  EXPECT_EQ(number_text(0.1 + 0.2), "0.30000000000000004");  // round-trips, so not "0.3"
}

TEST(StrictYaml, KeysInFileOrder) {
  MapReader r = YamlFile::parse("zeta: 1\nalpha: 2\nmid: 3\n", "f.yaml").root();
  EXPECT_EQ(r.keys(), (std::vector<std::string>{"zeta", "alpha", "mid"}));
}

TEST(StrictYaml, PathsResolveAgainstTheFilesDirectory) {
  MapReader r = YamlFile::parse("a: robot/x.yaml\nb: ../can/m.yaml\nc: /etc/abs\nd: \"\"\n", "/cfg/dir/f.yaml").root();
  EXPECT_EQ(r.resolved_path("a"), "/cfg/dir/robot/x.yaml");
  EXPECT_EQ(r.resolved_path("b"), "/cfg/can/m.yaml");
  EXPECT_EQ(r.resolved_path("c"), "/etc/abs");
  EXPECT_EQ(r.resolved_path("d", true), "");
  EXPECT_EQ(error_of("d: \"\"\n", [](MapReader& m) { m.resolved_path("d"); }),
            "f.yaml: d: expected a non-empty string, got the quoted string ''");
}

TEST(StrictYaml, FilesMustExist) {
  const auto dir = std::filesystem::temp_directory_path() / ("strider_strict_yaml_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "there.yaml") << "x: 1\n";
  const std::string file = (dir / "f.yaml").string();
  std::ofstream(file) << "ok: there.yaml\nmissing: nope.yaml\ndir: .\nnone: \"\"\n";
  MapReader r = YamlFile::load(file).root();
  EXPECT_EQ(r.existing_file("ok", "a YAML file"), (dir / "there.yaml").string());
  EXPECT_EQ(r.existing_file("none", "a YAML file", true), "");
  try {
    r.existing_file("missing", "an existing robot file");
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": missing: expected an existing robot file, got " + (dir / "nope.yaml").string() + " (no such file)");
  }
  EXPECT_THROW(r.existing_file("dir", "a file"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(StrictYaml, UnreadableAndMalformedFiles) {
  try {
    YamlFile::load("/nonexistent/f.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/f.yaml: cannot read: No such file or directory");
  }
  try {
    YamlFile::parse("a: 1\nb: [1, 2\n", "f.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("f.yaml: cannot parse: line ", 0), 0u) << msg;
    EXPECT_NE(msg.find("column"), std::string::npos) << msg;
  }
  // An empty document is an empty mapping: only required keys fail.
  EXPECT_EQ(error_of("", [](MapReader& r) { r.string("name"); }), "f.yaml: name: missing (required)");
}

}  // namespace
}  // namespace strider::yaml
