#include "control/robot/load_robot_config.h"

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace strider::robot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A YAML mapping being read: remembers its file and key path and which keys
// were consumed, so finish() can reject unknown keys.
class MapReader {
 public:
  MapReader(const std::string& file, const YAML::Node& node, const std::string& path)
      : file_(file), node_(node), path_(path) {
    if (!node_ || !node_.IsMap()) fail(path_, "expected a mapping");
  }

  [[noreturn]] void fail(const std::string& key_path, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + (key_path.empty() ? std::string("<root>") : key_path) + ": " + what);
  }
  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node raw(const std::string& key) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) fail(key_path(key), "missing (required)");
    return n;
  }

  /// A number in [lo, hi] (open at an infinite end); `expect` says it in words.
  double number(const std::string& key, double lo, double hi, const std::string& expect) {
    const YAML::Node n = raw(key);
    double v = 0.0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not scalar");
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key_path(key), "expected a number (" + expect + ")");
    }
    if (!std::isfinite(v) || v < lo || v > hi) fail(key_path(key), "expected " + expect + ", got " + fmt(v));
    return v;
  }
  double positive(const std::string& key, const std::string& unit) {
    const double v = number(key, 0.0, kInf, "a positive value in " + unit);
    if (v <= 0.0) fail(key_path(key), "expected a positive value in " + unit + ", got " + fmt(v));
    return v;
  }
  double non_negative(const std::string& key, const std::string& unit) {
    return number(key, 0.0, kInf, "a value >= 0 in " + unit);
  }
  int integer_of(const std::string& key, const std::vector<int>& allowed) {
    const YAML::Node n = raw(key);
    std::string list;
    for (int a : allowed) list += (list.empty() ? "" : " or ") + std::to_string(a);
    int v = 0;
    try {
      v = n.as<int>();
    } catch (const YAML::Exception&) {
      fail(key_path(key), "expected an integer, " + list);
    }
    for (int a : allowed)
      if (v == a) return v;
    fail(key_path(key), "expected " + list + ", got " + std::to_string(v));
  }
  std::string text(const std::string& key) {
    const YAML::Node n = raw(key);
    if (!n.IsScalar() || n.as<std::string>().empty()) fail(key_path(key), "expected a non-empty string");
    return n.as<std::string>();
  }
  MapReader child(const std::string& key) { return MapReader(file_, raw(key), key_path(key)); }

  /// Throws on the first key that was never read.
  void finish() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) fail(key_path(k), "unknown key");
    }
  }

 private:
  std::string file_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

JointLimits urdf_limits(const urdf::ModelInterface& urdf_model, const std::string& urdf_path,
                        const std::string& joint, const MapReader& where, const std::string& key_path) {
  const auto j = urdf_model.getJoint(joint);
  if (!j) where.fail(key_path, "joint '" + joint + "' is not in " + urdf_path);
  if (j->type != urdf::Joint::REVOLUTE || !j->limits)
    where.fail(key_path, "joint '" + joint + "' in " + urdf_path + " is not a revolute joint with <limit>");
  return JointLimits{j->limits->lower, j->limits->upper, j->limits->effort, j->limits->velocity};
}

CylinderParams read_cylinder(MapReader r) {
  CylinderParams c;
  c.bore_m = r.positive("bore_m", "m");
  c.rod_m = r.positive("rod_m", "m");
  if (c.rod_m >= c.bore_m) r.fail(r.key_path("rod_m"), "expected rod diameter < bore_m (" + fmt(c.bore_m) + ")");
  c.stroke_m = r.positive("stroke_m", "m");
  c.dead_volume_m3 = r.positive("dead_volume_m3", "m^3");
  r.finish();
  return c;
}

LinkageParams read_linkage(MapReader r, const JointLimits& lim, double stroke_m) {
  LinkageParams l;
  l.base_pivot_m = r.positive("base_pivot_m", "m");
  l.rod_pivot_m = r.positive("rod_pivot_m", "m");
  l.angle_offset_rad = r.number("angle_offset_rad", -std::numbers::pi, std::numbers::pi, "an angle in [-pi, pi] rad");
  l.direction = r.integer_of("direction", {1, -1});
  l.retracted_length_m = r.positive("retracted_length_m", "m");
  r.finish();
  // The cylinder must stay inside its stroke and the crank must not pass a
  // dead centre (moment arm sign change) anywhere in the URDF joint range.
  const int n = 200;
  const double sign0 = l.moment_arm_m(lim.lower_rad) > 0 ? 1.0 : -1.0;
  for (int i = 0; i <= n; ++i) {
    const double q = lim.lower_rad + (lim.upper_rad - lim.lower_rad) * i / n;
    const double x = l.piston_position_m(q);
    if (x < 0.0 || x > stroke_m)
      r.fail(r.path(), "piston position " + fmt(x) + " m at q = " + fmt(q) +
                           " rad leaves the stroke [0, " + fmt(stroke_m) + "] m within the URDF joint range");
    if (sign0 * l.moment_arm_m(q) <= 1e-4)
      r.fail(r.path(), "moment arm passes a dead centre at q = " + fmt(q) + " rad within the URDF joint range");
  }
  return l;
}

ServoValveParams read_valve(MapReader r) {
  ServoValveParams v;
  v.rated_flow_m3_s = r.positive("rated_flow_m3_s", "m^3/s");
  v.rated_pressure_drop_Pa = r.positive("rated_pressure_drop_Pa", "Pa");
  v.rated_current_mA = r.positive("rated_current_mA", "mA");
  v.bandwidth_Hz = r.number("bandwidth_Hz", 1.0, 2000.0, "a spool bandwidth in [1, 2000] Hz");
  v.damping_ratio = r.number("damping_ratio", 0.05, 5.0, "a damping ratio in [0.05, 5]");
  v.order = r.integer_of("order", {1, 2});
  v.underlap = r.number("underlap", 0.0, 0.2, "an underlap fraction in [0, 0.2]");
  v.laminar_pressure_Pa = r.positive("laminar_pressure_Pa", "Pa");
  r.finish();
  return v;
}

FrictionParams read_friction(MapReader r) {
  FrictionParams f;
  f.viscous_N_s_m = r.non_negative("viscous_N_s_m", "N s/m");
  f.coulomb_N = r.non_negative("coulomb_N", "N");
  f.coulomb_velocity_m_s = r.positive("coulomb_velocity_m_s", "m/s");
  r.finish();
  return f;
}

HydraulicActuatorParams read_actuator(MapReader r, const std::string& joint, const JointLimits& lim) {
  HydraulicActuatorParams a;
  a.joint = joint;
  a.limits = lim;
  a.supply_pressure_Pa = r.number("supply_pressure_Pa", 1e6, 5e7, "a supply pressure in [1e6, 5e7] Pa");
  a.return_pressure_Pa = r.number("return_pressure_Pa", 0.0, 5e6, "a return pressure in [0, 5e6] Pa");
  if (a.return_pressure_Pa >= a.supply_pressure_Pa)
    r.fail(r.key_path("return_pressure_Pa"), "expected return pressure < supply_pressure_Pa");
  a.bulk_modulus_Pa = r.number("bulk_modulus_Pa", 1e8, 3e9, "an oil bulk modulus in [1e8, 3e9] Pa");
  a.line_volume_m3 = r.non_negative("line_volume_m3", "m^3");
  a.leakage_m3_s_Pa = r.non_negative("leakage_m3_s_Pa", "m^3/s/Pa");
  a.cylinder = read_cylinder(r.child("cylinder"));
  a.linkage = read_linkage(r.child("linkage"), lim, a.cylinder.stroke_m);
  a.valve = read_valve(r.child("valve"));
  a.friction = read_friction(r.child("friction"));
  a.ideal_time_constant_s = r.number("ideal_time_constant_s", 1e-5, 1.0, "a time constant in [1e-5, 1] s");
  r.finish();
  return a;
}

FootMotorParams read_foot_motor(MapReader r, const std::string& joint, const JointLimits& lim) {
  FootMotorParams m;
  m.joint = joint;
  m.limits = lim;
  m.max_torque_Nm = r.positive("max_torque_Nm", "N m");
  m.max_velocity_rad_s = r.positive("max_velocity_rad_s", "rad/s");
  m.damping_Nm_s_rad = r.non_negative("damping_Nm_s_rad", "N m s/rad");
  m.time_constant_s = r.number("time_constant_s", 1e-5, 1.0, "a time constant in [1e-5, 1] s");
  r.finish();
  return m;
}

double rate(MapReader& r) { return r.number("rate_Hz", 1.0, 1e5, "a sample rate in [1, 1e5] Hz"); }
double latency(MapReader& r) { return r.number("latency_s", 0.0, 0.1, "a latency in [0, 0.1] s"); }

EncoderSpec read_encoder(MapReader r) {
  EncoderSpec e;
  e.counts_per_rev = r.number("counts_per_rev", 16.0, 1e9, "counts per revolution in [16, 1e9]");
  e.rate_Hz = rate(r);
  e.latency_s = latency(r);
  r.finish();
  return e;
}

PressureSensorSpec read_pressure(MapReader r) {
  PressureSensorSpec p;
  p.min_Pa = r.non_negative("min_Pa", "Pa");
  p.max_Pa = r.positive("max_Pa", "Pa");
  if (p.max_Pa <= p.min_Pa) r.fail(r.key_path("max_Pa"), "expected max_Pa > min_Pa");
  p.resolution_Pa = r.positive("resolution_Pa", "Pa");
  p.noise_std_Pa = r.non_negative("noise_std_Pa", "Pa");
  p.rate_Hz = rate(r);
  p.latency_s = latency(r);
  r.finish();
  return p;
}

ImuChannelSpec read_imu_channel(MapReader r) {
  ImuChannelSpec c;
  c.noise_density = r.non_negative("noise_density", "unit/sqrt(Hz)");
  c.bias_std = r.non_negative("bias_std", "the channel's unit");
  c.rate_Hz = rate(r);
  c.latency_s = latency(r);
  r.finish();
  return c;
}

OrientationSpec read_orientation(MapReader r) {
  OrientationSpec o;
  o.noise_std_rad = r.non_negative("noise_std_rad", "rad");
  o.yaw_drift_rad_s = r.number("yaw_drift_rad_s", -0.1, 0.1, "a drift rate in [-0.1, 0.1] rad/s");
  o.rate_Hz = rate(r);
  o.latency_s = latency(r);
  r.finish();
  return o;
}

SensorSpecs read_sensors(MapReader r) {
  SensorSpecs s;
  s.joint_encoder = read_encoder(r.child("joint_encoder"));
  s.ankle_encoder = read_encoder(r.child("ankle_encoder"));
  s.pressure = read_pressure(r.child("pressure"));
  MapReader imu = r.child("imu");
  s.imu.gyro = read_imu_channel(imu.child("gyro"));
  s.imu.accel = read_imu_channel(imu.child("accel"));
  s.imu.orientation = read_orientation(imu.child("orientation"));
  imu.finish();
  r.finish();
  return s;
}

// Shared gains, kp per joint kind ({hip_yaw, hip_roll, hip_pitch, knee}: left and right alike;
// kHydraulicJointNames lists the left leg's four, then the right leg's in the same order).
std::array<ServoLawParams, kNumHydraulicJoints> read_servo_law(MapReader r) {
  constexpr int kPerLeg = kNumHydraulicJoints / 2;
  std::array<ServoLawParams, kNumHydraulicJoints> out;
  MapReader kp = r.child("kp");
  for (int i = 0; i < kPerLeg; ++i) {
    const std::string kind(kHydraulicJointNames[i].substr(2));  // drop "l_"
    out[i].kp = out[i + kPerLeg].kp = kp.number(kind, 0.0, 100.0, "a gain in [0, 100]");
  }
  kp.finish();
  ServoLawParams s;
  s.ki_per_s = r.number("ki_per_s", 0.0, 1e4, "a gain in [0, 1e4] 1/s");
  s.integrator_limit = r.number("integrator_limit", 0.0, 1.0, "a spool bound in [0, 1]");
  s.flow_compensation = r.number("flow_compensation", 0.0, 1.0, "a fraction in [0, 1]");
  s.friction_compensation = r.number("friction_compensation", 0.0, 1.0, "a fraction in [0, 1]");
  s.spool_limit = r.number("spool_limit", 0.01, 1.0, "a spool bound in [0.01, 1]");
  r.finish();
  for (ServoLawParams& joint : out) {
    s.kp = joint.kp;
    joint = s;
  }
  return out;
}

}  // namespace

RobotConfig load_robot_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the robot YAML");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": YAML syntax error: " + e.what());
  }
  MapReader r(path, root, "");
  RobotConfig cfg;
  cfg.source_path = path;

  // URDF relative to the YAML's directory; it supplies the joints and limits.
  const std::string urdf_rel = r.text("urdf");
  const auto urdf_abs = std::filesystem::absolute(std::filesystem::path(path).parent_path() / urdf_rel);
  cfg.urdf_path = urdf_abs.lexically_normal().string();
  if (!std::filesystem::exists(urdf_abs)) r.fail("urdf", "expected an existing URDF file, " + cfg.urdf_path + " is missing");
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(cfg.urdf_path);
  if (!urdf_model) r.fail("urdf", "urdfdom could not parse " + cfg.urdf_path);

  MapReader standing = r.child("standing");
  cfg.standing_base_height_m = standing.number("base_height_m", 0.3, 1.0, "a base height in [0.3, 1.0] m");
  standing.finish();

  MapReader acts = r.child("actuators");
  for (int i = 0; i < kNumHydraulicJoints; ++i) {
    const std::string joint(kHydraulicJointNames[i]);
    const JointLimits lim = urdf_limits(*urdf_model, cfg.urdf_path, joint, acts, acts.key_path(joint));
    cfg.actuators[i] = read_actuator(acts.child(joint), joint, lim);
  }
  acts.finish();

  MapReader feet = r.child("foot_motors");
  for (int i = 0; i < kNumFootMotors; ++i) {
    const std::string joint(kFootMotorJointNames[i]);
    const JointLimits lim = urdf_limits(*urdf_model, cfg.urdf_path, joint, feet, feet.key_path(joint));
    cfg.foot_motors[i] = read_foot_motor(feet.child(joint), joint, lim);
  }
  feet.finish();

  cfg.sensors = read_sensors(r.child("sensors"));
  cfg.servo_law = read_servo_law(r.child("servo_law"));
  r.finish();
  return cfg;
}

}  // namespace strider::robot
