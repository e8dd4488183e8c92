#include "control/robot/load_robot_config.h"

#include <urdf_parser/urdf_parser.h>

#include <numbers>
#include <stdexcept>

#include "control/yaml/strict_yaml.h"

namespace strider::robot {
namespace {

using yaml::MapReader;
using yaml::number_text;

/// Limits of `joint` from the URDF; errors name the key `joint` of the mapping `where`.
JointLimits urdf_limits(const urdf::ModelInterface& urdf_model, const std::string& urdf_path,
                        const std::string& joint, const MapReader& where) {
  const auto j = urdf_model.getJoint(joint);
  if (!j) where.fail(joint, "joint '" + joint + "' is not in " + urdf_path);
  if (j->type != urdf::Joint::REVOLUTE || !j->limits)
    where.fail(joint, "joint '" + joint + "' in " + urdf_path + " is not a revolute joint with <limit>");
  return JointLimits{j->limits->lower, j->limits->upper, j->limits->effort, j->limits->velocity};
}

CylinderParams read_cylinder(MapReader r) {
  CylinderParams c;
  c.bore_m = r.positive("bore_m", "m");
  c.rod_m = r.positive("rod_m", "m");
  if (c.rod_m >= c.bore_m)
    r.fail("rod_m", "expected a rod diameter < bore_m = " + number_text(c.bore_m) + " m, got " + number_text(c.rod_m));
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
  l.direction = r.integer("direction", -1, 1);
  if (l.direction == 0) r.fail("direction", "expected 1 or -1, got 0");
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
      r.fail("", "piston position " + number_text(x) + " m at q = " + number_text(q) +
                           " rad leaves the stroke [0, " + number_text(stroke_m) + "] m within the URDF joint range");
    if (sign0 * l.moment_arm_m(q) <= 1e-4)
      r.fail("", "moment arm passes a dead centre at q = " + number_text(q) + " rad within the URDF joint range");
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
  v.order = r.integer("order", 1, 2);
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
    r.fail("return_pressure_Pa", "expected a return pressure < supply_pressure_Pa = " +
                                     number_text(a.supply_pressure_Pa) + " Pa, got " + number_text(a.return_pressure_Pa));
  a.bulk_modulus_Pa = r.number("bulk_modulus_Pa", 1e8, 3e9, "an oil bulk modulus in [1e8, 3e9] Pa");
  a.line_volume_m3 = r.non_negative("line_volume_m3", "m^3");
  a.leakage_m3_s_Pa = r.non_negative("leakage_m3_s_Pa", "m^3/s/Pa");
  a.cylinder = read_cylinder(r.map("cylinder"));
  a.linkage = read_linkage(r.map("linkage"), lim, a.cylinder.stroke_m);
  a.valve = read_valve(r.map("valve"));
  a.friction = read_friction(r.map("friction"));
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
  if (p.max_Pa <= p.min_Pa)
    r.fail("max_Pa", "expected max_Pa > min_Pa = " + number_text(p.min_Pa) + " Pa, got " + number_text(p.max_Pa));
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
  s.joint_encoder = read_encoder(r.map("joint_encoder"));
  s.ankle_encoder = read_encoder(r.map("ankle_encoder"));
  s.pressure = read_pressure(r.map("pressure"));
  MapReader imu = r.map("imu");
  s.imu.gyro = read_imu_channel(imu.map("gyro"));
  s.imu.accel = read_imu_channel(imu.map("accel"));
  s.imu.orientation = read_orientation(imu.map("orientation"));
  imu.finish();
  r.finish();
  return s;
}

// Shared gains; kp, flow_compensation and extrapolate_velocity per joint kind ({hip_yaw,
// hip_roll, hip_pitch, knee}: left and right alike; kHydraulicJointNames lists the left leg's
// four, then the right leg's in the same order).
std::array<ServoLawParams, kNumHydraulicJoints> read_servo_law(MapReader r) {
  constexpr int kPerLeg = kNumHydraulicJoints / 2;
  ServoLawParams s;
  s.ki_per_s = r.number("ki_per_s", 0.0, 1e4, "a gain in [0, 1e4] 1/s");
  s.integrator_limit = r.number("integrator_limit", 0.0, 1.0, "a spool bound in [0, 1]");
  s.friction_compensation = r.number("friction_compensation", 0.0, 1.0, "a fraction in [0, 1]");
  s.spool_limit = r.number("spool_limit", 0.01, 1.0, "a spool bound in [0.01, 1]");
  std::array<ServoLawParams, kNumHydraulicJoints> out;
  out.fill(s);
  MapReader kp = r.map("kp"), flow = r.map("flow_compensation"), extrapolate = r.map("extrapolate_velocity");
  for (int i = 0; i < kPerLeg; ++i) {
    const std::string kind(kHydraulicJointNames[i].substr(2));  // drop "l_"
    out[i].kp = out[i + kPerLeg].kp = kp.number(kind, 0.0, 100.0, "a gain in [0, 100]");
    out[i].flow_compensation = out[i + kPerLeg].flow_compensation = flow.number(kind, 0.0, 1.0, "a fraction in [0, 1]");
    out[i].extrapolate_velocity = out[i + kPerLeg].extrapolate_velocity = extrapolate.boolean(kind);
  }
  kp.finish();
  flow.finish();
  extrapolate.finish();
  r.finish();
  return out;
}

}  // namespace

RobotConfig load_robot_config(const std::string& path) {
  MapReader r = yaml::YamlFile::load(path).root();
  RobotConfig cfg;
  cfg.source_path = path;

  // URDF relative to the YAML's directory; it supplies the joints and limits.
  cfg.urdf_path = r.existing_file("urdf", "an existing URDF file");
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(cfg.urdf_path);
  if (!urdf_model) r.fail("urdf", "urdfdom could not parse " + cfg.urdf_path);

  MapReader standing = r.map("standing");
  cfg.standing_base_height_m = standing.number("base_height_m", 0.3, 1.0, "a base height in [0.3, 1.0] m");
  standing.finish();

  MapReader acts = r.map("actuators");
  for (int i = 0; i < kNumHydraulicJoints; ++i) {
    const std::string joint(kHydraulicJointNames[i]);
    const JointLimits lim = urdf_limits(*urdf_model, cfg.urdf_path, joint, acts);
    cfg.actuators[i] = read_actuator(acts.map(joint), joint, lim);
  }
  acts.finish();

  MapReader feet = r.map("foot_motors");
  for (int i = 0; i < kNumFootMotors; ++i) {
    const std::string joint(kFootMotorJointNames[i]);
    const JointLimits lim = urdf_limits(*urdf_model, cfg.urdf_path, joint, feet);
    cfg.foot_motors[i] = read_foot_motor(feet.map(joint), joint, lim);
  }
  feet.finish();

  cfg.sensors = read_sensors(r.map("sensors"));
  cfg.servo_law = read_servo_law(r.map("servo_law"));
  r.finish();
  return cfg;
}

}  // namespace strider::robot
