#include "sim_plant/plant/plant_variation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::plant {

Eigen::Quaterniond PlantVariation::imu_mount_BI() const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(imu_roll_bias_rad, Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(imu_pitch_bias_rad, Eigen::Vector3d::UnitY()));
}

void check_plant_variation(const PlantVariation& v) {
  const auto need = [](bool ok, const char* field, const std::string& expected, double got) {
    if (!ok || !std::isfinite(got))
      throw std::runtime_error(std::string("PlantVariation.") + field + ": expected " + expected + ", got " +
                               std::to_string(got));
  };
  need(v.base_mass_scale > 0.0, "base_mass_scale", "a positive factor", v.base_mass_scale);
  need(v.friction > 0.0, "friction", "a positive coefficient", v.friction);
  need(v.extra_sensor_latency_s >= 0.0, "extra_sensor_latency_s", "a latency >= 0 s", v.extra_sensor_latency_s);
  need(v.valve_bandwidth_scale > 0.0, "valve_bandwidth_scale", "a positive factor", v.valve_bandwidth_scale);
  need(v.supply_pressure_scale > 0.0, "supply_pressure_scale", "a positive factor", v.supply_pressure_scale);
  need(std::abs(v.imu_roll_bias_rad) < 0.5, "imu_roll_bias_rad", "|roll| < 0.5 rad", v.imu_roll_bias_rad);
  need(std::abs(v.imu_pitch_bias_rad) < 0.5, "imu_pitch_bias_rad", "|pitch| < 0.5 rad", v.imu_pitch_bias_rad);
}

robot::RobotConfig vary_robot(const robot::RobotConfig& nominal, const PlantVariation& v) {
  check_plant_variation(v);
  robot::RobotConfig r = nominal;
  for (robot::HydraulicActuatorParams& a : r.actuators) {
    a.valve.bandwidth_Hz *= v.valve_bandwidth_scale;
    a.supply_pressure_Pa *= v.supply_pressure_scale;
  }
  robot::SensorSpecs& s = r.sensors;
  for (double* latency : {&s.joint_encoder.latency_s, &s.ankle_encoder.latency_s, &s.pressure.latency_s,
                          &s.imu.gyro.latency_s, &s.imu.accel.latency_s, &s.imu.orientation.latency_s})
    *latency += v.extra_sensor_latency_s;
  return r;
}

}  // namespace strider::plant
