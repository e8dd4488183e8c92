#include "tools/scenario/scenario.h"

#include <string>

#include "control/yaml/strict_yaml.h"
#include "sim_plant/app/plant_scenario.h"

namespace strider::scenario {

const char* to_string(ControllerKind k) { return k == ControllerKind::kMpcThoc ? "mpc_thoc" : "lmpc"; }
const char* to_string(ActuatorKind k) { return k == ActuatorKind::kHydraulic ? "hydraulic" : "ideal"; }
const char* to_string(EstimatorKind k) { return k == EstimatorKind::kKalman ? "kf" : "ground_truth"; }

namespace {

SegmentShape to_shape(const std::string& s) {
  return s == "step" ? SegmentShape::kStep : s == "quintic" ? SegmentShape::kQuintic : SegmentShape::kLinear;
}

/// `command:` [{t, vx, vy, wz, shape}, ...]: t from 0, strictly increasing; an absent velocity
/// component keeps the previous point's value (0 before the first).
CommandProfile read_command(const yaml::SequenceReader& list) {
  if (list.size() == 0) list.fail("expected a non-empty list of {t, vx, vy, wz, shape}, got an empty list");
  std::vector<CommandPoint> points;
  VelocityCommand last;
  for (std::size_t i = 0; i < list.size(); ++i) {
    yaml::MapReader p = list.map(i);
    CommandPoint cp;
    cp.t_s = p.number("t", 0.0, 3600.0, "a time in [0, 3600] s");
    if (i == 0 && cp.t_s != 0.0)
      p.fail("t", "expected the first command point at t = 0, got " + yaml::number_text(cp.t_s));
    if (i > 0 && cp.t_s <= points.back().t_s)
      p.fail("t", "expected times strictly increasing, got " + yaml::number_text(cp.t_s) + " after " +
                      yaml::number_text(points.back().t_s));
    // Operator range of the scenario runner (wider than striderd's command.max_*).
    cp.value.vx_mps = p.optional_number("vx", -4.0, 4.0, "a number in [-4, 4] m/s", last.vx_mps);
    cp.value.vy_mps = p.optional_number("vy", -2.0, 2.0, "a number in [-2, 2] m/s", last.vy_mps);
    cp.value.wz_radps = p.optional_number("wz", -3.0, 3.0, "a number in [-3, 3] rad/s", last.wz_radps);
    cp.shape = to_shape(p.optional_one_of("shape", {"step", "linear", "quintic"}, "linear"));
    p.finish();
    last = cp.value;
    points.push_back(cp);
  }
  return CommandProfile(std::move(points));
}

Scenario read_scenario(const yaml::YamlFile& file) {
  yaml::MapReader r = file.root();
  Scenario s;
  s.source = file.source();
  s.name = r.string("name");
  s.duration_s = r.number("duration_s", yaml::Range{0.0, 3600.0, true, false}, "simulated seconds in (0, 3600]");
  s.height_m = r.optional_number("height_m", 0.55, 0.9, "a base height in [0.55, 0.9] m (robot reach)", s.height_m);
  s.controller = r.optional_one_of("controller", {"mpc_thoc", "lmpc"}, "mpc_thoc") == "lmpc" ? ControllerKind::kLmpc
                                                                                             : ControllerKind::kMpcThoc;
  s.estimator = r.optional_one_of("estimator", {"kf", "ground_truth"}, "kf") == "ground_truth"
                    ? EstimatorKind::kGroundTruth
                    : EstimatorKind::kKalman;
  s.command = read_command(r.sequence("command"));

  // plant: and disturbances: through the plant's own reader (strider-plant reads them the same way).
  const plant::PlantScenario p = plant::read_plant_scenario(r);
  s.plant.actuator = p.actuator == plant::ActuatorKind::kIdeal ? ActuatorKind::kIdeal : ActuatorKind::kHydraulic;
  s.plant.variation = p.variation;
  s.plant.seed = p.seed;
  for (const plant::ScenarioDisturbance& d : p.disturbances)
    s.disturbances.push_back(Disturbance{d.t0_s, d.t1_s, d.force_W_N, d.point_B_m});
  r.finish();
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  return read_scenario(yaml::YamlFile::parse(yaml_text, source));
}

Scenario load_scenario(const std::string& path) { return read_scenario(yaml::YamlFile::load(path)); }

}  // namespace strider::scenario
