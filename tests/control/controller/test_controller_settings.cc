// load_controller_settings: default.yaml == compiled defaults, sparse overrides, error
// messages (file + key + expectation), dump -> parse round trip, table coverage.
#include "control/controller/load_controller_settings.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

namespace strider::controller {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += "  " + l + "\n";
  return s;
}

// --- default.yaml ------------------------------------------------------------------------

TEST(ControllerSettingsYaml, DefaultYamlEqualsCompiledDefaults) {
  const std::string path = test::source_path("config/controller/default.yaml");
  const ControllerSettings loaded = load_controller_settings(path);
  const auto diffs = differing_controller_settings(loaded, ControllerSettings{});
  EXPECT_TRUE(diffs.empty()) << path << " differs from ControllerSettings{} (file vs compiled):\n"
                             << joined(diffs)
                             << "regenerate it: strider-controller-config --dump-defaults > config/controller/default.yaml";
}

// Every tunable is written out explicitly (the file documents the defaults), read here with
// yaml-cpp directly, independently of the loader.
TEST(ControllerSettingsYaml, DefaultYamlListsEveryKey) {
  const YAML::Node root = YAML::LoadFile(test::source_path("config/controller/default.yaml"));
  std::vector<std::string> missing;
  for (const std::string& key : controller_setting_keys()) {
    YAML::Node n = YAML::Clone(root);
    for (std::size_t pos = 0; pos <= key.size() && n;) {
      const std::size_t dot = std::min(key.find('.', pos), key.size());
      n = n[key.substr(pos, dot - pos)];
      pos = dot + 1;
    }
    if (!n) missing.push_back(key);
  }
  EXPECT_TRUE(missing.empty()) << "keys absent from default.yaml:\n" << joined(missing);
}

TEST(ControllerSettingsYaml, EmptyAndCommentOnlyTextGiveDefaults) {
  for (const char* text : {"", "# nothing here\n", "mpc:\nthoc:\n"}) {
    const auto diffs = differing_controller_settings(parse_controller_settings(text, "empty.yaml"), {});
    EXPECT_TRUE(diffs.empty()) << "text '" << text << "':\n" << joined(diffs);
  }
}

// --- table coverage ----------------------------------------------------------------------
// Number of members of an aggregate: the largest N for which T{AnyField x N} compiles. A
// field added to a settings struct without a table entry makes the counts disagree.
struct AnyField {
  template <class T>
  operator T() const;  // unevaluated only
};
template <class T, class... A>
constexpr std::size_t field_count() {
  if constexpr (requires { T{A{}..., AnyField{}}; }) {
    return field_count<T, A..., AnyField>();
  } else {
    return sizeof...(A);
  }
}

std::size_t keys_directly_under(const std::string& group) {
  std::size_t n = 0;
  for (const std::string& k : controller_setting_keys())
    if (k.size() > group.size() && k.compare(0, group.size() + 1, group + ".") == 0 &&
        k.find('.', group.size() + 1) == std::string::npos)
      ++n;
  return n;
}

TEST(ControllerSettingsYaml, TableBindsEveryFieldOfEverySettingsStruct) {
  // Sanity of the counter itself on a struct of known shape.
  struct Probe {
    double a;
    int b;
    bool c;
    Eigen::Vector3d d;
  };
  static_assert(field_count<Probe>() == 4);
  EXPECT_EQ(keys_directly_under("mpc"), field_count<mpc::MpcSettings>());
  EXPECT_EQ(keys_directly_under("gait"), field_count<gait::GaitSettings>());
  EXPECT_EQ(keys_directly_under("foot_placement"), field_count<gait::FootPlacementSettings>());
  EXPECT_EQ(keys_directly_under("swing"), field_count<gait::SwingSettings>());
  EXPECT_EQ(keys_directly_under("thoc"), field_count<thoc::ThocSettings>());
  EXPECT_EQ(keys_directly_under("lmpc"), field_count<LmpcSettings>());
  EXPECT_EQ(keys_directly_under("ankle"), field_count<AnkleMotorSettings>());
  EXPECT_EQ(field_count<estimation::StateEstimatorSettings>(), 2u);  // orientation, base
  EXPECT_EQ(keys_directly_under("estimator.orientation"), field_count<estimation::OrientationFilterSettings>());
  EXPECT_EQ(keys_directly_under("estimator.base"), field_count<estimation::BaseKalmanFilterSettings>());
  EXPECT_EQ(keys_directly_under("contact_force"), field_count<estimation::ContactForceSettings>());
}

// Byte coverage of the whole object (catches top-level fields, which the counter cannot see
// because ControllerSettings has a constructor). Constructed twice in storage pre-filled with
// 0x00 and 0xFF: bytes the constructor writes (the fields) agree, untouched padding keeps the
// fill and differs. Every written byte must belong to exactly one bound field.
TEST(ControllerSettingsYaml, TableBindsEveryByteOfControllerSettings) {
  constexpr std::size_t n = sizeof(ControllerSettings);
  alignas(ControllerSettings) unsigned char zeros[n], ones[n];
  std::memset(zeros, 0x00, n);
  std::memset(ones, 0xFF, n);
  auto* s0 = new (zeros) ControllerSettings;
  auto* s1 = new (ones) ControllerSettings;
  std::vector<std::string> owner(n);
  for (const BoundField& f : controller_setting_fields(*s0)) {
    const auto offset = static_cast<std::size_t>(static_cast<const unsigned char*>(f.address) - zeros);
    ASSERT_LE(offset + f.bytes, n) << f.key << " points outside the object";
    for (std::size_t i = offset; i < offset + f.bytes; ++i) {
      EXPECT_TRUE(owner[i].empty()) << f.key << " overlaps " << owner[i];
      owner[i] = f.key;
    }
  }
  // Report runs of written, unbound bytes: "bytes [48, 56) after max_yaw_lead_rad".
  std::string unbound, previous = "<start>";
  for (std::size_t i = 0; i < n;) {
    if (!owner[i].empty() || zeros[i] != ones[i]) {
      if (!owner[i].empty()) previous = owner[i];
      ++i;
      continue;
    }
    const std::size_t begin = i;
    while (i < n && owner[i].empty() && zeros[i] == ones[i]) ++i;
    unbound += "  bytes [" + std::to_string(begin) + ", " + std::to_string(i) + ") after " + previous + "\n";
  }
  EXPECT_TRUE(unbound.empty()) << "ControllerSettings fields without a YAML binding in load_controller_settings.cc:\n"
                               << unbound;
  s0->~ControllerSettings();
  s1->~ControllerSettings();
}

// --- sparse overrides --------------------------------------------------------------------

TEST(ControllerSettingsYaml, SparseOverrideChangesOnlyThoseFields) {
  // Override values are derived from the defaults so they differ whatever the defaults are.
  const ControllerSettings d;
  auto num = [](double v) {
    std::ostringstream o;
    o.precision(17);
    o << v;
    return o.str();
  };
  mpc::StateVector q = d.mpc.q_diag;
  q(5) = q(5) * 2.0 + 1.0;
  std::string q_list;
  for (int k = 0; k < mpc::kStateDim; ++k) q_list += (k ? ", " : "") + num(q(k));
  const Eigen::Vector4d kp_swing = d.thoc.kp_swing + Eigen::Vector4d(1, 2, 3, 4);
  const bool lmpc = d.lower_layer == LowerLayer::kThoc;
  const std::string text = std::string("lower_layer: ") + (lmpc ? "lmpc" : "mpc_thoc") +
                           "\nthoc:\n  kp_height: " + num(d.thoc.kp_height + 7.0) + "\n  kp_swing: [" +
                           num(kp_swing(0)) + ", " + num(kp_swing(1)) + ", " + num(kp_swing(2)) + ", " +
                           num(kp_swing(3)) + "]\nmpc:\n  q_diag: [" + q_list +
                           "]\nestimator:\n  base:\n    estimate_accel_bias: " +
                           (d.estimator.base.estimate_accel_bias ? "false" : "true") +
                           "\n    max_consecutive_bad_inputs: " +
                           std::to_string(d.estimator.base.max_consecutive_bad_inputs + 3) + "\n";
  const ControllerSettings s = parse_controller_settings(text, "sparse.yaml");
  // The fields named in the file, read from the struct directly (not through the table).
  EXPECT_EQ(s.lower_layer, lmpc ? LowerLayer::kJacobianTranspose : LowerLayer::kThoc);
  EXPECT_EQ(s.thoc.kp_height, d.thoc.kp_height + 7.0);
  EXPECT_EQ(s.thoc.kp_swing, kp_swing);
  EXPECT_EQ(s.mpc.q_diag, q);
  EXPECT_EQ(s.estimator.base.estimate_accel_bias, !d.estimator.base.estimate_accel_bias);
  EXPECT_EQ(s.estimator.base.max_consecutive_bad_inputs, d.estimator.base.max_consecutive_bad_inputs + 3);
  // Neighbours keep their defaults.
  EXPECT_EQ(s.thoc.kd_height, d.thoc.kd_height);
  EXPECT_EQ(s.mpc.r_diag, d.mpc.r_diag);
  EXPECT_EQ(s.estimator.base.max_dt_s, d.estimator.base.max_dt_s);
  // And nothing else moved: exactly these keys differ, in table order.
  std::vector<std::string> keys;
  for (const std::string& diff : differing_controller_settings(s, d)) keys.push_back(diff.substr(0, diff.find(':')));
  const std::vector<std::string> expected = {"lower_layer",
                                             "mpc.q_diag[5]",
                                             "thoc.kp_height",
                                             "thoc.kp_swing[0]",
                                             "thoc.kp_swing[1]",
                                             "thoc.kp_swing[2]",
                                             "thoc.kp_swing[3]",
                                             "estimator.base.estimate_accel_bias",
                                             "estimator.base.max_consecutive_bad_inputs"};
  EXPECT_EQ(keys, expected) << text;
}

// --- errors ------------------------------------------------------------------------------

struct BadCase {
  const char* what;
  const char* yaml;
  std::vector<std::string> must_contain;  // besides the file name, which every message starts with
};

class ControllerSettingsErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ControllerSettingsErrors, NameFileKeyAndExpectation) {
  const BadCase& c = GetParam();
  try {
    parse_controller_settings(c.yaml, "bad.yaml");
    FAIL() << c.what << ": accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.yaml: ", 0), 0u) << c.what << ": " << msg;
    for (const std::string& part : c.must_contain)
      EXPECT_NE(msg.find(part), std::string::npos) << c.what << ": '" << part << "' not in: " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, ControllerSettingsErrors,
    ::testing::Values(
        BadCase{"unknown top-level key", "hieght_m: 0.7\n", {"hieght_m: unknown key", "height_m"}},
        BadCase{"unknown nested key", "mpc:\n  q_dig: 1\n", {"mpc.q_dig: unknown key", "q_diag"}},
        BadCase{"unknown group", "planner:\n  dt_s: 0.01\n", {"planner: unknown key"}},
        BadCase{"unknown key two levels down", "estimator:\n  base:\n    gain: 1\n", {"estimator.base.gain: unknown key"}},
        BadCase{"text for a number", "thoc:\n  kp_swing: [1, 2, x, 4]\n", {"thoc.kp_swing[2]", "expected a finite number >= 0", "'x'"}},
        BadCase{"quoted number", "thoc:\n  kp_height: \"300\"\n", {"thoc.kp_height", "quoted string"}},
        BadCase{"list for a scalar", "thoc:\n  kp_height: [300]\n", {"thoc.kp_height", "got a list"}},
        BadCase{"mapping for a list", "mpc:\n  r_diag: {a: 1}\n", {"mpc.r_diag", "list of 8 numbers", "got a mapping"}},
        BadCase{"null value", "mpc:\n  mu:\n", {"mpc.mu", "got nothing"}},
        BadCase{"short list", "mpc:\n  q_diag: [1, 2, 3]\n", {"mpc.q_diag", "list of 13 numbers", "got 3 elements"}},
        BadCase{"long list", "thoc:\n  kp_posture: [1, 2, 3, 4]\n", {"thoc.kp_posture", "list of 3", "got 4 elements"}},
        BadCase{"element out of range", "mpc:\n  q_diag: [0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0]\n",
                {"mpc.q_diag[5]", "expected a finite number >= 0", "got -1"}},
        BadCase{"scalar out of range", "gait:\n  swing_duration_s: 0.3\n", {"gait.swing_duration_s", "in (0, 0.25]", "got 0.3"}},
        BadCase{"non-finite", "foot_placement:\n  max_step_m: .inf\n", {"foot_placement.max_step_m", "> 0"}},
        BadCase{"NaN", "ankle:\n  max_torque_Nm: .nan\n", {"ankle.max_torque_Nm"}},
        BadCase{"fraction for an integer", "mpc_divider: 2.5\n", {"mpc_divider", "expected an integer", "'2.5'"}},
        BadCase{"integer out of range", "mpc:\n  horizon_prediction: 21\n", {"mpc.horizon_prediction", "an integer in 1..20"}},
        BadCase{"number for a bool", "mpc:\n  r_about_weight_share: 3\n", {"mpc.r_about_weight_share", "true or false"}},
        BadCase{"bad lower layer", "lower_layer: wbc\n", {"lower_layer", "mpc_thoc | lmpc", "'wbc'"}},
        BadCase{"scalar for a group", "mpc: 3\n", {"mpc: expected a mapping"}},
        BadCase{"list at the root", "- 1\n- 2\n", {"<root>", "expected a mapping"}},
        BadCase{"duplicate key", "thoc:\n  kp_height: 1\n  kp_height: 2\n", {"thoc.kp_height: duplicate key"}},
        BadCase{"YAML syntax", "mpc:\n  mu: [0.6\n", {"cannot parse", "line 3, column 1"}},
        // Cross-field rules come from the structs' own validate() functions.
        BadCase{"mpc::validate", "mpc:\n  horizon_prediction: 2\n  horizon_control: 3\n",
                {"mpc: MpcSettings.horizon_control", "1..horizon_prediction"}},
        BadCase{"gait::validate", "gait:\n  contact_on_N: 20\n  contact_off_N: 25\n", {"gait: GaitSettings.contact_on_N"}},
        BadCase{"thoc::validate", "thoc:\n  fz_min_N: 5000\n", {"thoc: ThocSettings.fz_min_N"}},
        BadCase{"estimation validate", "estimator:\n  orientation:\n    initial_gyro_bias_B: [0.5, 0, 0]\n",
                {"estimator.orientation: OrientationFilterSettings.initial_gyro_bias_B"}},
        BadCase{"contact force validate", "contact_force:\n  contact_off_N: 100\n", {"contact_force: ContactForceSettings.contact_off_N"}},
        BadCase{"MPC step vs rate group", "mpc_divider: 5\n", {"mpc.dt_s", "servo_period_s * mpc_divider = 0.005"}}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = info.param.what;
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = test::binary_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(ControllerSettingsYaml, LoadErrorsNameThePath) {
  const std::string missing = test::binary_path("no_such_controller.yaml");
  std::remove(missing.c_str());
  try {
    load_controller_settings(missing);
    FAIL() << "missing file accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": cannot read", 0), 0u) << e.what();
  }
  const std::string bad = write_temp("bad_controller_settings.yaml", "thoc:\n  kp_heigth: 1\n");
  try {
    load_controller_settings(bad);
    FAIL() << "unknown key accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad + ": thoc.kp_heigth: unknown key", 0), 0u) << e.what();
  }
}

// --- round trip --------------------------------------------------------------------------

TEST(ControllerSettingsYaml, DumpOfDefaultsParsesBackToDefaults) {
  const auto diffs = differing_controller_settings(
      parse_controller_settings(dump_controller_settings(ControllerSettings{}), "dump"), ControllerSettings{});
  EXPECT_TRUE(diffs.empty()) << joined(diffs);
}

TEST(ControllerSettingsYaml, DumpParseRoundTripIsExact) {
  // Values with no short decimal form (random, 1/3, 0.1 + 0.2) must come back bit for bit:
  // the dump writes the shortest decimal that reads back to the same double.
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  ControllerSettings s;
  s.lower_layer = LowerLayer::kJacobianTranspose;
  s.height_m = 0.1 + 0.2 + 0.45;
  s.mpc.q_diag *= u(rng);
  s.mpc.r_diag = mpc::InputVector::NullaryExpr([&] { return u(rng); });
  s.mpc.inertia_diag_B_kgm2 /= 3.0;
  s.mpc.horizon_prediction = 10;
  s.mpc.horizon_control = 3;
  s.mpc.r_about_weight_share = false;
  s.thoc.kp_swing = Eigen::Vector4d::NullaryExpr([&] { return 1000.0 * u(rng); });
  s.thoc.regularization = 1e-300;
  s.gait.first_swing_leg = 1;
  s.foot_placement.k_raibert_s = 1.0 / 3.0;
  s.estimator.orientation.initial_gyro_bias_B = Eigen::Vector3d(-1e-3, 2e-3 / 3.0, 0.0);
  s.estimator.base.gravity_W = Eigen::Vector3d(0.0, 0.0, -9.80665);
  s.estimator.base.ground_height_m = -0.0125;
  s.contact_force.filter_time_constant_s = u(rng) * 1e-2;

  const ControllerSettings back = parse_controller_settings(dump_controller_settings(s), "dump");
  EXPECT_TRUE(differing_controller_settings(back, s).empty()) << joined(differing_controller_settings(back, s));
  // Spot checks on the struct directly, independent of the binding table.
  EXPECT_EQ(back.lower_layer, LowerLayer::kJacobianTranspose);
  EXPECT_EQ(back.height_m, s.height_m);
  EXPECT_EQ(back.mpc.q_diag, s.mpc.q_diag);
  EXPECT_EQ(back.mpc.r_diag, s.mpc.r_diag);
  EXPECT_EQ(back.thoc.kp_swing, s.thoc.kp_swing);
  EXPECT_EQ(back.thoc.regularization, 1e-300);
  EXPECT_EQ(back.foot_placement.k_raibert_s, 1.0 / 3.0);
  EXPECT_EQ(back.estimator.orientation.initial_gyro_bias_B, s.estimator.orientation.initial_gyro_bias_B);
  EXPECT_EQ(back.gait.first_swing_leg, 1);
  EXPECT_FALSE(back.mpc.r_about_weight_share);
}

TEST(ControllerSettingsYaml, DifferencesAreReportedPerKeyWithBothValues) {
  ControllerSettings a, b;
  b.thoc.kp_height = a.thoc.kp_height + 1.0;
  b.mpc.q_diag(2) *= 2.0;
  const auto diffs = differing_controller_settings(a, b);
  ASSERT_EQ(diffs.size(), 2u) << joined(diffs);
  EXPECT_EQ(diffs[0].rfind("mpc.q_diag[2]: ", 0), 0u) << diffs[0];
  EXPECT_EQ(diffs[1].rfind("thoc.kp_height: ", 0), 0u) << diffs[1];
}

}  // namespace
}  // namespace strider::controller
