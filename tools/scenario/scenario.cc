#include "tools/scenario/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace strider::scenario {

const char* to_string(ControllerKind k) { return k == ControllerKind::kMpcThoc ? "mpc_thoc" : "lmpc"; }
const char* to_string(ActuatorKind k) { return k == ActuatorKind::kHydraulic ? "hydraulic" : "ideal"; }
const char* to_string(EstimatorKind k) { return k == EstimatorKind::kKalman ? "kf" : "ground_truth"; }

namespace {

// Error helper: every message names the file and the key path.
struct Ctx {
  const std::string& source;
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    throw std::runtime_error(source + ": " + key + ": " + expected);
  }
};

void check_keys(const Ctx& ctx, const YAML::Node& map, const std::string& where,
                const std::set<std::string>& allowed) {
  if (!map.IsMap()) ctx.fail(where.empty() ? "<top level>" : where, "expected a mapping");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      ctx.fail(where.empty() ? key : where + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

double read_double(const Ctx& ctx, const YAML::Node& n, const std::string& key) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) ctx.fail(key, "expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    ctx.fail(key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("<non-scalar>")) + "'");
  }
}

std::string read_string(const Ctx& ctx, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) ctx.fail(key, "expected a string");
  return n.Scalar();
}

Eigen::Vector3d read_vec3(const Ctx& ctx, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 3) ctx.fail(key, "expected a list of 3 numbers [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = read_double(ctx, n[i], key + "[" + std::to_string(i) + "]");
  return v;
}

SegmentShape read_shape(const Ctx& ctx, const YAML::Node& n, const std::string& key) {
  const std::string s = read_string(ctx, n, key);
  if (s == "step") return SegmentShape::kStep;
  if (s == "linear") return SegmentShape::kLinear;
  if (s == "quintic") return SegmentShape::kQuintic;
  ctx.fail(key, "expected step | linear | quintic, got '" + s + "'");
}

CommandProfile read_command(const Ctx& ctx, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0) ctx.fail("command", "expected a non-empty list of {t, vx, vy, wz, shape}");
  std::vector<CommandPoint> points;
  VelocityCommand last;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string where = "command[" + std::to_string(i) + "]";
    const YAML::Node p = n[i];
    check_keys(ctx, p, where, {"t", "vx", "vy", "wz", "shape"});
    if (!p["t"]) ctx.fail(where + ".t", "missing: every command point needs its time t (s)");
    CommandPoint cp;
    cp.t_s = read_double(ctx, p["t"], where + ".t");
    cp.value = last;  // unspecified components keep the previous point's value
    if (p["vx"]) cp.value.vx_mps = read_double(ctx, p["vx"], where + ".vx");
    if (p["vy"]) cp.value.vy_mps = read_double(ctx, p["vy"], where + ".vy");
    if (p["wz"]) cp.value.wz_radps = read_double(ctx, p["wz"], where + ".wz");
    if (p["shape"]) cp.shape = read_shape(ctx, p["shape"], where + ".shape");
    if (i == 0 && cp.t_s != 0.0) ctx.fail(where + ".t", "the first command point must be at t = 0");
    if (i > 0 && cp.t_s <= points.back().t_s) ctx.fail(where + ".t", "times must be strictly increasing");
    if (std::abs(cp.value.vx_mps) > 4.0 || std::abs(cp.value.vy_mps) > 2.0 || std::abs(cp.value.wz_radps) > 3.0)
      ctx.fail(where, "command out of range (|vx| <= 4 m/s, |vy| <= 2 m/s, |wz| <= 3 rad/s)");
    last = cp.value;
    points.push_back(cp);
  }
  return CommandProfile(std::move(points));
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  const Ctx ctx{source};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source + ": not valid YAML: " + e.what());
  }
  check_keys(ctx, root, "", {"name", "duration_s", "height_m", "controller", "estimator", "command",
                             "disturbances", "plant"});
  Scenario s;
  s.source = source;
  if (!root["name"]) ctx.fail("name", "missing (a short identifier, e.g. paper_case_a)");
  s.name = read_string(ctx, root["name"], "name");
  if (!root["duration_s"]) ctx.fail("duration_s", "missing (simulated seconds, > 0)");
  s.duration_s = read_double(ctx, root["duration_s"], "duration_s");
  if (s.duration_s <= 0.0 || s.duration_s > 3600.0) ctx.fail("duration_s", "expected 0 < duration_s <= 3600");
  if (root["height_m"]) s.height_m = read_double(ctx, root["height_m"], "height_m");
  if (s.height_m < 0.55 || s.height_m > 0.9) ctx.fail("height_m", "expected 0.55 <= height_m <= 0.9 (robot reach)");
  if (root["controller"]) {
    const std::string c = read_string(ctx, root["controller"], "controller");
    if (c == "mpc_thoc") s.controller = ControllerKind::kMpcThoc;
    else if (c == "lmpc") s.controller = ControllerKind::kLmpc;
    else ctx.fail("controller", "expected mpc_thoc | lmpc, got '" + c + "'");
  }
  if (root["estimator"]) {
    const std::string e = read_string(ctx, root["estimator"], "estimator");
    if (e == "kf") s.estimator = EstimatorKind::kKalman;
    else if (e == "ground_truth") s.estimator = EstimatorKind::kGroundTruth;
    else ctx.fail("estimator", "expected kf | ground_truth, got '" + e + "'");
  }
  if (!root["command"]) ctx.fail("command", "missing (list of {t, vx, vy, wz, shape})");
  s.command = read_command(ctx, root["command"]);

  if (const YAML::Node d = root["disturbances"]) {
    if (!d.IsSequence()) ctx.fail("disturbances", "expected a list of {t0, t1, force_N, point_B}");
    for (std::size_t i = 0; i < d.size(); ++i) {
      const std::string where = "disturbances[" + std::to_string(i) + "]";
      check_keys(ctx, d[i], where, {"t0", "t1", "force_N", "point_B"});
      for (const char* k : {"t0", "t1", "force_N"})
        if (!d[i][k]) ctx.fail(where + "." + k, "missing");
      Disturbance dist;
      dist.t0_s = read_double(ctx, d[i]["t0"], where + ".t0");
      dist.t1_s = read_double(ctx, d[i]["t1"], where + ".t1");
      if (dist.t0_s < 0.0 || dist.t1_s <= dist.t0_s) ctx.fail(where, "expected 0 <= t0 < t1");
      dist.force_W_N = read_vec3(ctx, d[i]["force_N"], where + ".force_N");
      if (dist.force_W_N.norm() > 5000.0) ctx.fail(where + ".force_N", "expected |force| <= 5000 N");
      if (d[i]["point_B"]) dist.point_B_m = read_vec3(ctx, d[i]["point_B"], where + ".point_B");
      s.disturbances.push_back(dist);
    }
  }

  if (const YAML::Node p = root["plant"]) {
    check_keys(ctx, p, "plant", {"actuator", "base_mass_scale", "friction", "seed"});
    if (p["actuator"]) {
      const std::string a = read_string(ctx, p["actuator"], "plant.actuator");
      if (a == "hydraulic") s.plant.actuator = ActuatorKind::kHydraulic;
      else if (a == "ideal") s.plant.actuator = ActuatorKind::kIdeal;
      else ctx.fail("plant.actuator", "expected hydraulic | ideal, got '" + a + "'");
    }
    if (p["base_mass_scale"]) {
      s.plant.base_mass_scale = read_double(ctx, p["base_mass_scale"], "plant.base_mass_scale");
      if (s.plant.base_mass_scale <= 0.5 || s.plant.base_mass_scale > 2.0)
        ctx.fail("plant.base_mass_scale", "expected 0.5 < base_mass_scale <= 2");
    }
    if (p["friction"]) {
      s.plant.friction = read_double(ctx, p["friction"], "plant.friction");
      if (s.plant.friction <= 0.0 || s.plant.friction > 2.0) ctx.fail("plant.friction", "expected 0 < friction <= 2");
    }
    if (p["seed"]) {
      const double seed = read_double(ctx, p["seed"], "plant.seed");
      if (seed < 0 || seed != std::floor(seed) || seed > 4294967295.0)
        ctx.fail("plant.seed", "expected a non-negative integer");
      s.plant.seed = static_cast<unsigned>(seed);
    }
  }
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path);
}

}  // namespace strider::scenario
